// The "recognition" config section (schema: server/config/schema/recognition.json) to the
// recogniser's and the recognition stage's parameters. Missing keys take the schema
// defaults. Throws ConfigError naming the dotted key
// ("recognition.vote.window") of a wrong type, an out-of-range value, an unknown name or an
// unknown key. Pure; thread-safe.
#pragma once

#include <minder/core/recognize/params.hpp>
#include <minder/core/recognize/recognition_stage.hpp>
#include <minder/server/strangers/stranger_params.hpp>

#include <nlohmann/json.hpp>

#include <cstddef>
#include <string>

namespace minder::server {

// The core's defaults with the schema's where the product differs from the library: the core's
// are its plain behaviour (crops from the box, which needs no landmark model; every due track
// fitted), the product's eye-aligned crops and one eye fit a frame, so that fitting keeps within
// the frame budget.
[[nodiscard]] core::recognize::RecognizerParams product_recognizer_defaults();
[[nodiscard]] core::recognize::RecognitionStageParams product_recognition_stage_defaults();

// The written-in defaults are the schema's.
struct RecognitionConfig {
  core::recognize::RecognizerParams recognizer = product_recognizer_defaults();
  core::recognize::RecognitionStageParams stage = product_recognition_stage_defaults();
  StrangerParams strangers;  // vote_window follows stage.vote.window
  std::string cohort_path = "/usr/local/share/minder/lfw_subset.npy";  // empty = no cohort
  std::size_t cohort_first = 100;                                      // images of the cohort used

  bool operator==(const RecognitionConfig&) const = default;
};

[[nodiscard]] RecognitionConfig parse_recognition_config(const nlohmann::json& recognition);

}  // namespace minder::server
