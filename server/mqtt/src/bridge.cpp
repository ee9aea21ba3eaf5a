#include <minder/mqtt/bridge.hpp>

#include <minder/mqtt/discovery.hpp>
#include <minder/mqtt/topics.hpp>

#include <nlohmann/json.hpp>

#include <atomic>
#include <condition_variable>
#include <deque>
#include <map>
#include <mutex>
#include <thread>

namespace minder::mqtt {
namespace {

using nlohmann::json;

// How often the enrolled people are read (new and removed entities) and home / away re-judged.
constexpr auto kPeoplePoll = std::chrono::seconds(2);

ClientParams client_params(const BridgeParams& p, const Topics& t) {
  ClientParams c = p.client;
  if (c.client_id.empty()) c.client_id = "minder-" + p.robot_id;
  c.will = Message{t.availability, "offline", p.qos, true};
  return c;
}

}  // namespace

struct Bridge::Impl {
  Impl(BridgeParams p, BridgeHooks h)
      : params(std::move(p)),
        hooks(std::move(h)),
        topics(params),
        presence(params.away_after_s),
        client(client_params(params, topics), [this] { on_connected(); },
               [this](const std::string& topic, const std::string& payload) { on_message(topic, payload); }, hooks.log) {}

  // ---- network thread ---------------------------------------------------------------------

  void on_connected() {
    client.subscribe(topics.commands, params.qos);
    client.publish({topics.availability, "online", params.qos, true});
    {
      std::lock_guard lock(mu);
      resync = true;
    }
    wake.notify_one();
    log("connected to mqtt" + std::string(params.client.broker.tls ? "s" : "") + "://" + params.client.broker.host + ":" +
        std::to_string(params.client.broker.port));
  }

  void on_message(const std::string& topic, const std::string& payload) {
    if (auto reply = handle_command(topics, topic, payload, params.commands, hooks.commands, params.qos))
      client.publish(std::move(*reply));
  }

  // ---- producers --------------------------------------------------------------------------

  void on_stream(const std::string& topic, std::shared_ptr<const std::string> text) {
    const bool wanted = (topic == "events" && params.topics.events) || topic == "tracks" || topic == "control";
    if (!wanted) return;
    {
      std::lock_guard lock(mu);
      if (input.size() >= kInputLimit) {
        input.pop_front();
        ++input_dropped;
      }
      input.push_back({topic, std::move(text)});
    }
    wake.notify_one();
  }

  // ---- worker thread ----------------------------------------------------------------------

  void run() {
    auto next_poll = std::chrono::steady_clock::now();
    while (true) {
      std::deque<std::pair<std::string, std::shared_ptr<const std::string>>> batch;
      bool again = false;
      {
        std::unique_lock lock(mu);
        wake.wait_until(lock, next_poll, [&] { return quit || resync || !input.empty(); });
        if (quit) return;
        batch.swap(input);
        again = std::exchange(resync, false);
      }
      for (const auto& [topic, text] : batch) handle(topic, *text);
      if (again) republish();
      if (std::chrono::steady_clock::now() >= next_poll) {
        poll_people();
        next_poll = std::chrono::steady_clock::now() + kPeoplePoll;
      }
    }
  }

  void handle(const std::string& topic, const std::string& text) {
    if (topic == "events") {
      client.publish({topics.events, text, params.qos, false});
      return;
    }
    const json m = json::parse(text, nullptr, false);
    if (m.is_discarded()) return;
    if (topic == "tracks") {
      if (presence.on_tracks(m, Presence::Clock::now())) {
        publish_state();
        publish_people_states(false);
      }
      publish_tracks(text);
    } else if (topic == "control" && presence.on_control(m)) {
      publish_state();
    }
  }

  void publish_tracks(const std::string& text) {
    if (!params.topics.tracks) return;
    const auto now = std::chrono::steady_clock::now();
    if (last_tracks && std::chrono::duration<double>(now - *last_tracks).count() < 1.0 / params.tracks_max_hz) return;
    last_tracks = now;
    client.publish({topics.tracks, text, 0, false});
  }

