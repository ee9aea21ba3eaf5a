#include <minder/server/replay/replay_session.hpp>

#include <thread>

#include <boost/asio/thread_pool.hpp>

#include <minder/core/pipeline.hpp>
#include <minder/server/config/config_store.hpp>
#include <minder/server/control/control_loop.hpp>
#include <minder/server/pipeline_factory.hpp>
#include <minder/server/record/device_view.hpp>
#include <minder/server/replay/recorded_gallery.hpp>
#include <minder/server/frame_path.hpp>
#include <minder/server/frame_processor.hpp>

namespace minder::server {
using nlohmann::json;

std::shared_ptr<const Config> replay_config(const Recording& recording, const json& overrides) {
  json recorded = recording.config;
  recorded.erase("data_dir");
  if (recorded.contains("api")) recorded["api"].erase("listen");
  return ConfigStore(recorded, overrides, std::nullopt).typed();
}

namespace {

// A control loop ran live when the recorder stored device views (on the simulated robot the
// devices are the rig's, so the recorded "devices" section says nothing), or — the server's rule —
// when the configured devices can move something.
bool had_control_loop(const Recording& recording, const Config& config) {
  for (const auto& f : recording.frames)
    if (f.devices.is_object()) return true;
  return config.devices.ptz || config.devices.motors;
}

}  // namespace

void RecordedMessages::on_frame(const ProcessedFrame& frame) {
  for (const auto& m : frame.messages)
    if (recorded_topic(m.topic)) {
      each_(m.body);
      ++count_;
    }
}

ReplaySummary replay_recording(const Recording& recording, const ReplayOptions& options, FrameSink& sink) {
  const auto config = replay_config(recording, options.config_overrides);
  PipelineServices services;
  // The recorded gallery reaches the pipeline the way the retrainer's models do live: through a
  // ModelFeed, which applies each snapshot from the frame the live run first used it on.
  auto recorded_models = std::make_shared<core::recognize::ModelHolder>();
  FrameProcessor processor(build_pipeline(*config, services), nullptr, {}, ModelFeed{recorded_models, services.models});
  RecordedGallery gallery(recording.gallery);

  std::shared_ptr<ReplayDeviceView> view;
  boost::asio::thread_pool control_thread(1);  // the control loop's strand runs here; outlives the loop
  std::unique_ptr<ControlLoop> control;
  if (had_control_loop(recording, *config)) {
    ControlParams params = config->control;
    // The lockstep replay may take longer per frame than the live run; its wall-clock stall
    // watchdog must never fire, or the output would depend on the machine's speed.
    params.stall_timeout = std::chrono::hours(24 * 365);
    view = std::make_shared<ReplayDeviceView>();
    control = std::make_unique<ControlLoop>(control_thread.get_executor(), view, params);
  }

  FramePath path(processor, {&sink}, [&control](const core::Frame&, const FrameOutcome& outcome) {
    // Waits for the decision: the replay stays in step with the loop.
    return control ? control->decide(outcome.result) : json(nullptr);
  });
  ReplaySummary summary;
  const auto origin = std::chrono::steady_clock::now();
  for (const auto& rf : recording.frames) {
    if (options.pacing == hw::ReplayPacing::recorded) std::this_thread::sleep_until(origin + std::chrono::nanoseconds(rf.t_ns));
    gallery.advance_to(rf.seq, *recorded_models);
    if (control) {
      // The frame's recorded device view answers the loop's questions on this frame.
      view->set_frame(rf.devices);
      for (std::size_t i = view->stalls(); i > 0; --i) control->perception_stalled();
    }
    (void)path.run(core::Frame{rf.seq, rf.t, load_frame(rf)});
    ++summary.frames;
  }
  if (view) summary.device_divergences = view->divergences();
  return summary;
}

}  // namespace minder::server
