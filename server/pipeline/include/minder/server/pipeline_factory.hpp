// Builds the perception pipeline — tracking (detection + tracker), recognition, attention, in
// that order — from the effective config, and says whether a config change needs it rebuilt.
//
// Heavy or shared parts live in PipelineServices, which outlive any one pipeline: the current
// recognition model (swapped by the retrainer), the object registry (also edited over REST),
// and the landmark model (about 100 MB, loaded once per landmarks config rather than per rebuild).
//
// The landmark model also serves the recognition stage and the enrolment for eye alignment
// (recognition.normalize.align_eyes); it is loaded when any of them needs it, and is safe to
// share between threads.
//
// build_pipeline throws ConfigError when a stage cannot be built from its section (unknown
// method, missing model file). Called before the server starts and on the perception strand.
#pragma once

#include <minder/core/attention/landmark_detector.hpp>
#include <minder/core/attention/object_registry.hpp>
#include <minder/core/pipeline.hpp>
#include <minder/core/recognize/model_holder.hpp>
#include <minder/server/config/config.hpp>
#include <minder/server/enrolment.hpp>

#include <memory>

namespace minder::server {

struct PipelineServices {
  std::shared_ptr<core::recognize::ModelHolder> models = std::make_shared<core::recognize::ModelHolder>();
  std::shared_ptr<core::attention::ObjectRegistry> objects = std::make_shared<core::attention::ObjectRegistry>();
  // Cached landmark detector and the attention.landmarks parameters it was built from.
  std::shared_ptr<core::attention::LandmarkDetector> landmarks;
  core::attention::LandmarkParams landmarks_params;
};

// The landmark detector for `attention.landmarks`, loaded on first use and whenever that section
// changes. Throws ConfigError("attention.landmarks") when the model cannot be loaded.
[[nodiscard]] std::shared_ptr<core::attention::LandmarkDetector> shared_landmarks(const Config& config,
                                                                                PipelineServices& services);
// The enrolment's parameters from the effective config: the recogniser's normalisation (with
// the landmark detector when it aligns by the eyes) and the detector that finds upload faces.
[[nodiscard]] EnrolmentParams enrolment_params(const Config& config, PipelineServices& services);
[[nodiscard]] core::Pipeline build_pipeline(const Config& config, PipelineServices& services);
[[nodiscard]] bool pipeline_config_changed(const ConfigChange& change);

}  // namespace minder::server
