#include "status_document.hpp"

namespace minder::server {

nlohmann::json status_document(const StatusInputs& in) {
  const auto& s = in.perception;
  return {{"version", MINDER_VERSION},
          {"uptime_s", in.uptime_s},
          {"source", in.source},
          {"frames",
           {{"captured_fps", s.captured_fps},
            {"processed_fps", s.processed_fps},
            {"submitted", in.frames.submitted},
            {"processed", in.frames.processed},
            {"dropped", in.frames.dropped}}},
          {"stages_ms", s.stage_ms},
          {"pipeline_ms", s.total_ms},
          {"stage_errors", s.stage_errors},
          {"latency_ms", {{"p50", s.latency_ms_p50}, {"p99", s.latency_ms_p99}}},
          {"stream",
           {{"clients", in.ws_clients},
            {"dropped", in.ws_dropped},
            {"frames_encoded", in.frames_encoded},
            {"frames_skipped", in.frames_skipped}}},
          {"http", {{"connections", in.http_connections}}},
          {"devices", in.devices},
          {"velocity_bound_mps", in.velocity_bound_mps}};
}

}  // namespace minder::server
