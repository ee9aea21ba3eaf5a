#include "subscribe_message.hpp"

#include <minder/api/broadcaster.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>

namespace minder::api {

std::variant<Subscription, SubscribeError> parse_subscribe(const std::string& text, double max_frame_fps) {
  nlohmann::json msg;
  try {
    msg = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception&) {  // parse_error, or out_of_range for 1e309
    return SubscribeError{"bad_json", "message is not valid JSON", ""};
  }
  if (!msg.is_object() || !msg.contains("subscribe"))
    return SubscribeError{"bad_message", "expected {\"subscribe\":[topics…], \"fps\":N}", "subscribe"};
  const auto& subs = msg["subscribe"];
  if (!subs.is_array()) return SubscribeError{"invalid_field", "subscribe must be an array of topics", "subscribe"};
  Subscription s;
  for (const auto& t : subs) {
    const auto& known = stream_topics();
    if (!t.is_string() || std::find(known.begin(), known.end(), t.get<std::string>()) == known.end())
      return SubscribeError{"invalid_field", "unknown topic " + t.dump(), "subscribe"};
    s.topics.insert(t.get<std::string>());
  }
  double fps = max_frame_fps;
  if (msg.contains("fps")) {
    if (!msg["fps"].is_number() || msg["fps"].get<double>() <= 0)
      return SubscribeError{"invalid_field", "fps must be a positive number", "fps"};
    fps = std::min(msg["fps"].get<double>(), max_frame_fps);
  }
  s.frame_fps = s.topics.count("frames") ? fps : 0.0;
  return s;
}

}  // namespace minder::api
