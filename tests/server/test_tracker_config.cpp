// The tracker section's keys: the box conventions (tracker.face_box, tracker.follow_box), the particle filter's silence
// bridge and scale smoothing (tracker.pf.*), the second region detector, max_undetected_s and the candidate births
// (tracker.candidates).
#include <minder/server/config/tracker_config.hpp>
#include <minder/server/config_error.hpp>

#include <gtest/gtest.h>

namespace {

namespace ms = minder::server;
using minder::core::DetectorMethod;
using nlohmann::json;

std::string error_key(const json& section) {
  try {
    (void)ms::parse_tracker_config(section);
  } catch (const ms::ConfigError& e) {
    return e.key;
  }
  return "";
}

TEST(TrackerConfig, ReadsTheFaceBoxAndTheBridgeKeys) {
  const auto p = ms::parse_tracker_config(json::parse(
      R"({"face_box":{"offset_x":0,"offset_y":-0.1,"width":1,"height":1.3},
          "follow_box":{"offset_x":0.02,"width":1.1,"height":1.2},
          "pf":{"bridge_gain":0,"bridge_after_s":0.5,"detection_size_gain":1}})"));
  EXPECT_DOUBLE_EQ(p.tracker.face_box.offset_x, 0.0);
  EXPECT_DOUBLE_EQ(p.tracker.face_box.offset_y, -0.1);
  EXPECT_DOUBLE_EQ(p.tracker.face_box.width, 1.0);
  EXPECT_DOUBLE_EQ(p.tracker.face_box.height, 1.3);
  EXPECT_DOUBLE_EQ(p.tracker.follow_box.offset_x, 0.02);
  EXPECT_DOUBLE_EQ(p.tracker.follow_box.width, 1.1);
  EXPECT_DOUBLE_EQ(p.tracker.follow_box.height, 1.2);
  EXPECT_DOUBLE_EQ(p.tracker.pf.bridge_gain, 0.0);
  EXPECT_DOUBLE_EQ(p.tracker.pf.bridge_after_s, 0.5);
  EXPECT_DOUBLE_EQ(p.tracker.pf.detection_size_gain, 1.0);
}

TEST(TrackerConfig, EmptySectionKeepsTheCoreDefaults) {
  const auto p = ms::parse_tracker_config(json::object());
  const minder::core::track::TrackerParams d;
  EXPECT_DOUBLE_EQ(p.tracker.face_box.width, d.face_box.width);
  EXPECT_DOUBLE_EQ(p.tracker.face_box.height, d.face_box.height);
  EXPECT_DOUBLE_EQ(p.tracker.follow_box.width, d.follow_box.width);
  EXPECT_DOUBLE_EQ(p.tracker.pf.bridge_gain, d.pf.bridge_gain);
}

TEST(TrackerConfig, RejectsABadFaceBoxOrBridgeNamingTheKey) {
  EXPECT_EQ(error_key(json::parse(R"({"face_box":{"width":0}})")), "tracker.face_box.width");
  EXPECT_EQ(error_key(json::parse(R"({"face_box":{"height":-1}})")), "tracker.face_box.height");
  EXPECT_EQ(error_key(json::parse(R"({"face_box":{"aspect":1.2}})")), "tracker.face_box.aspect");
  EXPECT_EQ(error_key(json::parse(R"({"follow_box":{"width":0}})")), "tracker.follow_box.width");
  EXPECT_EQ(error_key(json::parse(R"({"pf":{"bridge_gain":1.5}})")), "tracker.pf.bridge_gain");
  EXPECT_EQ(error_key(json::parse(R"({"pf":{"bridge_after_s":-1}})")), "tracker.pf.bridge_after_s");
}

TEST(TrackerConfig, RegionDetectorIsOffByDefaultAndTakesADetectorMethod) {
  EXPECT_FALSE(ms::parse_tracker_config(json::object()).region_detector);
  EXPECT_EQ(ms::parse_tracker_config({{"region_detector", "haar"}}).region_detector, DetectorMethod::haar);
  minder::core::track::TrackingStageParams base;
  base.region_detector = DetectorMethod::haar;
  EXPECT_FALSE(ms::parse_tracker_config({{"region_detector", ""}}, base).region_detector) << "\"\" turns it off";
}

TEST(TrackerConfig, AnUnknownRegionDetectorNamesTheKey) {
  EXPECT_EQ(error_key({{"region_detector", "sonar"}}), "tracker.region_detector");
}

TEST(TrackerConfig, MaxUndetectedIsOffByDefaultAndNeverNegative) {
  EXPECT_EQ(ms::parse_tracker_config(json::object()).tracker.max_undetected_s, 0.0);
  EXPECT_EQ(ms::parse_tracker_config({{"max_undetected_s", 1.5}}).tracker.max_undetected_s, 1.5);
  EXPECT_EQ(error_key({{"max_undetected_s", -1}}), "tracker.max_undetected_s");
}

TEST(TrackerConfig, CandidateBirthsAreOnByDefaultAndEveryKeyIsRead) {
  EXPECT_TRUE(ms::parse_tracker_config(json::object()).tracker.candidates.enabled);
  const auto c = ms::parse_tracker_config(json::parse(
                                              R"({"candidates":{"enabled":false,"confirm_hits":6,"max_gap_s":0.3,"timeout_s":2}})"))
                     .tracker.candidates;
  EXPECT_FALSE(c.enabled);
  EXPECT_EQ(c.confirm_hits, 6);
  EXPECT_DOUBLE_EQ(c.max_gap_s, 0.3);
  EXPECT_DOUBLE_EQ(c.timeout_s, 2.0);
}

TEST(TrackerConfig, SettledRegionIntervalIsOneByDefaultAndAtLeastOne) {
  EXPECT_EQ(ms::parse_tracker_config(json::object()).region_detect_settled_interval, 1);
  EXPECT_EQ(ms::parse_tracker_config({{"region_detect_settled_interval", 3}}).region_detect_settled_interval, 3);
  EXPECT_EQ(error_key({{"region_detect_settled_interval", 0}}), "tracker.region_detect_settled_interval");
}

TEST(TrackerConfig, BadCandidateKeysNameTheirKey) {
  EXPECT_EQ(error_key({{"candidates", {{"confirm_hits", 0}}}}), "tracker.candidates.confirm_hits");
  EXPECT_EQ(error_key({{"candidates", {{"max_gap_s", 0}}}}), "tracker.candidates.max_gap_s");
  EXPECT_EQ(error_key({{"candidates", {{"timeout_s", -1}}}}), "tracker.candidates.timeout_s");
  EXPECT_EQ(error_key({{"candidates", {{"enabled", "yes"}}}}), "tracker.candidates.enabled");
  EXPECT_EQ(error_key({{"candidates", {{"births", true}}}}), "tracker.candidates.births");
}

}  // namespace
