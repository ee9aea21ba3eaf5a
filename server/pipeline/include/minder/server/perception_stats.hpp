// Running figures of the perception core for /api/v1/status and /metrics: input and output
// frame rates over the last two seconds, per-stage time (exponential moving average and last),
// and the capture-to-publish latency distribution over the last 1000 frames.
//
// Thread-safety: all members are thread-safe (one mutex; updates are a few arithmetic ops).
#pragma once

#include <minder/core/types.hpp>

#include <chrono>
#include <deque>
#include <map>
#include <mutex>
#include <string>
#include <vector>

namespace minder::server {

// The value at fraction `p` (0..1) of `v` sorted, nearest rank; 0 for an empty `v`.
[[nodiscard]] double percentile(std::vector<double> v, double p);

class PerceptionStats {
 public:
  using Clock = std::chrono::steady_clock;

  struct Snapshot {
    double captured_fps = 0;
    double processed_fps = 0;
    std::map<std::string, double> stage_ms;  // moving average per stage
    double total_ms = 0;                     // moving average of the whole pipeline
    double latency_ms_p50 = 0;
    double latency_ms_p99 = 0;
    std::uint64_t stage_errors = 0;
  };

  void on_captured(Clock::time_point when);
  void on_processed(const core::FrameResult& r, Clock::time_point when);
  void on_published(double latency_ms);
  [[nodiscard]] Snapshot snapshot() const;

 private:
  static double rate(const std::deque<Clock::time_point>& times, Clock::time_point now);

  mutable std::mutex mutex_;
  std::deque<Clock::time_point> captured_;
  std::deque<Clock::time_point> processed_;
  std::map<std::string, double> stage_ms_;
  double total_ms_ = 0;
  std::deque<double> latencies_;
  std::uint64_t stage_errors_ = 0;
};

}  // namespace minder::server
