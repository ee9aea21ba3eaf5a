#include <minder/mqtt/discovery.hpp>

#include <nlohmann/json.hpp>

namespace minder::mqtt {
namespace {

using nlohmann::json;

json device(const Topics& t, const std::string& robot_id, const std::string& version) {
  return {{"identifiers", {t.node}},
          {"name", "minder " + robot_id},
          {"manufacturer", "minder"},
          {"model", "person-following robot"},
          {"sw_version", version}};
}

json entity(const Topics& t, const std::string& robot_id, const std::string& version, const std::string& object,
            const std::string& name) {
  return {{"name", name},
          {"unique_id", t.node + "_" + object},
          {"object_id", t.node + "_" + object},
          {"availability_topic", t.availability},
          {"device", device(t, robot_id, version)}};
}

Message retained(std::string topic, const json& payload, int qos) {
  return {std::move(topic), payload.dump(), qos, true};
}

}  // namespace

std::vector<Message> robot_discovery(const Topics& t, const std::string& robot_id, const std::string& version, int qos) {
  json master = entity(t, robot_id, version, "master_present", "Master present");
  master["state_topic"] = t.state;
  master["value_template"] = "{{ 'ON' if value_json.master_present else 'OFF' }}";
  master["device_class"] = "presence";

  json control = entity(t, robot_id, version, "control_state", "Control state");
  control["state_topic"] = t.state;
  control["value_template"] = "{{ value_json.control_state }}";
  control["json_attributes_topic"] = t.state;
  control["icon"] = "mdi:robot";

  json estop = entity(t, robot_id, version, "estop", "Emergency stop");
  estop["command_topic"] = t.command("estop");
  estop["payload_press"] = json{{"source", "home assistant"}}.dump();
  estop["icon"] = "mdi:stop-circle";

  return {retained(t.discovery("binary_sensor", "master_present"), master, qos),
          retained(t.discovery("sensor", "control_state"), control, qos),
          retained(t.discovery("button", "estop"), estop, qos)};
}

Message person_discovery(const Topics& t, const std::string& robot_id, const std::string& version, const Person& p,
                         int qos) {
  const std::string object = "person_" + std::to_string(p.id);
  json s = entity(t, robot_id, version, object, p.name);
  s["state_topic"] = t.person(p.id);
  s["value_template"] = "{{ value_json.state }}";
  s["json_attributes_topic"] = t.person(p.id);
  s["icon"] = p.role == "master" ? "mdi:account-star" : "mdi:account";
  return retained(t.discovery("sensor", object), s, qos);
}

Message person_removal(const Topics& t, std::int64_t person_id, int qos) {
  return {t.discovery("sensor", "person_" + std::to_string(person_id)), "", qos, true};
}

}  // namespace minder::mqtt
