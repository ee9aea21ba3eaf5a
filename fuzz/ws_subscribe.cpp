// The WebSocket stream's client message, {"subscribe":[topics…],"fps":N}: any text is either a
// subscription to known topics at a rate within the server's maximum, or a documented error.
#include "fuzz_support.hpp"

#include "subscribe_message.hpp"

#include <minder/api/broadcaster.hpp>

#include <algorithm>
#include <string>

using namespace minder::api;
using minder::fuzz::require;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(minder::fuzz::as_text({data, size}));
  constexpr double kMaxFps = 15.0;
  const auto parsed = parse_subscribe(text, kMaxFps);
  if (const auto* e = std::get_if<SubscribeError>(&parsed)) {
    require(e->code == "bad_json" || e->code == "bad_message" || e->code == "invalid_field", "a documented error code");
    require(e->code == "bad_json" ? e->field.empty() : (e->field == "subscribe" || e->field == "fps"),
            "the error names its field");
    return 0;
  }
  const auto& s = std::get<Subscription>(parsed);
  const auto& known = stream_topics();
  for (const auto& t : s.topics) require(std::find(known.begin(), known.end(), t) != known.end(), "only known topics");
  if (s.topics.count("frames"))
    require(s.frame_fps > 0.0 && s.frame_fps <= kMaxFps, "a frame rate within (0, max]");
  else
    require(s.frame_fps == 0.0, "no frame rate without frames");
  return 0;
}
