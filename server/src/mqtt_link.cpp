#include <minder/server/mqtt_link.hpp>

#include <minder/server/config_error.hpp>
#include <minder/server/control/control_loop.hpp>
#include <minder/server/gallery/gallery.hpp>
#include <minder/server/stream_messages.hpp>
#include <minder/server/log.hpp>

namespace minder::server {
namespace {

mqtt::CommandOutcome as_outcome(const ControlResult& r) {
  if (!r) return std::nullopt;
  return mqtt::CommandError{r->code, r->message};
}

mqtt::CommandError no_control() { return {"no_control", "no robot control (no PTZ or motors configured)"}; }

}  // namespace

void MqttLink::configure(const std::optional<mqtt::BridgeParams>& params) {
  std::lock_guard lock(configure_mutex_);
  if (auto old = bridge_.exchange(nullptr)) {
    old->stop();
    dropped_before_ += old->counters().client.dropped + old->counters().input_dropped;
  }
  if (!params) return;
  const MqttServices s = services_;
  mqtt::BridgeHooks hooks;
  hooks.commands.e_stop = [s](const std::string& reason) -> mqtt::CommandOutcome {
    const auto c = s.control();
    if (!c) return no_control();
    c->e_stop(reason);
    return std::nullopt;
  };
  hooks.commands.set_mode = [s](const std::string& mode) -> mqtt::CommandOutcome {
    const auto c = s.control();
    return c ? as_outcome(c->set_mode(mode)) : no_control();
  };
  hooks.commands.follow = [s](std::optional<int> track) -> mqtt::CommandOutcome {
    if (track && !s.track_alive(*track)) return mqtt::CommandError{"not_found", "no live track " + std::to_string(*track)};
    s.set_follow_track(track);
    return std::nullopt;
  };
  hooks.people = [g = s.gallery]() -> std::optional<std::vector<mqtt::Person>> {
    try {
      std::vector<mqtt::Person> out;
      for (const auto& p : g->list_people()) out.push_back({p.id, p.name, to_string(p.role)});
      return out;
    } catch (const std::exception& e) {
      MINDER_LOG(warn, "mqtt") << "people not read: " << e.what();
      return std::nullopt;
    }
  };
  hooks.log = [](const std::string& what) { MINDER_LOG(info, "mqtt") << what; };
  hooks.version = MINDER_VERSION;
  MINDER_LOG(info, "mqtt") << "bridge to " << (params->client.broker.tls ? "mqtts://" : "mqtt://") << params->client.broker.host
                           << ":" << params->client.broker.port << " as " << params->prefix << "/" << params->robot_id;
  std::shared_ptr<mqtt::Bridge> bridge;
  try {
    bridge = std::make_shared<mqtt::Bridge>(*params, std::move(hooks));
  } catch (const std::runtime_error& e) {
    throw ConfigError("mqtt", e.what());  // libmosquitto refused an option the schema allows
  }
  bridge->start();
  bridge_.store(std::move(bridge));
}

void MqttLink::on_stream(const api::StreamMessage& m) {
  if (auto b = bridge_.load()) b->on_stream(m.topic, m.text);
}

void MqttLink::stop() {
  std::lock_guard lock(configure_mutex_);
  if (auto old = bridge_.exchange(nullptr)) old->stop();
}

MqttMetrics MqttLink::metrics() const {
  MqttMetrics m;
  m.dropped = dropped_before_.load();
  const auto b = bridge_.load();
  if (!b) return m;
  const auto c = b->counters();
  m.connected = c.client.connected;
  m.connects = c.client.connects;
  m.published = c.client.published;
  m.dropped += c.client.dropped + c.input_dropped;
  m.queued = c.client.queued;
  return m;
}

}  // namespace minder::server
