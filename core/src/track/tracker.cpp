#include <minder/core/track/tracker.hpp>

#include <minder/core/detect/grouping.hpp>  // iou
#include <minder/core/parallel.hpp>
#include <minder/core/track/assignment.hpp>
#include <minder/core/track/box_geometry.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace minder::core::track {
namespace {


Ellipse inscribed(const cv::Rect2f& box) { return {centre(box), box.size(), 0.f}; }

}  // namespace

std::string_view to_string(TrackerMethod m) {
  switch (m) {
    case TrackerMethod::pf: return "pf";
    case TrackerMethod::camshift: return "camshift";
    case TrackerMethod::csrt: return "csrt";
  }
  return "pf";
}

std::optional<TrackerMethod> tracker_method_from_string(std::string_view s) {
  for (const TrackerMethod m : {TrackerMethod::pf, TrackerMethod::camshift, TrackerMethod::csrt})
    if (s == to_string(m)) return m;
  return std::nullopt;
}

namespace {

std::unique_ptr<TargetTracker> make_target(const TrackerParams& p, int id) {
  switch (p.method) {
    case TrackerMethod::pf: return make_particle_filter(p.pf, p.seed * 7919u + static_cast<std::uint64_t>(id));
    case TrackerMethod::camshift: return make_camshift_tracker(p.camshift);
    case TrackerMethod::csrt: return make_correlation_tracker(p.csrt);
  }
  return make_particle_filter(p.pf, p.seed);
}

}  // namespace

std::string_view to_string(TrackState s) {
  switch (s) {
    case TrackState::tentative: return "tentative";
    case TrackState::confirmed: return "confirmed";
    case TrackState::occluded: return "occluded";
    case TrackState::lost: return "lost";
  }
  return "lost";
}

MultiFaceTracker::MultiFaceTracker(TrackerParams params) : params_(std::move(params)) {}

std::vector<cv::Rect> MultiFaceTracker::search_regions(const cv::Size& image,
                                                       const std::optional<std::vector<int>>& ids) const {
  std::vector<cv::Rect> out;
  for (const ScanSlice& s : search_slices(image, ids, 0.0)) out.push_back(s.roi);
  return out;
}

std::vector<ScanSlice> MultiFaceTracker::search_slices(const cv::Size& image, const std::optional<std::vector<int>>& ids,
                                                       double size_ratio) const {
  std::vector<ScanSlice> out;
  for (const auto& e : entries_) {
    if (ids && std::find(ids->begin(), ids->end(), e.track.id) == ids->end()) continue;
    const cv::Rect r = cue_roi(e.track.box, params_.search_scale, image);
    if (r.area() == 0) continue;
    ScanSlice slice{r};
    if (size_ratio > 0.0) {
      const double detector_width = detector_width_of(e.track.box, params_.follow_box);
      slice.min_size = std::max(1, static_cast<int>(std::floor(detector_width / size_ratio)));
      slice.max_size = static_cast<int>(std::ceil(detector_width * size_ratio));
    }
    out.push_back(slice);
  }
  return out;
}

void MultiFaceTracker::update(const cv::Mat& image, double t, const std::vector<Detection>& detections,
                              const std::vector<Detection>& support, const std::vector<Detection>& candidates) {
  advance(image, t);
  apply_detections(image, t, detections, support, candidates);
}

void MultiFaceTracker::apply_detections(const cv::Mat& image, double t, const std::vector<Detection>& detections,
                                        const std::vector<Detection>& support,
                                        const std::vector<Detection>& candidates) {
  // A provisional track unseen for longer than max_gap_s is gone before this frame's sightings
  // are associated: a sighting after a longer gap starts again from one hit.
  std::erase_if(entries_, [&](const Entry& e) { return e.provisional && t - e.last_detected_t > params_.candidates.max_gap_s; });
  associate(image, t, detections, support, params_.candidates.enabled ? candidates : std::vector<Detection>{});
  update_states(t);
  update_occlusion();
  ++frames_;
  t_ = t;
}

int MultiFaceTracker::seed(const cv::Mat& image, double t, const cv::Rect2f& box) {
  Entry& e = birth(image, t, convert_box(box, params_.face_box, params_.follow_box), 1.f);
  confirm(e);
  return e.track.id;
}

void MultiFaceTracker::confirm(Entry& e) const {
  e.hits = std::max(e.hits, params_.confirm_hits);
  e.track.state = TrackState::confirmed;
}

