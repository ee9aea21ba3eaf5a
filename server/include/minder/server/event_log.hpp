// A bounded ring of recent events (identity changes, attention start/end, control transitions)
// for scripts that poll GET /api/v1/events?since=N instead of streaming. Each event gets an
// event number, strictly increasing from 1; the oldest are forgotten past `capacity`.
// Thread-safe.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <deque>
#include <mutex>
#include <vector>

#include <minder/server/frame_messages.hpp>

namespace minder::server {

class EventLog {
 public:
  explicit EventLog(std::size_t capacity = 1000) : capacity_(capacity) {}

  // Stores a copy of `event` with "event_id" added; returns that copy.
  nlohmann::json append(nlohmann::json event);
  // Appends every `events` message of a frame, in order, and replaces each with its numbered copy.
  void append_events(std::vector<StreamMessage>& messages);
  // {"events":[… with event_id > since …], "next": <id to pass as since next time>, "dropped": bool}
  // where "dropped" says events after `since` were already forgotten.
  [[nodiscard]] nlohmann::json since(std::uint64_t since, std::size_t limit = 500) const;

 private:
  std::size_t capacity_;
  mutable std::mutex mutex_;
  std::deque<nlohmann::json> events_;
  std::uint64_t next_id_ = 1;
};

}  // namespace minder::server
