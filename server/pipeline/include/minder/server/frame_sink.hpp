// FrameSink — where the frame path (FramePath) hands each processed frame: the frame, its
// FrameOutcome and its stream messages (FrameMessages::of, the control loop's decision among them,
// in minderd the events numbered), in frame order, from the thread that runs the frame path
// (minderd's perception strand, a replay's or an evaluation's loop). minderd's sinks are the
// statistics, the REST snapshots (LatestFrame), the broadcaster, the recorder and the frame
// encoder; a replay's is what prints or compares its messages; minder-eval follow's scores the
// frame against the simulated world. The control loop is not a sink: its decision is one of the
// frame's messages, so it is made before them (FramePath's control step).
//
// A sink must not block on slow I/O (the recorder queues its writes); the references live for
// the call only.
#pragma once

#include <functional>
#include <utility>
#include <vector>

#include <minder/core/types.hpp>
#include <minder/server/frame_messages.hpp>
#include <minder/server/frame_processor.hpp>

namespace minder::server {

struct ProcessedFrame {
  const core::Frame& frame;
  const FrameOutcome& outcome;
  const std::vector<StreamMessage>& messages;
};

class FrameSink {
 public:
  virtual ~FrameSink() = default;
  virtual void on_frame(const ProcessedFrame& frame) = 0;
};

// A sink made of a function (a test, a one-line consumer).
class FunctionSink final : public FrameSink {
 public:
  explicit FunctionSink(std::function<void(const ProcessedFrame&)> f) : f_(std::move(f)) {}
  void on_frame(const ProcessedFrame& frame) override { f_(frame); }

 private:
  std::function<void(const ProcessedFrame&)> f_;
};

}  // namespace minder::server
