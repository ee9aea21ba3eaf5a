// The stream's client message read into a subscription or the error the client gets.
#include "subscribe_message.hpp"

#include <gtest/gtest.h>

#include <string>
#include <variant>

namespace ma = minder::api;

namespace {

ma::SubscribeError error_of(const std::string& text) {
  const auto parsed = ma::parse_subscribe(text, 15.0);
  if (const auto* e = std::get_if<ma::SubscribeError>(&parsed)) return *e;
  ADD_FAILURE() << text << " was accepted";
  return {};
}

}  // namespace

TEST(SubscribeMessage, ReadsTopicsAndCapsTheFrameRate) {
  const auto parsed = ma::parse_subscribe(R"({"subscribe":["frames","tracks"],"fps":100})", 15.0);
  ASSERT_TRUE(std::holds_alternative<ma::Subscription>(parsed));
  const auto& s = std::get<ma::Subscription>(parsed);
  EXPECT_EQ(s.topics, (std::set<std::string>{"frames", "tracks"}));
  EXPECT_EQ(s.frame_fps, 15.0);
  const auto no_frames = std::get<ma::Subscription>(ma::parse_subscribe(R"({"subscribe":["tracks"],"fps":2})", 15.0));
  EXPECT_EQ(no_frames.frame_fps, 0.0);
}

TEST(SubscribeMessage, NamesTheFieldOfEachMistake) {
  EXPECT_EQ(error_of(R"({"subscribe":"tracks"})").field, "subscribe");
  EXPECT_EQ(error_of(R"({"subscribe":["nope"]})").code, "invalid_field");
  EXPECT_EQ(error_of(R"({"subscribe":["frames"],"fps":0})").field, "fps");
  EXPECT_EQ(error_of(R"([1,2])").code, "bad_message");
  EXPECT_EQ(error_of("{").code, "bad_json");
}

// nlohmann::json reports a number beyond a double's range as out_of_range, not as a parse error;
// it is still a message that is not JSON the stream can take, never an exception out of the session.
TEST(SubscribeMessage, ANumberBeyondADoubleIsBadJson) {
  EXPECT_EQ(error_of("1e309").code, "bad_json");
  EXPECT_EQ(error_of(R"({"subscribe":["frames"],"fps":-1e400})").code, "bad_json");
}
