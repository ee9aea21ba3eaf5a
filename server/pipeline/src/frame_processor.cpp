#include <minder/server/frame_processor.hpp>

namespace minder::server {

FrameProcessor::FrameProcessor(core::Pipeline pipeline, TrackCorrections* corrections, std::vector<Observer> observers,
                               std::optional<ModelFeed> models)
    : pipeline_(std::move(pipeline)), corrections_(corrections), observers_(std::move(observers)), models_(std::move(models)) {}

FrameOutcome FrameProcessor::process(const core::Frame& frame) {
  std::shared_ptr<const core::recognize::RecognitionModel> new_model;
  if (models_) {
    if (auto trained = models_->trained->load(); trained != model_) {
      models_->pipeline->store(trained);
      model_ = trained;
      new_model = std::move(trained);
    }
  }
  FrameOutcome out{pipeline_.run(frame), {}, std::move(new_model)};
  if (corrections_) corrections_->apply(out.result);
  for (const auto& observe : observers_) observe(frame, out.result);
  const core::Track* first = out.result.tracks.data();
  for (const core::Track* t : identities_.update(out.result)) out.identity_changed.push_back(static_cast<std::size_t>(t - first));
  return out;
}

}  // namespace minder::server
