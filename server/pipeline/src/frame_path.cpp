#include <minder/server/frame_path.hpp>

namespace minder::server {

FramePath::FramePath(FrameProcessor& processor, std::vector<FrameSink*> sinks, Control control, Finish finish)
    : processor_(processor), sinks_(std::move(sinks)), control_(std::move(control)), finish_(std::move(finish)) {}

FrameOutcome FramePath::run(const core::Frame& frame) {
  FrameOutcome outcome = processor_.process(frame);
  const nlohmann::json decision = control_ ? control_(frame, outcome) : nlohmann::json(nullptr);
  std::vector<StreamMessage> messages = messages_.of(outcome, decision);
  if (finish_) finish_(messages);
  const ProcessedFrame processed{frame, outcome, messages};
  for (FrameSink* sink : sinks_) sink->on_frame(processed);
  return outcome;
}

}  // namespace minder::server