MultiFaceTracker::Entry& MultiFaceTracker::birth(const cv::Mat& image, double t, const cv::Rect2f& box,
                                                 float score) {
  Entry e;
  e.track.id = next_id_++;
  e.track.box = box;
  e.track.ellipse = inscribed(convert_box(box, params_.follow_box, kJawEllipse));
  e.track.score = score;
  e.track.state = TrackState::tentative;
  e.target = make_target(params_, e.track.id);
  e.target->reset(image, box, t);
  e.born_t = e.last_seen_t = e.last_detected_t = t;
  e.hits = 1;
  entries_.push_back(std::move(e));
  return entries_.back();
}

void MultiFaceTracker::advance(const cv::Mat& image, double t) {
  // Each face's step reads the shared image and writes only its own entry: in parallel.
  parallel_for_each_index(entries_.size(), [&](std::size_t i) {
    Entry& e = entries_[i];
    ++e.track.age_frames;
    e.visible = false;
    if (!e.following) return;
    const std::optional<TargetEstimate> est = e.target->step(image, t, e.occlusion);
    if (!est) {
      e.following = false;  // handed back to detection
      e.track.velocity = {0, 0};
      return;
    }
    e.track.box = est->box;
    e.track.score = static_cast<float>(est->appearance);
    e.track.velocity = e.target->snapshot().velocity;
    e.visible = est->visible;
    if (est->visible) e.last_seen_t = t;
  });
}

void MultiFaceTracker::associate(const cv::Mat& image, double t, const std::vector<Detection>& detections,
                                 const std::vector<Detection>& support, const std::vector<Detection>& candidates) {
  // From here on a detection's box is its followed region: tracks live in that convention.
  const auto take = [&](std::vector<Detection>& to, const std::vector<Detection>& from) {
    for (Detection d : from)
      if (d.score >= params_.min_detection_score && d.box.area() > 0) {
        d.box = face_box_of(d.box, params_.follow_box);
        to.push_back(d);
      }
  };
  std::vector<Detection> dets;
  take(dets, detections);
  const std::size_t may_birth = dets.size();  // dets[may_birth..] are support only
  take(dets, support);
  std::vector<Detection> cands;
  take(cands, candidates);

  const std::size_t existing = entries_.size();
  std::vector<bool> open(existing, true);
  const std::vector<bool> used = match(image, t, dets, open, true);
  for (std::size_t j = 0; j < may_birth; ++j) {
    if (used[j] || overlaps_track(dets[j].box, existing)) continue;
    Entry& born = birth(image, t, dets[j].box, dets[j].score);
    // A verified face is a confirmed detection already: waiting for a second one only hides it
    // (David's first frame). A single-stage method's face must recur first.
    if (dets[j].verified && params_.confirm_verified) confirm(born);
  }
  if (cands.empty()) return;

  // Candidates second, for the tracks no detection took: a detection is the better evidence.
  const std::vector<bool> taken = match(image, t, cands, open, false);
  const std::size_t before = entries_.size();
  for (std::size_t j = 0; j < cands.size(); ++j)
    if (!taken[j] && !overlaps_track(cands[j].box, entries_.size())) birth(image, t, cands[j].box, cands[j].score);
  for (std::size_t i = before; i < entries_.size(); ++i) {
    entries_[i].provisional = true;
    // No bridge until a detection confirms the face: four candidate sightings make a track, but
    // a correlation filter would then hold it on the texture it started on for as long as the
    // face model agrees, e.g. on background beside a face.
    entries_[i].target->allow_bridge(false);
  }
}

