#include <minder/server/record/session_messages.hpp>

#include <minder/server/stream_messages.hpp>

namespace minder::server {

std::vector<nlohmann::json> SessionMessages::on_frame(const core::FrameResult& r, const nlohmann::json& control) {
  std::vector<nlohmann::json> out;
  out.push_back(tracks_message(r));
  for (const core::Track* t : identities_.update(r)) out.push_back(identity_message(r, *t));
  for (const auto& a : r.attention) out.push_back(attention_message(r, a));
  if (!control.is_null()) {
    nlohmann::json c = control;
    c["seq"] = r.seq;
    c["t"] = r.t;
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace minder::server
