#include <minder/server/perception_stats.hpp>

#include <algorithm>

namespace minder::server {
namespace {

constexpr auto kWindow = std::chrono::seconds(2);
constexpr std::size_t kLatencySamples = 1000;
constexpr double kAlpha = 0.1;  // EMA weight of the newest frame: smooth, yet follows changes in ~1 s

void trim(std::deque<PerceptionStats::Clock::time_point>& times, PerceptionStats::Clock::time_point now) {
  while (!times.empty() && now - times.front() > kWindow) times.pop_front();
}

}  // namespace

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  const auto k = static_cast<std::size_t>(p * static_cast<double>(v.size() - 1) + 0.5);
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

double PerceptionStats::rate(const std::deque<Clock::time_point>& times, Clock::time_point now) {
  if (times.size() < 2) return 0;
  // Events per second over the window, measured up to now so a stalled source reads as 0.
  const std::chrono::duration<double> span = now - times.front();
  return span.count() > 0 ? static_cast<double>(times.size() - 1) / std::max(span.count(), 0.5) : 0;
}

void PerceptionStats::on_captured(Clock::time_point when) {
  std::lock_guard lock(mutex_);
  captured_.push_back(when);
  trim(captured_, when);
}

void PerceptionStats::on_processed(const core::FrameResult& r, Clock::time_point when) {
  std::lock_guard lock(mutex_);
  processed_.push_back(when);
  trim(processed_, when);
  double total = 0;
  for (const auto& t : r.timings) {
    auto [it, fresh] = stage_ms_.try_emplace(t.stage, t.ms);
    if (!fresh) it->second += kAlpha * (t.ms - it->second);
    total += t.ms;
  }
  total_ms_ = total_ms_ == 0 ? total : total_ms_ + kAlpha * (total - total_ms_);
  stage_errors_ += r.errors.size();
}

void PerceptionStats::on_published(double latency_ms) {
  std::lock_guard lock(mutex_);
  latencies_.push_back(latency_ms);
  if (latencies_.size() > kLatencySamples) latencies_.pop_front();
}

PerceptionStats::Snapshot PerceptionStats::snapshot() const {
  std::lock_guard lock(mutex_);
  const auto now = Clock::now();
  auto captured = captured_, processed = processed_;
  trim(captured, now);
  trim(processed, now);
  Snapshot s;
  s.captured_fps = rate(captured, now);
  s.processed_fps = rate(processed, now);
  s.stage_ms = stage_ms_;
  s.total_ms = total_ms_;
  const std::vector<double> lat(latencies_.begin(), latencies_.end());
  s.latency_ms_p50 = percentile(lat, 0.50);
  s.latency_ms_p99 = percentile(lat, 0.99);
  s.stage_errors = stage_errors_;
  return s;
}

}  // namespace minder::server
