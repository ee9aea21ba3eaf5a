// An ordered list of steps run on each frame, timing each stage. A step is one stage, or a group
// of stages that run concurrently on OpenCV's pool (run_concurrently, cv::setNumThreads): the
// per-face loops of the group's stages are shared among its threads, so a thread whose stage
// ends first helps with the other's faces.
// Not thread-safe: one frame at a time (the server runs it on one strand). A stage that throws
// is recorded in FrameResult::errors and does not stop the stages after it.
//
// A concurrent group's stages all see what the steps before the group wrote. Each must write only
// a part of the FrameResult that no other member of its group reads or writes (recognition writes
// Track::identity, attention reads the boxes and writes FrameResult::attention), and must be
// safe to run beside the others (shared services such as the landmark detector are). Timings and
// errors are appended in the group's order, so the result is the same for any thread count; a
// group's stage timings overlap on the wall clock.
#pragma once

#include <minder/core/stage.hpp>

#include <memory>
#include <vector>

namespace minder::core {

class Pipeline {
 public:
  void add(std::unique_ptr<Stage> stage);
  // Adds `stages` as one concurrent group (see above); null entries are skipped.
  void add_concurrent(std::vector<std::unique_ptr<Stage>> stages);
  [[nodiscard]] FrameResult run(const Frame& frame);
  // Stages, counting each member of a group.
  [[nodiscard]] std::size_t size() const;

 private:
  std::vector<std::vector<std::unique_ptr<Stage>>> steps_;
};

}  // namespace minder::core
