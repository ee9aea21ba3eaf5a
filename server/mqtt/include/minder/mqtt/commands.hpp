// Commands on <base>/cmd/<name>, answered on <base>/reply/<name>:
//   estop   any payload, or {"reason":"…"}           always accepted, whatever mqtt.commands says
//   mode    "auto" | "manual" | "stopped", or {"mode":"…"}
//   follow  {"track_id": N} (follow that track) or {"track_id": null} (the master again)
// A JSON payload's "id" is echoed in the reply: {"command","ok":true,"id"} or
// {"command","ok":false,"id","error":{"code","message"}}. Without permission (mqtt.commands
// false) every command but estop is answered with code "forbidden".
// Thread-safety: handle_command is pure apart from the hooks it calls, which must be thread-safe.
#pragma once

#include <minder/mqtt/client.hpp>
#include <minder/mqtt/topics.hpp>

#include <functional>
#include <optional>
#include <string>

namespace minder::mqtt {

struct CommandError {
  std::string code;
  std::string message;
};
using CommandOutcome = std::optional<CommandError>;  // nullopt = done

struct CommandHooks {
  std::function<CommandOutcome(const std::string& reason)> e_stop;
  std::function<CommandOutcome(const std::string& mode)> set_mode;
  std::function<CommandOutcome(std::optional<int> track_id)> follow;
};

// The reply to a message on `topic`, or nullopt when `topic` is not under <base>/cmd/.
[[nodiscard]] std::optional<Message> handle_command(const Topics& t, const std::string& topic, const std::string& payload,
                                                    bool commands_allowed, const CommandHooks& hooks, int qos);

}  // namespace minder::mqtt
