// A perception stage: one step of the per-frame pipeline (detect, track, recognise, ...).
// Contract: process() reads the frame and the results of earlier stages in `result` and adds
// its own. A stage is used from one thread at a time (the perception strand); it need not be
// thread-safe. It may throw cv::Exception or std::exception: the Pipeline records the failure
// on the frame and carries on with the next stage.
#pragma once

#include <minder/core/types.hpp>

#include <string_view>

namespace minder::core {

class Stage {
 public:
  virtual ~Stage() = default;
  [[nodiscard]] virtual std::string_view name() const = 0;
  virtual void process(const Frame& frame, FrameResult& result) = 0;
};

}  // namespace minder::core
