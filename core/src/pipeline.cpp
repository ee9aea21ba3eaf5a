#include <minder/core/pipeline.hpp>

#include <chrono>
#include <exception>
#include <string>

namespace minder::core {

void Pipeline::add(std::unique_ptr<Stage> stage) { stages_.push_back(std::move(stage)); }

FrameResult Pipeline::run(const Frame& frame) {
  FrameResult result;
  result.seq = frame.seq;
  result.t = frame.t;
  result.width = frame.image.cols;
  result.height = frame.image.rows;
  result.timings.reserve(stages_.size());
  for (auto& stage : stages_) {
    const auto start = std::chrono::steady_clock::now();
    // A failing stage costs its own output for this frame, never the loop: later stages still
    // see whatever the earlier ones produced.
    try {
      stage->process(frame, result);
    } catch (const std::exception& e) {
      result.errors.push_back(std::string(stage->name()) + ": " + e.what());
    }
    const std::chrono::duration<double, std::milli> took = std::chrono::steady_clock::now() - start;
    result.timings.push_back({std::string(stage->name()), took.count()});
  }
  return result;
}

}  // namespace minder::core
