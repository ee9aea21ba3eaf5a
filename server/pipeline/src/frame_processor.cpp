#include <minder/server/frame_processor.hpp>

namespace minder::server {

FrameProcessor::FrameProcessor(core::Pipeline pipeline, TrackCorrections* corrections, std::vector<Observer> observers)
    : pipeline_(std::move(pipeline)), corrections_(corrections), observers_(std::move(observers)) {}

FrameOutcome FrameProcessor::process(const core::Frame& frame) {
  FrameOutcome out{pipeline_.run(frame), {}};
  if (corrections_) corrections_->apply(out.result);
  for (const auto& observe : observers_) observe(frame, out.result);
  const core::Track* first = out.result.tracks.data();
  for (const core::Track* t : identities_.update(out.result)) out.identity_changed.push_back(static_cast<std::size_t>(t - first));
  return out;
}

}  // namespace minder::server
