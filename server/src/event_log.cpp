#include <minder/server/event_log.hpp>

namespace minder::server {

nlohmann::json EventLog::append(nlohmann::json event) {
  std::lock_guard lock(mutex_);
  event["event_id"] = next_id_++;
  events_.push_back(event);
  if (events_.size() > capacity_) events_.pop_front();
  return event;
}

void EventLog::append_events(std::vector<StreamMessage>& messages) {
  for (auto& m : messages)
    if (m.topic == "events") m.body = append(std::move(m.body));
}

nlohmann::json EventLog::since(std::uint64_t since, std::size_t limit) const {
  std::lock_guard lock(mutex_);
  nlohmann::json out = nlohmann::json::array();
  std::uint64_t next = since;
  const std::uint64_t oldest = events_.empty() ? next_id_ : events_.front()["event_id"].get<std::uint64_t>();
  for (const auto& e : events_) {
    const auto id = e["event_id"].get<std::uint64_t>();
    if (id <= since) continue;
    if (out.size() >= limit) break;
    out.push_back(e);
    next = id;
  }
  return {{"events", out}, {"next", next}, {"dropped", since + 1 < oldest && since + 1 < next_id_}};
}

}  // namespace minder::server
