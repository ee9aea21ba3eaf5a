#include <minder/eval/track/nearest_box_tracker.hpp>

#include <minder/eval/track/metrics.hpp>

#include <algorithm>
#include <tuple>

namespace minder::core::track {

std::vector<Track> NearestBoxTracker::update(const std::vector<Detection>& detections) {
  // Every gated (old, new) pair, nearest first: the greedy matching a naive system would do.
  std::vector<std::tuple<double, std::size_t, std::size_t>> pairs;
  for (std::size_t i = 0; i < previous_.size(); ++i)
    for (std::size_t j = 0; j < detections.size(); ++j) {
      const double d = centre_distance(previous_[i].box, detections[j].box);
      if (d <= gate_widths_ * previous_[i].box.width) pairs.emplace_back(d, i, j);
    }
  std::sort(pairs.begin(), pairs.end());
  std::vector<int> id_of(detections.size(), 0);
  std::vector<bool> taken(previous_.size(), false);
  for (const auto& [d, i, j] : pairs) {
    if (taken[i] || id_of[j] != 0) continue;
    taken[i] = true;
    id_of[j] = previous_[i].id;
  }
  std::vector<Track> out;
  out.reserve(detections.size());
  for (std::size_t j = 0; j < detections.size(); ++j) {
    Track t;
    t.id = id_of[j] != 0 ? id_of[j] : next_id_++;
    t.box = detections[j].box;
    t.ellipse = {centre(t.box), t.box.size(), 0.f};
    t.score = detections[j].score;
    t.state = TrackState::confirmed;
    out.push_back(t);
  }
  previous_ = out;
  return out;
}

}  // namespace minder::core::track
