// FramePath — the one frame path every consumer of frames runs: minderd (live and --replay),
// minder-eval replay, minder-eval follow and minder-eval pipeline. A frame goes through the
// FrameProcessor (pipeline, corrections, observers, identity changes), then the control step
// (the control loop's decision, or none), then FrameMessages (the frame's stream messages, the
// decision among them), then `finish` (minderd numbers its events there), then every sink in
// order (FrameSink). So what is broadcast, recorded, replayed and evaluated is made the same way.
//
// Not thread-safe: run() from one thread at a time, in frame order (the perception strand, or a
// replay's or an evaluation's loop). The processor and the sinks must outlive the path.
#pragma once

#include <functional>
#include <vector>

#include <nlohmann/json.hpp>

#include <minder/core/types.hpp>
#include <minder/server/frame_messages.hpp>
#include <minder/server/frame_processor.hpp>
#include <minder/server/frame_sink.hpp>

namespace minder::server {

class FramePath {
 public:
  // The control step: the control loop's decision on the processed frame (ControlLoop::decide,
  // which may first take inputs of the frame such as the laser people), or null JSON when no
  // control loop runs. Null function: no control step.
  using Control = std::function<nlohmann::json(const core::Frame&, const FrameOutcome&)>;
  // Applied to the frame's messages before any sink sees them. Null function: none.
  using Finish = std::function<void(std::vector<StreamMessage>&)>;

  FramePath(FrameProcessor& processor, std::vector<FrameSink*> sinks, Control control = {}, Finish finish = {});

  // Runs `frame` through the path and hands it to every sink; returns its outcome.
  FrameOutcome run(const core::Frame& frame);

 private:
  FrameProcessor& processor_;
  std::vector<FrameSink*> sinks_;
  Control control_;
  Finish finish_;
  FrameMessages messages_;
};

}  // namespace minder::server
