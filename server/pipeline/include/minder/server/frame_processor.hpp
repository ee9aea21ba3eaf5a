// FrameProcessor — one camera frame through perception, the same for minderd, a replay and the
// evaluations: the pipeline, then the user's corrections (TrackCorrections), then the observers
// that read the frame with its answers (the enrolment samplers), then which tracks' identities
// changed. FramePath runs it first; its FrameOutcome goes on to FrameMessages, which makes the
// frame's stream messages for every sink (broadcast, recording, replay output, evaluation).
//
// With a ModelFeed the recognition model changes only between frames: process() first hands the
// newest trained model to the pipeline, and the outcome of the first frame recognised with it
// carries it (`new_model`), so a recording knows from which frame on a gallery applies and a
// replay can apply it at that same frame.
//
// Not thread-safe: process() and set_pipeline() from one thread (the perception strand, or the
// replay or evaluation loop). The corrections object is itself thread-safe (set from the API).
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include <minder/core/pipeline.hpp>
#include <minder/core/recognize/model_holder.hpp>
#include <minder/core/types.hpp>
#include <minder/server/identity_changes.hpp>
#include <minder/server/track_corrections.hpp>

namespace minder::server {

struct FrameOutcome {
  core::FrameResult result;                      // with the corrections applied
  std::vector<std::size_t> identity_changed;     // indexes into result.tracks whose answer changed
  // The recognition model, on the first frame recognised with it (with a ModelFeed); else null.
  std::shared_ptr<const core::recognize::RecognitionModel> new_model;
};

// Where trained models arrive (the retrainer, or a replay's recorded gallery) and the holder the
// pipeline's recognition stage reads, which only FrameProcessor::process() stores into.
struct ModelFeed {
  std::shared_ptr<const core::recognize::ModelHolder> trained;
  std::shared_ptr<core::recognize::ModelHolder> pipeline;
};

class FrameProcessor {
 public:
  // Called on every frame after the corrections, in order (a sampler collecting crops).
  using Observer = std::function<void(const core::Frame&, const core::FrameResult&)>;

  // `corrections` (may be null: none) must outlive the processor.
  explicit FrameProcessor(core::Pipeline pipeline, TrackCorrections* corrections = nullptr,
                          std::vector<Observer> observers = {}, std::optional<ModelFeed> models = std::nullopt);

  [[nodiscard]] FrameOutcome process(const core::Frame& frame);
  // A rebuilt pipeline (a changed config); the identity changes carry on.
  void set_pipeline(core::Pipeline pipeline) { pipeline_ = std::move(pipeline); }

 private:
  core::Pipeline pipeline_;
  TrackCorrections* corrections_;
  std::vector<Observer> observers_;
  std::optional<ModelFeed> models_;
  std::shared_ptr<const core::recognize::RecognitionModel> model_;  // the one the pipeline has (with models_)
  IdentityChanges identities_;
};

}  // namespace minder::server
