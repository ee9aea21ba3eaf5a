// The "tracker" config section (schema: server/config/schema/tracker.json) to the tracking
// stage's parameters. Missing keys take the schema defaults; the
// detector part of `base` is left as it is (it belongs to the "detector" section).
// Throws ConfigError naming the dotted key ("tracker.pf.sigma") of a wrong type, an
// out-of-range value, an unknown method or an unknown key. Pure; thread-safe.
#pragma once

#include <minder/core/track/tracking_stage.hpp>

#include <nlohmann/json.hpp>

namespace minder::server {

[[nodiscard]] core::track::TrackingStageParams parse_tracker_config(const nlohmann::json& tracker,
                                                                    core::track::TrackingStageParams base = {});

// For command-line tools: `text` is either a JSON object (it starts with '{') or the path of a
// file holding one; keys it does not give (all of them for "") take the config schema's defaults.
// `method` ("pf" | "camshift", "" = as configured) and
// `detector` (a DetectorMethod name, "" = default) override. Throws ConfigError.
[[nodiscard]] core::track::TrackingStageParams tracking_params_from(const std::string& text,
                                                                   const std::string& method,
                                                                   const std::string& detector);

}  // namespace minder::server
