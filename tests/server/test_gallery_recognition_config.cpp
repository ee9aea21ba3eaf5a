#include <minder/server/config/recognition_config.hpp>
#include <minder/server/config_error.hpp>

#include <gtest/gtest.h>

#include <fstream>

namespace {

using minder::server::ConfigError;
using minder::server::parse_recognition_config;
using nlohmann::json;

std::string key_of(const json& j) {
  try {
    (void)parse_recognition_config(j);
  } catch (const ConfigError& e) {
    return e.key;
  }
  return "";
}

TEST(RecognitionConfig, EmptySectionKeepsDefaults) {
  const auto c = parse_recognition_config(json::object());
  EXPECT_EQ(c.recognizer.method, minder::core::recognize::Method::dcv);
  EXPECT_EQ(c.stage.vote.window, 10);
}

TEST(RecognitionConfig, ReadsNestedValues) {
  const auto c = parse_recognition_config(json::parse(
      R"({"method":"lbph","normalize":{"width":40,"lighting":"clahe"},"vote":{"window":6,"min_votes":2,"unname_ratio":1.5},
          "threshold":{"margin":0.8},"dcv":{"features":"pixels"}})"));
  EXPECT_EQ(c.recognizer.method, minder::core::recognize::Method::lbph);
  EXPECT_EQ(c.recognizer.normalize.size.width, 40);
  EXPECT_EQ(c.recognizer.normalize.lighting, minder::core::recognize::Lighting::clahe);
  EXPECT_EQ(c.stage.vote.window, 6);
  EXPECT_DOUBLE_EQ(c.stage.vote.unname_ratio, 1.5);
  EXPECT_DOUBLE_EQ(c.recognizer.threshold.margin, 0.8);
  EXPECT_EQ(c.recognizer.dcv.features, minder::core::recognize::FeatureKind::pixels);
}

TEST(RecognitionConfig, ErrorsNameTheDottedKey) {
  EXPECT_EQ(key_of(json::parse(R"({"method":"svm"})")), "recognition.method");
  EXPECT_EQ(key_of(json::parse(R"({"vote":{"window":0}})")), "recognition.vote.window");
  EXPECT_EQ(key_of(json::parse(R"({"vote":{"window":4,"min_votes":5}})")), "recognition.vote.min_votes");
  EXPECT_EQ(key_of(json::parse(R"({"vote":{"unname_ratio":0.5}})")), "recognition.vote.unname_ratio");
  EXPECT_EQ(key_of(json::parse(R"({"normalize":{"lighting":7}})")), "recognition.normalize.lighting");
  EXPECT_EQ(key_of(json::parse(R"({"threshold":{"bogus":1}})")), "recognition.threshold.bogus");
  EXPECT_EQ(key_of(json::parse(R"({"dcv":{"lbp_cell":64}})")), "recognition.dcv.lbp_cell");
}

TEST(RecognitionConfig, SchemaDefaultsMatchTheParser) {
  std::ifstream in(std::string(MINDER_SOURCE_DIR) + "/server/config/schema/recognition.json");
  ASSERT_TRUE(in);
  const json schema = json::parse(in);
  // Build the document of every leaf's default: parsing it must change nothing.
  std::function<json(const json&)> defaults = [&](const json& s) {
    if (s.value("type", json()) != "object") return s.at("default");
    json out = json::object();
    for (const auto& [k, v] : s.at("properties").items()) out[k] = defaults(v);
    return out;
  };
  const auto c = parse_recognition_config(defaults(schema));
  EXPECT_EQ(c, minder::server::RecognitionConfig{}) << "the written-in defaults are the schema's";
}

TEST(RecognitionConfig, ReadsTheStrangersSection) {
  const auto c = parse_recognition_config(json::parse(
      R"({"vote":{"window":7},"strangers":{"enabled":true,"retention_days":0.5,"max_strangers":3,
          "thumbnails_per_stranger":2,"crops_per_sighting":1,"max_distance":0.4}})"));
  EXPECT_TRUE(c.strangers.enabled);
  EXPECT_DOUBLE_EQ(c.strangers.retention_days, 0.5);
  EXPECT_EQ(c.strangers.max_strangers, 3);
  EXPECT_EQ(c.strangers.thumbnails_per_stranger, 2);
  EXPECT_EQ(c.strangers.crops_per_sighting, 1);
  EXPECT_DOUBLE_EQ(c.strangers.grouping.max_distance, 0.4);
  EXPECT_EQ(c.strangers.vote_window, 7);  // follows the vote
  EXPECT_EQ(key_of(json::parse(R"({"strangers":{"enabled":"yes"}})")), "recognition.strangers.enabled");
  EXPECT_EQ(key_of(json::parse(R"({"strangers":{"retention_days":0}})")), "recognition.strangers.retention_days");
  EXPECT_EQ(key_of(json::parse(R"({"strangers":{"max_distance":3}})")), "recognition.strangers.max_distance");
  EXPECT_EQ(key_of(json::parse(R"({"strangers":{"keep":true}})")), "recognition.strangers.keep");
}

TEST(RecognitionConfig, ReadsTheBackgroundCohortAndTheStrangerFloor) {
  const auto c = parse_recognition_config(json::parse(
      R"({"cohort":{"path":"/srv/faces","first":40},"threshold":{"max_stranger_accept":0.002}})"));
  EXPECT_EQ(c.cohort_path, "/srv/faces");
  EXPECT_EQ(c.cohort_first, 40u);
  EXPECT_DOUBLE_EQ(c.recognizer.threshold.max_stranger_accept, 0.002);
  EXPECT_TRUE(parse_recognition_config(json::parse(R"({"cohort":{"path":null}})")).cohort_path.empty());
  EXPECT_EQ(key_of(json::parse(R"({"cohort":{"path":""}})")), "recognition.cohort.path");
  EXPECT_EQ(key_of(json::parse(R"({"cohort":{"first":0}})")), "recognition.cohort.first");
  EXPECT_EQ(key_of(json::parse(R"({"threshold":{"max_stranger_accept":1.5}})")), "recognition.threshold.max_stranger_accept");
}

}  // namespace
