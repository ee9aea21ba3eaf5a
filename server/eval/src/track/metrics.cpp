#include <minder/eval/track/metrics.hpp>

#include <minder/core/track/assignment.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace minder::core::track {
bool is_reported(const Track& t) { return t.state == TrackState::confirmed || t.state == TrackState::occluded; }

void SingleTargetScore::add(const std::optional<cv::Rect2f>& gt, const std::vector<Track>& tracks) {
  ++frames_;
  if (!gt) return;
  const Track* answer = nullptr;
  double best_iou = 0.0;
  double best_err = std::numeric_limits<double>::infinity();
  for (const auto& t : tracks) {
    if (!is_reported(t)) continue;
    const double o = iou(t.box, *gt);
    const double e = centre_distance(t.box, *gt);
    if (o > best_iou || (best_iou == 0.0 && o == 0.0 && e < best_err)) {
      answer = &t;
      best_iou = o;
      best_err = e;
    }
  }
  if (!answer) {
    ++lost_;
    ious_.push_back(0.0);
    errors_.push_back(std::numeric_limits<double>::infinity());
    return;
  }
  if (!gt->contains(centre(answer->box))) ++off_;
  if (last_id_ && *last_id_ != answer->id) ++switches_;
  last_id_ = answer->id;
  ious_.push_back(best_iou);
  errors_.push_back(centre_distance(answer->box, *gt));
}

SingleTargetResult SingleTargetScore::result() const {
  SingleTargetResult r;
  r.frames = frames_;
  r.annotated = static_cast<int>(ious_.size());
  r.lost_frames = lost_;
  r.off_frames = off_;
  r.id_switches = switches_;
  if (ious_.empty()) return r;
  const double n = static_cast<double>(ious_.size());
  int success = 0, precise = 0;
  double sum = 0.0;
  for (std::size_t k = 0; k < ious_.size(); ++k) {
    success += ious_[k] >= 0.5;
    precise += errors_[k] <= 20.0;
    sum += ious_[k];
  }
  double auc = 0.0;
  for (int s = 0; s <= 20; ++s) {
    const double th = s * 0.05;
    int ok = 0;
    for (const double o : ious_) ok += o > th || (th == 0.0 && o > 0.0);
    auc += ok / n;
  }
  r.success_rate_iou50 = success / n;
  r.precision_20px = precise / n;
  r.mean_iou = sum / n;
  r.auc = auc / 21.0;
  r.paper2_success_rate = (n - (lost_ + off_)) / n;
  return r;
}

void CardinalityScore::add(const std::vector<GroundTruthFace>& gt, const std::vector<Track>& tracks) {
  std::vector<const Track*> reported;
  for (const auto& t : tracks)
    if (is_reported(t)) reported.push_back(&t);
  // Visible faces first, then the tracks left over against the hidden ones: during a crossing
  // the track of the face in front overlaps the hidden face too, and must not be taken from
  // the face it follows to excuse another track.
  // A visible face keeps the track it had when it was last seen while that track still overlaps
  // it at min_iou (CLEAR MOT's rule, Bernardin & Stiefelhagen 2008): otherwise two tracks over
  // one face (the face in front and the one hidden behind it) would trade it frame by frame on
  // IoU differences of a few pixels and count as identity switches no track made.
  std::vector<std::optional<int>> kept(reported.size());
  std::vector<bool> face_kept(gt.size(), false);
  for (std::size_t j = 0; j < gt.size(); ++j) {
    const auto last = last_track_of_face_.find(gt[j].id);
    if (!gt[j].visible || last == last_track_of_face_.end()) continue;
    for (std::size_t i = 0; i < reported.size(); ++i)
      if (!kept[i] && reported[i]->id == last->second && iou(reported[i]->box, gt[j].box) >= min_iou_) {
        kept[i] = static_cast<int>(j);
        face_kept[j] = true;
      }
  }
  const double inf = std::numeric_limits<double>::infinity();
  const auto match_to = [&](bool visible, const std::vector<std::optional<int>>& taken) {
    std::vector<std::vector<double>> cost(reported.size(), std::vector<double>(gt.size(), inf));
    for (std::size_t i = 0; i < reported.size(); ++i)
      for (std::size_t j = 0; j < gt.size(); ++j)
        if (!taken[i] && !face_kept[j] && gt[j].visible == visible) cost[i][j] = 1.0 - iou(reported[i]->box, gt[j].box);
    return assign(cost, 1.0 - min_iou_);
  };
  auto match = match_to(true, kept);
  for (std::size_t i = 0; i < reported.size(); ++i)
    if (!match[i]) match[i] = kept[i];
  const auto hidden = match_to(false, match);
  for (std::size_t i = 0; i < reported.size(); ++i)
    if (!match[i]) match[i] = hidden[i];
  for (const auto& g : gt) {
    r_.A += g.visible;
    r_.faces[g.id].visible += g.visible;
  }
  r_.R += static_cast<long long>(reported.size());
  for (std::size_t i = 0; i < reported.size(); ++i) {
    if (!match[i]) {
      ++r_.R_prime;
      double best = 0.0;
      for (const auto& g : gt) best = std::max(best, static_cast<double>(iou(reported[i]->box, g.box)));
      ++(best >= min_iou_ ? r_.R_prime_duplicate : best > 0.0 ? r_.R_prime_off : r_.R_prime_ghost);
      continue;
    }
    const GroundTruthFace& g = gt[static_cast<std::size_t>(*match[i])];
    FaceCardinality& face = r_.faces[g.id];
    if (!g.visible) continue;  // a hidden face has no identity to keep on this frame
    ++r_.A_prime;
    ++face.matched;
    auto [it, fresh] = last_track_of_face_.try_emplace(g.id, reported[i]->id);
    if (!fresh && it->second != reported[i]->id) {
      ++r_.id_switches;
      ++face.id_switches;
      it->second = reported[i]->id;
    }
  }
}

CardinalityResult CardinalityScore::result() const {
  CardinalityResult r = r_;
  if (r.A > 0) {
    const double a = static_cast<double>(r.A);
    r.mc = r.A_prime / a;
    r.fc = r.R_prime / a;
    r.md = 1.0 - r.R / a;
  }
  return r;
}

}  // namespace minder::core::track
