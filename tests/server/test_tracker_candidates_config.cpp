// tracker.candidates: births from the detector's candidates, on by default, each key read and
// range-checked with the dotted key in the error.
#include <minder/server/config/tracker_config.hpp>
#include <minder/server/config_error.hpp>

#include <gtest/gtest.h>

namespace {

namespace ms = minder::server;
using nlohmann::json;

std::string error_key(const json& section) {
  try {
    (void)ms::parse_tracker_config(section);
  } catch (const ms::ConfigError& e) {
    return e.key;
  }
  return "";
}

TEST(TrackerCandidatesConfig, OnByDefaultAndEveryKeyRead) {
  EXPECT_TRUE(ms::parse_tracker_config(json::object()).tracker.candidates.enabled);
  const auto c = ms::parse_tracker_config(json::parse(
                                              R"({"candidates":{"enabled":false,"confirm_hits":6,"max_gap_s":0.3,"timeout_s":2}})"))
                     .tracker.candidates;
  EXPECT_FALSE(c.enabled);
  EXPECT_EQ(c.confirm_hits, 6);
  EXPECT_DOUBLE_EQ(c.max_gap_s, 0.3);
  EXPECT_DOUBLE_EQ(c.timeout_s, 2.0);
}

TEST(TrackerCandidatesConfig, BadValuesNameTheirKey) {
  EXPECT_EQ(error_key({{"candidates", {{"confirm_hits", 0}}}}), "tracker.candidates.confirm_hits");
  EXPECT_EQ(error_key({{"candidates", {{"max_gap_s", 0}}}}), "tracker.candidates.max_gap_s");
  EXPECT_EQ(error_key({{"candidates", {{"timeout_s", -1}}}}), "tracker.candidates.timeout_s");
  EXPECT_EQ(error_key({{"candidates", {{"enabled", "yes"}}}}), "tracker.candidates.enabled");
  EXPECT_EQ(error_key({{"candidates", {{"births", true}}}}), "tracker.candidates.births");
}

}  // namespace
