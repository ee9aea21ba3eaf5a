// The "attention" config section (schema: server/config/schema/attention.json) as the core's
// attention parameters. Pure and thread-safe.
#pragma once

#include <minder/core/attention/attention_stage.hpp>
#include <minder/core/attention/landmark_detector.hpp>

#include <nlohmann/json.hpp>

#include <string>

namespace minder::server {

// The core's stage defaults with the schema's fit schedule: the core fits every face on every
// frame (what its tests and the vfoa evaluation measure), the product one face a frame, each at
// most every second frame, so that landmark fitting keeps within the frame budget.
[[nodiscard]] core::attention::AttentionStageParams product_attention_stage_defaults();

// The written-in defaults are the schema's.
struct AttentionConfig {
  bool enabled = true;
  core::attention::LandmarkParams landmarks;
  core::attention::AttentionStageParams stage = product_attention_stage_defaults();
  double scene_hfov_deg = 60.0;  // for ObjectRegistry's constructor
  std::string scene_source;      // Afroze & Hoque's second camera (a source spec); empty = none

  bool operator==(const AttentionConfig&) const = default;
};

// Missing keys take the schema defaults. An unknown key, a wrong type, a value out of range, an
// unknown name or a half-given camera throws ConfigError with the dotted key
// ("attention.landmarks.method", "attention.camera"). Model files are not opened here: the
// landmark factory does that and names the file.
[[nodiscard]] AttentionConfig attention_config_from_json(const nlohmann::json& section);

}  // namespace minder::server
