// The GET /api/v1/status document, from the values the application gathers for it. Pure;
// thread-safe.
#pragma once

#include <cstdint>

#include <nlohmann/json.hpp>

#include <minder/server/perception_loop.hpp>
#include <minder/server/perception_stats.hpp>

namespace minder::server {

struct StatusInputs {
  double uptime_s = 0.0;
  nlohmann::json source;   // spec, description, state, error, captured (and the scene source's status)
  PerceptionStats::Snapshot perception;
  PerceptionLoop::Counters frames;
  std::size_t ws_clients = 0;
  std::uint64_t ws_dropped = 0, frames_encoded = 0, frames_skipped = 0;
  std::size_t http_connections = 0;
  nlohmann::json devices;  // every link's state
  nlohmann::json velocity_bound_mps;
};

[[nodiscard]] nlohmann::json status_document(const StatusInputs& in);

}  // namespace minder::server
