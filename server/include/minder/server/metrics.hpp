// minderd's figures for Prometheus at GET /metrics (text exposition format 0.0.4, written by
// prometheus-cpp's serializer).
//
// Two kinds of figures: events recorded as they happen — per-stage latency histograms and the
// tracks and identities of the newest frame (on_frame), frame-to-message and publish-to-message
// latency (on_delivered),
// HTTP requests by route and status (on_request) — and state read from the running parts at each
// scrape, which the caller passes to render() as a MetricsState.
//
// Thread-safety: every member is thread-safe.
#pragma once

#include <minder/core/types.hpp>
#include <minder/hardware/link_state.hpp>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace minder::server {

// The MQTT bridge's figures (all zero while it is off).
struct MqttMetrics {
  bool connected = false;
  std::uint64_t connects = 0;
  std::uint64_t published = 0;
  std::uint64_t dropped = 0;  // pushed out of the offline queue, or not taken off the perception path
  std::size_t queued = 0;     // waiting for the broker
};

// What render() reads from the running server at scrape time.
struct MetricsState {
  double uptime_s = 0;
  std::uint64_t frames_captured = 0;   // read from the source
  std::uint64_t frames_submitted = 0;  // handed to the perception loop
  std::uint64_t frames_processed = 0;
  std::uint64_t frames_dropped = 0;    // replaced while waiting (latest frame wins)
  double captured_fps = 0;
  double processed_fps = 0;
  std::uint64_t stage_errors = 0;
  std::size_t ws_clients = 0;
  std::uint64_t ws_dropped = 0;        // telemetry dropped from slow clients' queues, all clients
  std::uint64_t stream_frames_encoded = 0;
  std::uint64_t stream_frames_skipped = 0;
  std::size_t http_connections = 0;
  std::uint64_t http_refused_connections = 0;
  std::uint64_t http_rate_limited = 0;
  std::vector<hw::LinkState> devices;
  MqttMetrics mqtt;
};

// Cumulative counts of a histogram, for figures computed over an interval (the load benchmark).
struct HistogramCounts {
  std::vector<double> upper_bounds;          // seconds; the last is +Inf
  std::vector<std::uint64_t> cumulative;     // observations ≤ each bound
  std::uint64_t count = 0;
  double sum = 0;                            // seconds
};

class ServerMetrics {
 public:
  ServerMetrics();
  ~ServerMetrics();
  ServerMetrics(const ServerMetrics&) = delete;
  ServerMetrics& operator=(const ServerMetrics&) = delete;

  // A processed frame: its stage times, and its tracks by state and identities by role.
  void on_frame(const core::FrameResult& r);
  // A telemetry message written to a client, `capture_ms` after its frame was captured and
  // `publish_ms` after it was published.
  void on_delivered(double capture_ms, double publish_ms);
  // An answered HTTP request (route pattern or "other").
  void on_request(const std::string& route, unsigned status);

  [[nodiscard]] std::string render(const MetricsState& state) const;
  [[nodiscard]] HistogramCounts frame_to_message() const;
  [[nodiscard]] HistogramCounts publish_to_message() const;

  static constexpr const char* kContentType = "text/plain; version=0.0.4; charset=utf-8";

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The histogram `name` (e.g. "minder_frame_to_message_seconds") as GET /metrics renders it: its
// `_bucket{le=...}` lines in order, `_count` and `_sum`; empty (no bounds) when it is absent.
// For clients of the text format, such as `minder-eval load` measuring a minderd process.
[[nodiscard]] HistogramCounts parse_histogram(const std::string& prometheus_text, const std::string& name);

// The q-quantile (0..1) of the observations between two snapshots of one histogram, interpolated
// linearly inside its bucket as Prometheus' histogram_quantile() does; in seconds. nullopt when
// nothing was observed in between.
[[nodiscard]] std::optional<double> histogram_quantile(const HistogramCounts& before, const HistogramCounts& after,
                                                       double q);

}  // namespace minder::server
