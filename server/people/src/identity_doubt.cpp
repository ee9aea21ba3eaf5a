#include <minder/server/people/identity_doubt.hpp>

namespace minder::server {

void IdentityDoubt::on_scan(const std::vector<core::people::PersonTrack>& people, const PersonIdentities& identities) {
  std::set<int> doubted;
  for (const auto& p : people) {
    const auto* s = identities.find(p.id);
    if (!s || !s->identity || s->confirmed_now || s->body_confirmed_now) continue;
    bool doubt = doubted_.count(p.id) > 0 || s->body_seen_elsewhere;
    if (!doubt && p.legs_seen == 0)
      for (const auto& q : people)
        if (q.id != p.id && (q.position - p.position).norm() < gate_m_) doubt = true;
    if (doubt) doubted.insert(p.id);
  }
  doubted_ = std::move(doubted);
}

}  // namespace minder::server
