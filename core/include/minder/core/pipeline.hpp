// An ordered list of stages run on each frame, timing each one.
// Not thread-safe: one frame at a time (the server runs it on one strand). A stage that throws
// is recorded in FrameResult::errors and does not stop the stages after it.
#pragma once

#include <minder/core/stage.hpp>

#include <memory>
#include <vector>

namespace minder::core {

class Pipeline {
 public:
  void add(std::unique_ptr<Stage> stage);
  [[nodiscard]] FrameResult run(const Frame& frame);
  [[nodiscard]] std::size_t size() const { return stages_.size(); }

 private:
  std::vector<std::unique_ptr<Stage>> stages_;
};

}  // namespace minder::core
