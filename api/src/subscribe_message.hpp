// Internal: a WebSocket client's message to /api/v1/stream, {"subscribe":[topics…], "fps":N},
// read into the subscription it asks for or the error the client is answered with. Pure;
// thread-safe.
#pragma once

#include <set>
#include <string>
#include <variant>

namespace minder::api {

struct Subscription {
  std::set<std::string> topics;  // each one of stream_topics()
  double frame_fps = 0.0;        // 0 unless "frames" is subscribed; at most the server's maximum
};

struct SubscribeError {
  std::string code;     // bad_json, bad_message, invalid_field
  std::string message;
  std::string field;    // empty when the message is not JSON
};

// `max_frame_fps` (api.ws_max_frame_fps) caps "fps" and is the rate when none is given.
[[nodiscard]] std::variant<Subscription, SubscribeError> parse_subscribe(const std::string& text,
                                                                         double max_frame_fps);

}  // namespace minder::api
