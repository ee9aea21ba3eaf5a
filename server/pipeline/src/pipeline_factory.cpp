#include <minder/server/pipeline_factory.hpp>

#include <minder/core/attention/attention_stage.hpp>
#include <minder/core/recognize/cohort.hpp>
#include <minder/core/recognize/recognition_stage.hpp>
#include <minder/core/track/tracking_stage.hpp>
#include <minder/server/config_error.hpp>
#include <minder/server/log.hpp>

#include <filesystem>
#include <stdexcept>

namespace minder::server {
namespace {

// A stage constructor's std::invalid_argument / runtime_error (bad method, missing file) as a
// ConfigError on its section, so PATCH answers 400 and start-up exits 2.
template <class F>
auto built(const char* section, F&& make) {
  try {
    return make();
  } catch (const ConfigError&) {
    throw;
  } catch (const std::exception& e) {
    throw ConfigError(section, e.what());
  }
}

}  // namespace

std::shared_ptr<core::attention::LandmarkDetector> shared_landmarks(const Config& config, PipelineServices& services) {
  const auto& params = config.attention.landmarks;
  if (!services.landmarks || services.landmarks_params != params) {
    services.landmarks = built("attention.landmarks", [&] { return core::attention::create_shared_landmark_detector(params); });
    services.landmarks_params = params;
  }
  return services.landmarks;
}

namespace {

// The background cohort of recognition.cohort, normalised for the recogniser. A missing file is
// logged, not fatal: the gallery works without it, except for a single enrolled person.
std::vector<core::recognize::LabelledFace> cohort_of(const RecognitionConfig& rc) {
  if (rc.cohort_path.empty()) return {};
  std::error_code ec;
  if (!std::filesystem::exists(rc.cohort_path, ec)) {
    MINDER_LOG(warn, "recognition") << "recognition.cohort.path: " << rc.cohort_path
                                    << " not found (scripts/setup.sh installs it); recognising a single enrolled person needs it";
    return {};
  }
  try {
    return core::recognize::cohort_background(core::recognize::read_face_cohort(rc.cohort_path, rc.cohort_first),
                                              rc.recognizer.normalize);
  } catch (const std::exception& e) {
    throw ConfigError("recognition.cohort.path", e.what());
  }
}

}  // namespace

EnrolmentParams enrolment_params(const Config& config, PipelineServices& services) {
  EnrolmentParams ep;
  ep.recognizer = config.recognition.recognizer;
  ep.background = cohort_of(config.recognition);
  ep.detector = config.detector;
  if (ep.recognizer.normalize.align_eyes) ep.landmarks = shared_landmarks(config, services);
  return ep;
}

core::Pipeline build_pipeline(const Config& config, PipelineServices& services) {
  core::Pipeline pipeline;

  auto tracking = built("tracker", [&] { return std::make_unique<core::track::TrackingStage>(config.tracking); });
  pipeline.add(std::move(tracking));

  // Recognition writes only the tracks' identities and attention only reads their boxes, so the
  // two run side by side (Pipeline::add_concurrent); the landmark detector they share is safe to.
  std::vector<std::unique_ptr<core::Stage>> after_tracking;
  const auto& recognition = config.recognition;
  after_tracking.push_back(std::make_unique<core::recognize::RecognitionStage>(
      services.models, recognition.stage,
      recognition.recognizer.normalize.align_eyes ? shared_landmarks(config, services) : nullptr));

  const auto& attention = config.attention;
  services.objects->set_scene_hfov_deg(attention.scene_hfov_deg);
  if (attention.enabled)
    after_tracking.push_back(
        core::attention::make_attention_stage(attention.stage, shared_landmarks(config, services), services.objects));
  pipeline.add_concurrent(std::move(after_tracking));
  return pipeline;
}

bool pipeline_config_changed(const ConfigChange& change) {
  return change.of(&Config::detector) || change.of(&Config::tracking) || change.of(&Config::recognition) ||
         change.of(&Config::attention);
}

}  // namespace minder::server
