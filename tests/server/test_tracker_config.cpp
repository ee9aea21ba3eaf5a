#include <minder/server/config/tracker_config.hpp>
#include <minder/server/config_error.hpp>

#include <gtest/gtest.h>

namespace {

using minder::core::DetectorMethod;
using minder::server::ConfigError;
using minder::server::parse_tracker_config;
using nlohmann::json;

TEST(TrackerConfig, RegionDetectorIsOffByDefaultAndTakesADetectorMethod) {
  EXPECT_FALSE(parse_tracker_config(json::object()).region_detector);
  EXPECT_EQ(parse_tracker_config({{"region_detector", "haar"}}).region_detector, DetectorMethod::haar);
  minder::core::track::TrackingStageParams base;
  base.region_detector = DetectorMethod::haar;
  EXPECT_FALSE(parse_tracker_config({{"region_detector", ""}}, base).region_detector) << "\"\" turns it off";
}

TEST(TrackerConfig, AnUnknownRegionDetectorNamesTheKey) {
  try {
    (void)parse_tracker_config({{"region_detector", "sonar"}});
    FAIL() << "accepted an unknown method";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key, "tracker.region_detector");
  }
}

}  // namespace

namespace {

TEST(TrackerConfig, MaxUndetectedIsOffByDefaultAndNeverNegative) {
  EXPECT_EQ(parse_tracker_config(json::object()).tracker.max_undetected_s, 0.0);
  EXPECT_EQ(parse_tracker_config({{"max_undetected_s", 1.5}}).tracker.max_undetected_s, 1.5);
  EXPECT_THROW((void)parse_tracker_config({{"max_undetected_s", -1}}), ConfigError);
}

}  // namespace
