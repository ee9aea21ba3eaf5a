#include <minder/server/control/target_picker.hpp>

#include <algorithm>
#include <cmath>
#include <set>

namespace minder::server {
namespace {

bool live(const core::Track& t) { return t.state != core::TrackState::lost; }
bool seen(const core::Track& t) { return live(t) && t.state != core::TrackState::occluded; }
double area(const core::Track& t) { return static_cast<double>(t.box.width) * t.box.height; }

// Whether another live track's face is within `widths` face widths of t's (centre to centre).
bool crossing(const core::Track& t, const std::vector<core::Track>& all, double widths) {
  const cv::Point2f c(t.box.x + t.box.width / 2, t.box.y + t.box.height / 2);
  for (const auto& o : all) {
    if (o.id == t.id || !live(o)) continue;
    const cv::Point2f d = cv::Point2f(o.box.x + o.box.width / 2, o.box.y + o.box.height / 2) - c;
    if (std::hypot(d.x, d.y) < widths * (t.box.width + o.box.width) / 2) return true;
  }
  return false;
}

// How far a box moved between two frames: centre displacement in face widths, or the log of the
// width ratio, whichever is larger (a face does not double in size, or leap a face width, in 50 ms).
double box_jump(const cv::Rect2f& from, const cv::Rect2f& to) {
  if (from.width <= 0.f || to.width <= 0.f) return 0.0;
  const cv::Point2f d = (to.tl() + cv::Point2f(to.width / 2, to.height / 2)) -
                        (from.tl() + cv::Point2f(from.width / 2, from.height / 2));
  return std::max(std::hypot(d.x, d.y) / from.width, std::abs(std::log(to.width / from.width)));
}

}  // namespace

bool TargetPicker::trusted_master(const core::Track& t, bool crossing, TrackTrust& trust) const {
  const bool jumped = trust.last_box && box_jump(*trust.last_box, t.box) > params_.max_box_jump;
  trust.last_box = t.box;
  if (t.identity.role != core::Role::master) {
    // The vote itself named this track master on evidence from this face; a track that turns
    // master starts trusted. Nothing carries over from before.
    trust.agreeing = 0, trust.suspended = false;
    return false;
  }
  if (!seen(t) || jumped || t.identity.dissent > 0) trust.agreeing = 0;
  else ++trust.agreeing;
  if (!seen(t) || jumped || (crossing && t.identity.dissent >= params_.max_dissent)) trust.suspended = true;
  if (trust.suspended && trust.agreeing >= params_.reconfirm_votes) trust.suspended = false;
  return !trust.suspended;
}

TargetChoice TargetPicker::pick(const core::FrameResult& f, std::optional<int> designated, bool follow_nearest) {
  const double dt = last_t_ ? std::clamp(f.t - *last_t_, 0.0, 0.5) : 0.0;
  last_t_ = f.t;
  TargetChoice out;
  std::set<int> alive;
  const core::Track* target = nullptr;
  const core::Track* held = nullptr;
  const auto larger = [](const core::Track* best, const core::Track& t) { return !best || area(t) > area(*best); };
  for (const auto& t : f.tracks) {
    if (!live(t)) continue;
    alive.insert(t.id);
    ++out.faces;
    TrackTrust& trust = tracks_[t.id];
    const bool trusted = trusted_master(t, crossing(t, f.tracks, params_.crossing_widths), trust);
    if (designated) {
      if (t.id == *designated) (seen(t) ? target : held) = &t;
    } else if (t.identity.role == core::Role::master) {
      if (trusted && larger(target, t)) target = &t;
      if (!trusted && larger(held, t)) held = &t;
    }
    if (t.identity.role != core::Role::master && trust.looked_s >= params_.acquire_look_s) ++out.ruled_out;
  }
  std::erase_if(tracks_, [&](const auto& kv) { return !alive.count(kv.first); });
  if (!target && !designated && !held && follow_nearest)
    for (const auto& t : f.tracks)
      if (seen(t) && larger(target, t)) target = &t;
  if (target) out.target = *target;
  else if (held) out.held = *held;

  // Acquiring: one face at a time, the one already being looked at first, else the largest.
  const core::Track* candidate = nullptr;
  if (!target && !held) {
    for (const auto& t : f.tracks) {
      if (!seen(t) || t.identity.role == core::Role::master || tracks_[t.id].looked_s >= params_.acquire_look_s) continue;
      if (candidate_ == t.id) {
        candidate = &t;
        break;
      }
      if (larger(candidate, t)) candidate = &t;
    }
  }
  candidate_ = candidate ? std::optional(candidate->id) : std::nullopt;
  if (candidate) {
    tracks_[candidate->id].looked_s += dt;
    out.candidate = *candidate;
  }
  return out;
}

void TargetPicker::reset() {
  tracks_.clear();
  candidate_.reset();
  last_t_.reset();
}

}  // namespace minder::server