  void publish_state() {
    if (params.topics.state) client.publish({topics.state, presence.state().dump(), params.qos, true});
  }

  // Each enrolled person's home / away document, when it changed (or all, after a reconnect).
  void publish_people_states(bool all) {
    if (!params.topics.state) return;
    const auto now = Presence::Clock::now();
    for (const auto& [id, person] : people) {
      json s = presence.person_state(person, now);
      auto& last = person_states[id];
      if (!all && last == s) continue;
      last = s;
      client.publish({topics.person(id), s.dump(), params.qos, true});
    }
  }

  void poll_people() {
    auto list = hooks.people ? hooks.people() : std::nullopt;
    if (!list) return;
    std::map<std::int64_t, Person> now;
    for (auto& p : *list) now[p.id] = std::move(p);
    for (const auto& [id, p] : people)
      if (!now.count(id)) {
        // Gone from the gallery: the entity and its retained state go with it.
        if (params.topics.discovery) client.publish(person_removal(topics, id, params.qos));
        if (params.topics.state) client.publish({topics.person(id), "", params.qos, true});
        person_states.erase(id);
      }
    for (const auto& [id, p] : now) {
      const auto it = people.find(id);
      if ((it == people.end() || !(it->second == p)) && params.topics.discovery)
        client.publish(person_discovery(topics, params.robot_id, hooks.version, p, params.qos));
    }
    people = std::move(now);
    publish_people_states(false);
  }

  void republish() {
    if (params.topics.discovery)
      for (auto& m : robot_discovery(topics, params.robot_id, hooks.version, params.qos)) client.publish(std::move(m));
    publish_state();
    if (params.topics.discovery)
      for (const auto& [id, p] : people) client.publish(person_discovery(topics, params.robot_id, hooks.version, p, params.qos));
    publish_people_states(true);
  }

  void log(const std::string& what) {
    if (hooks.log) hooks.log(what);
  }

  BridgeParams params;
  BridgeHooks hooks;
  Topics topics;
  Presence presence;                                   // worker only
  std::map<std::int64_t, Person> people;               // worker only
  std::map<std::int64_t, json> person_states;          // worker only: what was last published
  std::optional<std::chrono::steady_clock::time_point> last_tracks;  // worker only
  mutable std::mutex mu;                               // input, input_dropped, resync, quit
  std::condition_variable wake;
  std::deque<std::pair<std::string, std::shared_ptr<const std::string>>> input;
  std::uint64_t input_dropped = 0;
  bool resync = false;
  bool quit = false;
  std::thread worker;
  Client client;  // last: its threads stop before the state their callbacks use goes
};

Bridge::Bridge(BridgeParams params, BridgeHooks hooks)
    : impl_(std::make_unique<Impl>(std::move(params), std::move(hooks))) {}

Bridge::~Bridge() { stop(); }

void Bridge::start() {
  if (impl_->worker.joinable()) return;
  impl_->worker = std::thread([this] { impl_->run(); });
  impl_->client.start();
}

void Bridge::on_stream(const std::string& topic, std::shared_ptr<const std::string> json) {
  impl_->on_stream(topic, std::move(json));
}

void Bridge::stop() {
  {
    std::lock_guard lock(impl_->mu);
    impl_->quit = true;
  }
  impl_->wake.notify_all();
  if (impl_->worker.joinable()) impl_->worker.join();
  impl_->client.stop(Message{impl_->topics.availability, "offline", impl_->params.qos, true});
}

BridgeCounters Bridge::counters() const {
  BridgeCounters c;
  c.client = impl_->client.counters();
  std::lock_guard lock(impl_->mu);
  c.input_dropped = impl_->input_dropped;
  return c;
}

}  // namespace minder::mqtt
