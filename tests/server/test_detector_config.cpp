#include <minder/server/config/detector_config.hpp>
#include <minder/server/config/schema.hpp>
#include <minder/server/config_error.hpp>

#include <gtest/gtest.h>

namespace ms = minder::server;
namespace mc = minder::core;
using nlohmann::json;

namespace {

std::string error_key(const json& section) {
  try {
    (void)ms::detector_params_from_json(section);
  } catch (const ms::ConfigError& e) {
    return e.key;
  }
  return "";
}

}  // namespace

TEST(DetectorConfig, EmptySectionKeepsTheDefaults) {
  const mc::DetectorParams p = ms::detector_params_from_json(json::object());
  const mc::DetectorParams d;
  EXPECT_EQ(p.method, mc::DetectorMethod::fused);
  EXPECT_EQ(p.fused.cascade, d.fused.cascade);
  EXPECT_DOUBLE_EQ(p.haar.scale_factor, d.haar.scale_factor);
  EXPECT_TRUE(p.dnn.model.empty());
}

TEST(DetectorConfig, ReadsEveryMethodSection) {
  const mc::DetectorParams p = ms::detector_params_from_json(json::parse(R"({
    "method": "dnn", "dnn_model": "/m/face.pb",
    "haar": {"grouping": "paper", "scale_factor": 1.25, "min_neighbors": 2, "min_size": 20},
    "skin": {"rule": "ycrcb", "median_kernel": 3, "min_ratio": 1.2},
    "dnn": {"config": null, "min_confidence": 0.6},
    "hog": {"upsample": 1},
    "fused": {"min_skin_share": 0.2, "verify_size": 120, "candidate_between_levels": false}})"));
  EXPECT_EQ(p.method, mc::DetectorMethod::dnn);
  EXPECT_EQ(p.dnn.model, "/m/face.pb");
  EXPECT_EQ(p.haar.grouping, mc::HaarGrouping::paper);
  EXPECT_DOUBLE_EQ(p.haar.scale_factor, 1.25);
  EXPECT_EQ(p.haar.min_size, 20);
  EXPECT_EQ(p.skin.rule, mc::SkinRule::ycrcb);
  EXPECT_EQ(p.skin.median_kernel, 3);
  EXPECT_DOUBLE_EQ(p.dnn.min_confidence, 0.6);
  EXPECT_EQ(p.hog.upsample, 1);
  EXPECT_EQ(p.fused.verify_size, 120);
  EXPECT_FALSE(p.fused.candidate_between_levels);
}

TEST(DetectorConfig, ErrorsNameTheDottedKey) {
  EXPECT_EQ(error_key(json{{"method", "viola"}}), "detector.method");
  EXPECT_EQ(error_key(json{{"method", "dnn"}}), "detector.dnn_model");
  EXPECT_EQ(error_key(json{{"colour", true}}), "detector.colour");
  EXPECT_EQ(error_key(json{{"haar", {{"scale_factor", 0.9}}}}), "detector.haar.scale_factor");
  EXPECT_EQ(error_key(json{{"haar", {{"min_size", "big"}}}}), "detector.haar.min_size");
  EXPECT_EQ(error_key(json{{"skin", {{"median_kernel", 4}}}}), "detector.skin.median_kernel");
  EXPECT_EQ(error_key(json{{"skin", {{"rule", "hsv"}}}}), "detector.skin.rule");
  EXPECT_EQ(error_key(json{{"fused", 3}}), "detector.fused");
  EXPECT_EQ(error_key(json::array()), "detector");
}

TEST(DetectorConfig, SchemaDefaultsAgreeWithTheParamsDefaults) {
  const json* schema = ms::schema_at(ms::config_schema(), "detector");
  ASSERT_NE(schema, nullptr);
  const json filled = ms::with_defaults(*schema, json::object());
  ms::validate(*schema, filled, "detector");
  const mc::DetectorParams p = ms::detector_params_from_json(filled);
  const mc::DetectorParams d;
  EXPECT_EQ(p.method, d.method);
  EXPECT_EQ(p.haar.cascade, d.haar.cascade);
  EXPECT_EQ(p.haar.min_neighbors, d.haar.min_neighbors);
  EXPECT_DOUBLE_EQ(p.haar.scale_factor, d.haar.scale_factor);
  EXPECT_EQ(p.haar.min_size, d.haar.min_size);
  EXPECT_EQ(p.skin.rule, d.skin.rule);
  EXPECT_DOUBLE_EQ(p.skin.min_score, d.skin.min_score);
  EXPECT_DOUBLE_EQ(p.dnn.min_confidence, d.dnn.min_confidence);
  EXPECT_EQ(p.hog.upsample, d.hog.upsample);
  EXPECT_EQ(p.fused.cascade, d.fused.cascade);
  EXPECT_DOUBLE_EQ(p.fused.scale_factor, d.fused.scale_factor);
  EXPECT_EQ(p.fused.min_neighbors, d.fused.min_neighbors);
  EXPECT_EQ(p.fused.min_size, d.fused.min_size);
  EXPECT_DOUBLE_EQ(p.fused.min_skin_share, d.fused.min_skin_share);
  EXPECT_DOUBLE_EQ(p.fused.verify_margin, d.fused.verify_margin);
  EXPECT_EQ(p.fused.verify_size, d.fused.verify_size);
  EXPECT_DOUBLE_EQ(p.fused.verify_min_score, d.fused.verify_min_score);
  EXPECT_EQ(p.fused.candidate_between_levels, d.fused.candidate_between_levels);
}
