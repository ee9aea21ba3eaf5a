#include <minder/core/pipeline.hpp>

#include <minder/core/parallel.hpp>

#include <chrono>
#include <exception>
#include <functional>
#include <optional>
#include <string>

namespace minder::core {
namespace {

// Runs `stage`, returning its wall time and the failure it threw (if any). A failing stage costs
// its own output for this frame, never the loop: later stages still see whatever the earlier
// ones produced.
StageTiming run_stage(Stage& stage, const Frame& frame, FrameResult& result, std::optional<std::string>& error) {
  const auto start = std::chrono::steady_clock::now();
  try {
    stage.process(frame, result);
  } catch (const std::exception& e) {
    error = std::string(stage.name()) + ": " + e.what();
  }
  const std::chrono::duration<double, std::milli> took = std::chrono::steady_clock::now() - start;
  return {std::string(stage.name()), took.count()};
}

}  // namespace

void Pipeline::add(std::unique_ptr<Stage> stage) {
  std::vector<std::unique_ptr<Stage>> step;
  step.push_back(std::move(stage));
  add_concurrent(std::move(step));
}

void Pipeline::add_concurrent(std::vector<std::unique_ptr<Stage>> stages) {
  std::erase(stages, nullptr);
  if (!stages.empty()) steps_.push_back(std::move(stages));
}

std::size_t Pipeline::size() const {
  std::size_t n = 0;
  for (const auto& step : steps_) n += step.size();
  return n;
}

FrameResult Pipeline::run(const Frame& frame) {
  FrameResult result;
  result.seq = frame.seq;
  result.t = frame.t;
  result.width = frame.image.cols;
  result.height = frame.image.rows;
  result.timings.reserve(size());
  for (auto& step : steps_) {
    std::vector<StageTiming> timings(step.size());
    std::vector<std::optional<std::string>> errors(step.size());
    std::vector<std::function<void()>> tasks;
    for (std::size_t i = 0; i < step.size(); ++i)
      tasks.push_back([&, i] { timings[i] = run_stage(*step[i], frame, result, errors[i]); });
    // A lone stage keeps OpenCV's pool for its own loops; a group shares its threads between its
    // stages and their per-face loops (run_concurrently).
    if (tasks.size() == 1) tasks.front()();
    else run_concurrently(tasks);
    for (std::size_t i = 0; i < step.size(); ++i) {
      result.timings.push_back(std::move(timings[i]));
      if (errors[i]) result.errors.push_back(std::move(*errors[i]));
    }
  }
  return result;
}

}  // namespace minder::core
