#include <minder/server/metrics.hpp>

#include <minder/server/stream_messages.hpp>

#include <prometheus/counter.h>
#include <prometheus/histogram.h>
#include <prometheus/registry.h>
#include <prometheus/text_serializer.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <deque>
#include <map>
#include <mutex>
#include <sstream>

namespace minder::server {

namespace pm = prometheus;

namespace {

// Frame-to-message must be readable around its 20 ms target, so its buckets are fine there.
const pm::Histogram::BucketBoundaries kMessageBuckets = {0.0005, 0.001, 0.002, 0.003, 0.004, 0.005, 0.0075,
                                                         0.01, 0.0125, 0.015, 0.0175, 0.02, 0.025, 0.03,
                                                         0.05, 0.075, 0.1, 0.25, 0.5, 1.0, 2.5};
const pm::Histogram::BucketBoundaries kStageBuckets = {0.0005, 0.001, 0.0025, 0.005, 0.01, 0.025,
                                                       0.05, 0.1, 0.25, 0.5, 1.0, 2.5};

pm::ClientMetric value_metric(pm::MetricType type, double v, std::vector<pm::ClientMetric::Label> labels = {}) {
  pm::ClientMetric m;
  m.label = std::move(labels);
  if (type == pm::MetricType::Counter) m.counter.value = v;
  else m.gauge.value = v;
  return m;
}

// The families read at scrape time, built in the order they are added. A deque, so a family
// being filled stays where it is while later ones are added.
class Families {
 public:
  pm::MetricFamily& add(const std::string& name, const std::string& help, pm::MetricType type) {
    out_.push_back(pm::MetricFamily{name, help, type, {}});
    return out_.back();
  }
  void single(const std::string& name, const std::string& help, pm::MetricType type, double v) {
    add(name, help, type).metric.push_back(value_metric(type, v));
  }
  std::deque<pm::MetricFamily>& families() { return out_; }

 private:
  std::deque<pm::MetricFamily> out_;
};

pm::Family<pm::Histogram>& histograms(pm::Registry& registry, const std::string& name, const std::string& help) {
  return pm::BuildHistogram().Name(name).Help(help).Register(registry);
}

}  // namespace

struct ServerMetrics::Impl {
  std::shared_ptr<pm::Registry> registry = std::make_shared<pm::Registry>();
  pm::Family<pm::Histogram>& stages =
      histograms(*registry, "minder_stage_duration_seconds", "Time per frame spent in each perception stage");
  pm::Histogram& pipeline =
      histograms(*registry, "minder_pipeline_duration_seconds", "Time per frame spent in the whole perception pipeline")
          .Add({}, kStageBuckets);
  pm::Histogram& message =
      histograms(*registry, "minder_frame_to_message_seconds",
                 "From a frame's capture until a telemetry message about it was written to a WebSocket client")
          .Add({}, kMessageBuckets);
  pm::Histogram& publish =
      histograms(*registry, "minder_publish_to_message_seconds",
                 "From publishing a telemetry message until it was written to a WebSocket client (the API's share)")
          .Add({}, kMessageBuckets);
  pm::Family<pm::Counter>& requests = pm::BuildCounter()
                                          .Name("minder_http_requests_total")
                                          .Help("HTTP requests answered, by route pattern and status")
                                          .Register(*registry);

