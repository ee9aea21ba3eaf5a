#include <minder/api/broadcaster.hpp>

#include <algorithm>

namespace minder::api {

void Broadcaster::join(const std::shared_ptr<StreamClient>& client) {
  std::lock_guard lock(mutex_);
  sessions_.push_back({client.get(), client});
}

void Broadcaster::leave(const StreamClient* client) {
  std::lock_guard lock(mutex_);
  // Never lock() a weak_ptr here: the temporary could be the last owner, and its destructor
  // calls leave() again under this mutex.
  std::erase_if(sessions_, [client](const Entry& e) { return e.raw == client || e.weak.expired(); });
}

std::vector<std::shared_ptr<StreamClient>> Broadcaster::snapshot() const {
  std::vector<std::shared_ptr<StreamClient>> out;
  std::lock_guard lock(mutex_);
  out.reserve(sessions_.size());
  for (const auto& e : sessions_)
    if (auto s = e.weak.lock()) out.push_back(std::move(s));
  return out;
}

void Broadcaster::deliver(const StreamMessage& m) {
  // The lock covers only the copy: sessions are told outside it, each posting to its strand.
  for (const auto& s : snapshot()) s->deliver(m);
  const auto taps = taps_.load();  // held: a range-for over *load() would outlive the pointer
  for (const auto& tap : *taps) tap(m);
}

void Broadcaster::add_tap(Tap tap) {
  std::lock_guard lock(mutex_);  // one writer at a time; readers take no broadcaster lock
  auto taps = std::make_shared<std::vector<Tap>>(*taps_.load());
  taps->push_back(std::move(tap));
  taps_.store(std::move(taps));
}

void Broadcaster::publish(const std::string& topic, std::string json_text, std::uint64_t seq, double t,
                          std::optional<TimePoint> captured) {
  const auto now = std::chrono::steady_clock::now();
  deliver({topic, std::make_shared<const std::string>(std::move(json_text)), nullptr, seq, t, captured.value_or(now), now});
}

void Broadcaster::publish_frame(std::string header_json, std::string jpeg, std::uint64_t seq, double t,
                                std::optional<TimePoint> captured) {
  const auto now = std::chrono::steady_clock::now();
  deliver({"frames", std::make_shared<const std::string>(std::move(header_json)),
           std::make_shared<const std::string>(std::move(jpeg)), seq, t, captured.value_or(now), now});
}

double Broadcaster::frame_demand_fps() const {
  double fps = 0;
  for (const auto& s : snapshot()) fps = std::max(fps, s->frame_fps());
  return fps;
}

std::size_t Broadcaster::clients() const { return snapshot().size(); }

void Broadcaster::close_all() {
  for (const auto& s : snapshot()) s->close();
}

}  // namespace minder::api
