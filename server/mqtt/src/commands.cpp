#include <minder/mqtt/commands.hpp>

#include <nlohmann/json.hpp>

namespace minder::mqtt {
namespace {

using nlohmann::json;

CommandOutcome bad_payload(const std::string& what) { return CommandError{"bad_payload", what}; }

CommandOutcome run(const std::string& name, const json& body, const std::string& raw, const CommandHooks& hooks) {
  if (name == "estop") {
    const std::string reason = body.is_object() && body.contains("reason") && body["reason"].is_string()
                                   ? "e-stop (mqtt): " + body["reason"].get<std::string>()
                                   : "e-stop (mqtt)";
    return hooks.e_stop ? hooks.e_stop(reason) : CommandError{"no_control", "no robot control"};
  }
  if (name == "mode") {
    std::string mode = raw;
    if (body.is_object()) {
      if (!body.contains("mode") || !body["mode"].is_string()) return bad_payload("expected {\"mode\": \"auto|manual|stopped\"}");
      mode = body["mode"].get<std::string>();
    } else if (body.is_string()) {
      mode = body.get<std::string>();
    }
    return hooks.set_mode ? hooks.set_mode(mode) : CommandError{"no_control", "no robot control"};
  }
  if (name == "follow") {
    const json id = body.is_object() ? body.value("track_id", json("missing")) : body;
    if (body.is_discarded() || (!id.is_null() && !id.is_number_integer())) return bad_payload("expected {\"track_id\": N or null}");
    const auto track = id.is_null() ? std::nullopt : std::optional<int>(id.get<int>());
    return hooks.follow ? hooks.follow(track) : CommandError{"no_control", "no robot control"};
  }
  return CommandError{"unknown_command", "commands are estop, mode and follow"};
}

}  // namespace

std::optional<Message> handle_command(const Topics& t, const std::string& topic, const std::string& payload,
                                      bool commands_allowed, const CommandHooks& hooks, int qos) {
  const std::string prefix = t.base + "/cmd/";
  if (!topic.starts_with(prefix) || topic.size() == prefix.size()) return std::nullopt;
  const std::string name = topic.substr(prefix.size());
  const json body = json::parse(payload, nullptr, false);  // a plain word ("auto") is discarded: not JSON
  json reply = {{"command", name}, {"id", body.is_object() ? body.value("id", json()) : json()}};
  CommandOutcome outcome;
  if (name != "estop" && !commands_allowed)
    outcome = CommandError{"forbidden", "commands over MQTT are off (mqtt.commands); only estop is accepted"};
  else
    outcome = run(name, body, payload, hooks);
  reply["ok"] = !outcome;
  if (outcome) reply["error"] = {{"code", outcome->code}, {"message", outcome->message}};
  const std::string reply_name = name.find_first_of("/+#") == std::string::npos ? name : "invalid";
  return Message{t.reply(reply_name), reply.dump(), qos, false};
}

}  // namespace minder::mqtt