  mutable std::mutex mutex;  // the newest frame's tracks and identities
  std::map<std::string, int> tracks_by_state;
  std::map<std::string, int> identities_by_role;
};

ServerMetrics::ServerMetrics() : impl_(std::make_unique<Impl>()) {}
ServerMetrics::~ServerMetrics() = default;

void ServerMetrics::on_frame(const core::FrameResult& r) {
  double total_ms = 0;
  for (const auto& s : r.timings) {
    impl_->stages.Add({{"stage", s.stage}}, kStageBuckets).Observe(s.ms / 1000.0);
    total_ms += s.ms;
  }
  impl_->pipeline.Observe(total_ms / 1000.0);
  std::map<std::string, int> states, roles;
  for (const auto s : {core::TrackState::tentative, core::TrackState::confirmed, core::TrackState::occluded,
                       core::TrackState::lost})
    states[to_string(s)] = 0;
  for (const auto role : {core::Role::master, core::Role::known, core::Role::stranger}) roles[to_string(role)] = 0;
  for (const auto& t : r.tracks) {
    ++states[to_string(t.state)];
    // A track without votes yet has no identity to count.
    if (t.state != core::TrackState::lost && (t.identity.person_id || t.identity.window > 0))
      ++roles[to_string(t.identity.role)];
  }
  std::lock_guard lock(impl_->mutex);
  impl_->tracks_by_state = std::move(states);
  impl_->identities_by_role = std::move(roles);
}

void ServerMetrics::on_delivered(double capture_ms, double publish_ms) {
  impl_->message.Observe(capture_ms / 1000.0);
  impl_->publish.Observe(publish_ms / 1000.0);
}

void ServerMetrics::on_request(const std::string& route, unsigned status) {
  impl_->requests.Add({{"route", route}, {"status", std::to_string(status)}}).Increment();
}

namespace {

HistogramCounts counts_of(const pm::Histogram& h) {
  const auto m = h.Collect();
  HistogramCounts out;
  for (const auto& b : m.histogram.bucket) {
    out.upper_bounds.push_back(b.upper_bound);
    out.cumulative.push_back(b.cumulative_count);
  }
  out.count = m.histogram.sample_count;
  out.sum = m.histogram.sample_sum;
  return out;
}

}  // namespace

HistogramCounts ServerMetrics::frame_to_message() const { return counts_of(impl_->message); }

HistogramCounts ServerMetrics::publish_to_message() const { return counts_of(impl_->publish); }

std::string ServerMetrics::render(const MetricsState& s) const {
  using T = pm::MetricType;
  Families f;
  f.single("minder_uptime_seconds", "Seconds since minderd started", T::Gauge, s.uptime_s);
  f.single("minder_frames_captured_total", "Frames read from the source", T::Counter,
           static_cast<double>(s.frames_captured));
  f.single("minder_frames_submitted_total", "Frames handed to the perception loop", T::Counter,
           static_cast<double>(s.frames_submitted));
  f.single("minder_frames_processed_total", "Frames the perception pipeline finished", T::Counter,
           static_cast<double>(s.frames_processed));
  f.single("minder_frames_dropped_total", "Frames replaced by a newer one before processing (latest frame wins)",
           T::Counter, static_cast<double>(s.frames_dropped));
  f.single("minder_capture_fps", "Frames captured per second over the last two seconds", T::Gauge, s.captured_fps);
  f.single("minder_processing_fps", "Frames processed per second over the last two seconds", T::Gauge,
           s.processed_fps);
  f.single("minder_stage_errors_total", "Perception stage failures (the frame was still delivered)", T::Counter,
           static_cast<double>(s.stage_errors));
  {
    std::lock_guard lock(impl_->mutex);
    auto& tracks = f.add("minder_tracks", "Tracks in the newest processed frame, by state", T::Gauge);
    for (const auto& [state, n] : impl_->tracks_by_state) tracks.metric.push_back(value_metric(T::Gauge, n, {{"state", state}}));
    auto& ids = f.add("minder_identities", "Live tracks with an identity in the newest frame, by role", T::Gauge);
    for (const auto& [role, n] : impl_->identities_by_role) ids.metric.push_back(value_metric(T::Gauge, n, {{"role", role}}));
  }
  f.single("minder_ws_clients", "Connected WebSocket stream clients", T::Gauge, static_cast<double>(s.ws_clients));
  f.single("minder_ws_dropped_messages_total", "Telemetry messages dropped from slow clients' queues", T::Counter,
           static_cast<double>(s.ws_dropped));
  f.single("minder_stream_frames_encoded_total", "JPEG frames encoded for stream clients", T::Counter,
           static_cast<double>(s.stream_frames_encoded));
  f.single("minder_stream_frames_skipped_total", "Frames not encoded because the encoder was busy", T::Counter,
           static_cast<double>(s.stream_frames_skipped));
  f.single("minder_http_connections", "Open HTTP and WebSocket connections", T::Gauge,
           static_cast<double>(s.http_connections));
  f.single("minder_http_refused_connections_total", "Connections refused at api.max_connections", T::Counter,
           static_cast<double>(s.http_refused_connections));
  f.single("minder_http_rate_limited_total", "Requests refused with 429 by the per-client rate limit", T::Counter,
           static_cast<double>(s.http_rate_limited));

  f.single("minder_mqtt_connected", "1 while the MQTT bridge is connected to its broker (mqtt.url)", T::Gauge,
           s.mqtt.connected ? 1 : 0);
  f.single("minder_mqtt_connects_total", "Accepted connections to the MQTT broker, reconnects included", T::Counter,
           static_cast<double>(s.mqtt.connects));
  f.single("minder_mqtt_published_messages_total", "Messages handed to the MQTT broker link", T::Counter,
           static_cast<double>(s.mqtt.published));
  f.single("minder_mqtt_dropped_messages_total",
           "MQTT messages dropped because the broker was away or slow and the bounded queue was full", T::Counter,
           static_cast<double>(s.mqtt.dropped));
  f.single("minder_mqtt_queued_messages", "MQTT messages waiting for the broker", T::Gauge,
           static_cast<double>(s.mqtt.queued));

  auto& up = f.add("minder_device_link_up", "1 when the device link is connected", T::Gauge);
  auto& state = f.add("minder_device_link_state", "The device link's state (1 for the current one)", T::Gauge);
  auto& errors = f.add("minder_device_errors_total", "Device link failures, by kind", T::Counter);
  auto& messages = f.add("minder_device_messages_total", "Device messages, by direction", T::Counter);
  for (const auto& d : s.devices) {
    up.metric.push_back(value_metric(T::Gauge, d.status == hw::LinkStatus::connected ? 1 : 0,
                                     {{"device", d.name}, {"driver", d.driver}}));
    for (const auto st : {hw::LinkStatus::disconnected, hw::LinkStatus::connecting, hw::LinkStatus::connected,
                          hw::LinkStatus::reconnecting, hw::LinkStatus::error})
      state.metric.push_back(value_metric(T::Gauge, d.status == st ? 1 : 0, {{"device", d.name}, {"state", hw::to_string(st)}}));
    const auto& c = d.counters;
    for (const auto& [kind, n] : {std::pair<const char*, std::uint64_t>{"error", c.errors}, {"timeout", c.timeouts},
                                  {"reconnect", c.reconnects}, {"device_error", c.device_errors},
                                  {"discarded_bytes", c.discarded_bytes}, {"dropped_out", c.dropped_out}})
      errors.metric.push_back(value_metric(T::Counter, static_cast<double>(n), {{"device", d.name}, {"kind", kind}}));
    messages.metric.push_back(value_metric(T::Counter, static_cast<double>(c.messages_in), {{"device", d.name}, {"direction", "in"}}));
    messages.metric.push_back(value_metric(T::Counter, static_cast<double>(c.messages_out), {{"device", d.name}, {"direction", "out"}}));
  }

  auto all = impl_->registry->Collect();
  for (auto& fam : f.families()) all.push_back(std::move(fam));
  return pm::TextSerializer().Serialize(all);
}

HistogramCounts parse_histogram(const std::string& text, const std::string& name) {
  HistogramCounts out;
  std::istringstream lines(text);
  const std::string bucket = name + "_bucket{", le = "le=\"";
  for (std::string line; std::getline(lines, line);) {
    const auto space = line.rfind(' ');
    if (space == std::string::npos || line.empty() || line[0] == '#') continue;
    const std::string key = line.substr(0, space);
    const double value = std::strtod(line.c_str() + space + 1, nullptr);
    if (key.rfind(bucket, 0) == 0) {
      const auto at = key.find(le);
      if (at == std::string::npos) continue;
      const std::string bound = key.substr(at + le.size(), key.find('"', at + le.size()) - at - le.size());
      out.upper_bounds.push_back(bound == "+Inf" ? std::numeric_limits<double>::infinity() : std::strtod(bound.c_str(), nullptr));
      out.cumulative.push_back(static_cast<std::uint64_t>(value));
    } else if (key == name + "_count") {
      out.count = static_cast<std::uint64_t>(value);
    } else if (key == name + "_sum") {
      out.sum = value;
    }
  }
  return out;
}

std::optional<double> histogram_quantile(const HistogramCounts& before, const HistogramCounts& after, double q) {
  if (after.cumulative.size() != after.upper_bounds.size() || before.cumulative.size() != after.cumulative.size())
    return std::nullopt;
  const double total = static_cast<double>(after.count - before.count);
  if (total <= 0) return std::nullopt;
  const double rank = q * total;
  double lower_bound = 0, lower_count = 0;
  for (std::size_t i = 0; i < after.upper_bounds.size(); ++i) {
    const double count = static_cast<double>(after.cumulative[i] - before.cumulative[i]);
    if (count >= rank) {
      // Above the last finite bound there is nothing to interpolate: report that bound.
      if (std::isinf(after.upper_bounds[i])) return lower_bound;
      const double in_bucket = count - lower_count;
      const double frac = in_bucket > 0 ? (rank - lower_count) / in_bucket : 1.0;
      return lower_bound + (after.upper_bounds[i] - lower_bound) * frac;
    }
    lower_bound = after.upper_bounds[i];
    lower_count = count;
  }
  return lower_bound;
}

}  // namespace minder::server
