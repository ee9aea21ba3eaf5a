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

struct RecognitionConfig {
  core::recognize::RecognizerParams recognizer;
  core::recognize::RecognitionStageParams stage;
  StrangerParams strangers;  // vote_window follows stage.vote.window
  std::string cohort_path = "/usr/local/share/minder/lfw_subset.npy";  // empty = no cohort
  std::size_t cohort_first = 100;                                      // images of the cohort used

  bool operator==(const RecognitionConfig&) const = default;
};

[[nodiscard]] RecognitionConfig parse_recognition_config(const nlohmann::json& recognition);

}  // namespace minder::server
