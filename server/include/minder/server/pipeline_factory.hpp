// Builds the perception pipeline (the stages, in order) from the effective config, and says
// whether a config change needs the pipeline rebuilt. Throws ConfigError when a stage cannot be
// built from its section (e.g. a model file that does not exist). Called on the perception
// strand (rebuilds) or before the server starts.
#pragma once

#include <minder/core/pipeline.hpp>

#include <nlohmann/json.hpp>

namespace minder::server {

[[nodiscard]] core::Pipeline build_pipeline(const nlohmann::json& config);
[[nodiscard]] bool pipeline_config_changed(const nlohmann::json& before, const nlohmann::json& after);

}  // namespace minder::server