std::vector<bool> MultiFaceTracker::match(const cv::Mat& image, double t, const std::vector<Detection>& dets,
                                          std::vector<bool>& open, bool are_detections) {
  std::vector<bool> used(dets.size(), false);
  if (dets.empty()) return used;
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<std::vector<double>> cost(open.size(), std::vector<double>(dets.size(), inf));
  std::vector<std::vector<double>> app(open.size(), std::vector<double>(dets.size(), 0.0));
  for (std::size_t i = 0; i < open.size(); ++i) {
    if (!open[i]) continue;
    const Entry& e = entries_[i];
    const double unseen = std::max(0.0, t - e.last_seen_t);
    const double radius = e.track.box.width * (params_.gate_widths + params_.max_speed_widths_per_s * unseen);
    for (std::size_t j = 0; j < dets.size(); ++j) {
      const double dist = centre_distance(e.track.box, dets[j].box);
      if (dist > radius) continue;
      app[i][j] = e.target->appearance_at(image, dets[j].box);
      cost[i][j] = (1.0 - iou(e.track.box, dets[j].box)) + params_.appearance_weight * (1.0 - app[i][j]) +
                   dist / std::max(1.0, radius);
    }
  }
  const auto assigned = assign(cost, std::numeric_limits<double>::max());

  for (std::size_t i = 0; i < open.size(); ++i) {
    if (!assigned[i]) continue;
    const auto j = static_cast<std::size_t>(*assigned[i]);
    Entry& e = entries_[i];
    used[j] = true;
    open[i] = false;
    // In occlusion mode a detection that does not look like this face is the one in front.
    if (e.occlusion && app[i][j] < params_.pf.visible_similarity && params_.method == TrackerMethod::pf) continue;
    if (e.following) {
      e.target->correct(image, dets[j].box, t);
    } else {
      e.target->reset(image, dets[j].box, t);
      e.following = true;
    }
    e.track.box = e.target->snapshot().box;
    e.track.score = dets[j].score;
    e.visible = true;
    e.last_seen_t = e.last_detected_t = t;
    ++e.hits;
    if (are_detections) {
      e.provisional = false;
      e.target->allow_bridge(true);
    }
  }
  return used;
}

bool MultiFaceTracker::overlaps_track(const cv::Rect2f& box, std::size_t entries) const {
  for (std::size_t i = 0; i < entries; ++i) {
    const cv::Rect2f& b = entries_[i].track.box;
    if (iou(b, box) > params_.birth_max_iou || b.contains(centre(box))) return true;
  }
  return false;
}

void MultiFaceTracker::update_states(double t) {
  for (auto& e : entries_) {
    if (e.track.state == TrackState::tentative) {
      const int needed = e.provisional ? params_.candidates.confirm_hits : params_.confirm_hits;
      if (e.hits >= needed) {
        e.track.state = TrackState::confirmed;
        e.provisional = false;
      }
      continue;
    }
    const double unseen = t - e.last_seen_t;
    const bool undetected = params_.max_undetected_s > 0.0 && t - e.last_detected_t > params_.max_undetected_s;
    if (unseen > params_.lost_after_s || undetected) {
      e.track.state = TrackState::lost;
      e.following = false;
      e.track.velocity = {0, 0};
    } else {
      e.track.state = e.visible ? TrackState::confirmed : TrackState::occluded;
    }
  }
  std::erase_if(entries_, [&](const Entry& e) {
    // A provisional track must be seen again and again (each sighting a hit) to stay.
    if (e.provisional) return t - e.born_t > params_.candidates.timeout_s;
    if (e.track.state == TrackState::tentative) return t - e.born_t > params_.tentative_timeout_s;
    return t - e.last_seen_t > params_.max_unseen_s;
  });
  for (auto& e : entries_) e.track.ellipse = inscribed(convert_box(e.track.box, params_.follow_box, kJawEllipse));
}

void MultiFaceTracker::update_occlusion() {
  for (auto& e : entries_) e.occlusion = false;
  for (std::size_t i = 0; i < entries_.size(); ++i)
    for (std::size_t j = i + 1; j < entries_.size(); ++j) {
      Entry& a = entries_[i];
      Entry& b = entries_[j];
      const double reach = params_.occlusion_distance * (a.track.box.width + b.track.box.width) / 2.0;
      if (centre_distance(a.track.box, b.track.box) < reach) a.occlusion = b.occlusion = true;
    }
}

Track MultiFaceTracker::reported(Track track) const {
  track.box = convert_box(track.box, params_.follow_box, params_.face_box);
  return track;
}

std::vector<Track> MultiFaceTracker::tracks() const {
  std::vector<Track> out;
  out.reserve(entries_.size());
  for (const auto& e : entries_) out.push_back(reported(e.track));
  return out;
}

TrackerSnapshot MultiFaceTracker::snapshot() const {
  TrackerSnapshot s;
  s.next_id = next_id_;
  s.frames = frames_;
  for (const auto& e : entries_)
    s.tracks.push_back({reported(e.track), e.target->snapshot(), e.born_t, e.last_seen_t, e.last_detected_t, e.hits,
                        e.following, e.provisional});
  return s;
}

}  // namespace minder::core::track
