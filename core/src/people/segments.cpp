#include <minder/core/people/segments.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace minder::core::people {

namespace {

// Echoes of one jump-distance run, with their beams, and the scratch of cutting it: reused
// from run to run.
struct Run {
  std::vector<Eigen::Vector2d> points;
  std::vector<std::size_t> beams;
  std::vector<double> steps, sorted;
};

// Cuts a run where one step between neighbouring echoes stands out of the run's own spacing:
// wider than step_ratio times the median step and than half the jump distance.
void cut_run(Run& run, const SegmentationParams& params, std::vector<Segment>& out) {
  const std::size_t n = run.points.size();
  run.steps.clear();
  for (std::size_t i = 1; i < n; ++i) run.steps.push_back((run.points[i] - run.points[i - 1]).norm());
  double threshold = std::numeric_limits<double>::infinity();
  if (run.steps.size() >= 2) {  // one step never stands out of itself
    run.sorted.assign(run.steps.begin(), run.steps.end());
    const auto mid = run.sorted.begin() + static_cast<std::ptrdiff_t>(run.sorted.size() / 2);
    std::nth_element(run.sorted.begin(), mid, run.sorted.end());
    threshold = std::max(0.5 * params.jump_m, params.step_ratio * *mid);
  }
  Segment current;
  for (std::size_t i = 0; i < n; ++i) {
    if (i > 0 && run.steps[i - 1] > threshold) {
      out.push_back(std::move(current));
      current = Segment{};
    }
    if (current.points.empty()) current.first_beam = run.beams[i];
    current.points.push_back(run.points[i]);
    current.last_beam = run.beams[i];
  }
  if (!current.points.empty()) out.push_back(std::move(current));
  run.points.clear();
  run.beams.clear();
}

}  // namespace

std::vector<Segment> segment_scan(const PlanarScan& scan, const SegmentationParams& params) {
  std::vector<Segment> out;
  Run run;
  for (std::size_t i = 0; i < scan.ranges_m.size(); ++i) {
    const auto& r = scan.ranges_m[i];
    if (!r || !std::isfinite(*r) || *r <= 0.f || *r > params.max_range_m) continue;
    const double a = scan.bearing_rad(i);
    const Eigen::Vector2d p{*r * std::cos(a), *r * std::sin(a)};
    // A beam without echo between two echoes does not split a segment by itself: only the
    // distance between the echoes does, so a leg with one dropped beam stays one leg.
    if (!run.points.empty() && (p - run.points.back()).norm() > params.jump_m) cut_run(run, params, out);
    run.points.push_back(p);
    run.beams.push_back(i);
  }
  if (!run.points.empty()) cut_run(run, params, out);
  for (std::size_t k = 1; k < out.size(); ++k) {
    auto &a = out[k - 1], &b = out[k];
    if (b.first_beam - a.last_beam > 2) continue;
    const double ra = a.points.back().norm(), rb = b.points.front().norm();
    b.occluded_before = ra < rb;
    a.occluded_after = rb < ra;
  }
  return out;
}

namespace {

// Mean distance of pts[begin, end) from the chord between the first and the last of them,
// positive towards the sensor (the origin).
double depth_of(const std::vector<Eigen::Vector2d>& pts, std::size_t begin, std::size_t end) {
  const Eigen::Vector2d a = pts[begin], chord = pts[end - 1] - a;
  const double width = chord.norm();
  if (end - begin < 2 || width <= 0.0) return 0.0;
  Eigen::Vector2d normal{-chord.y() / width, chord.x() / width};
  if (normal.dot(-a) < 0.0) normal = -normal;
  double depth = 0.0;
  for (std::size_t i = begin; i < end; ++i) depth += (pts[i] - a).dot(normal);
  return depth / static_cast<double>(end - begin);
}

// Where two legs merged into one segment meet: the widest step between neighbouring echoes
// (within a leg the echoes follow its arc beam by beam; from one leg to the other they hop across
// the gap or the crease between them). Each side keeps at least two echoes.
std::size_t pair_split_of(const std::vector<Eigen::Vector2d>& pts) {
  std::size_t split = pts.size() / 2;
  double widest = 0.0;
  for (std::size_t cut = 2; cut + 2 <= pts.size(); ++cut)
    if (const double step = (pts[cut] - pts[cut - 1]).norm(); step > widest) split = cut, widest = step;
  return split;
}

// The leg's axis lies behind the visible arc: for a cylinder of radius r seen from afar, the
// centroid of the echoes is about 0.2 r behind the front and the axis a further 0.8 r.
LegDetection leg_at(const Eigen::Vector2d& centroid, double width_m, double max_single_width_m) {
  const double radius = 0.5 * std::min(width_m, max_single_width_m);
  const double range = centroid.norm();
  const Eigen::Vector2d behind = range > 0.0 ? Eigen::Vector2d(centroid / range) : Eigen::Vector2d(1.0, 0.0);
  return {centroid + 0.8 * radius * behind};
}

Eigen::Vector2d mean_of(const std::vector<Eigen::Vector2d>& pts, std::size_t begin, std::size_t end) {
  Eigen::Vector2d m{0.0, 0.0};
  for (std::size_t i = begin; i < end; ++i) m += pts[i];
  return m / static_cast<double>(end - begin);
}

}  // namespace

SegmentFeatures features_of(const Segment& segment) {
  SegmentFeatures f;
  const auto& pts = segment.points;
  f.points = static_cast<int>(pts.size());
  f.seen_through_gap = segment.occluded_before && segment.occluded_after;
  if (pts.empty()) return f;
  for (const auto& p : pts) f.centroid += p;
  f.centroid /= static_cast<double>(pts.size());
  f.range_m = f.centroid.norm();
  const Eigen::Vector2d chord = pts.back() - pts.front();
  f.width_m = chord.norm();
  if (f.width_m > 0.0 && f.range_m > 0.0) f.obliquity = std::abs(chord.dot(f.centroid)) / (f.width_m * f.range_m);
  f.depth_m = depth_of(pts, 0, pts.size());
  f.pair_split = pair_split_of(pts);
  if (f.pair_split > 0) {
    f.half_depth_m = std::min(depth_of(pts, 0, f.pair_split), depth_of(pts, f.pair_split, pts.size()));
    f.part_widths_m[0] = (pts[f.pair_split - 1] - pts.front()).norm();
    f.part_widths_m[1] = (pts.back() - pts[f.pair_split]).norm();
  }
  return f;
}

LegShape classify(const SegmentFeatures& f, const LegRules& rules) {
  if (f.points < rules.min_points) return LegShape::none;
  if (f.width_m < rules.min_width_m || f.width_m > rules.max_pair_width_m) return LegShape::none;
  if (f.obliquity > rules.max_obliquity || f.seen_through_gap) return LegShape::none;
  if (f.width_m <= rules.max_single_width_m) {
    const bool flat = f.width_m >= rules.flat_check_min_width_m && f.depth_m < rules.min_depth_ratio * f.width_m;
    return flat ? LegShape::none : LegShape::one_leg;
  }
  if (std::max(f.part_widths_m[0], f.part_widths_m[1]) > rules.max_single_width_m) return LegShape::none;
  return f.half_depth_m < rules.min_depth_ratio * 0.5 * f.width_m ? LegShape::none : LegShape::two_legs;
}

std::vector<LegDetection> detect_legs(const PlanarScan& scan, const SegmentationParams& seg, const LegRules& rules) {
  std::vector<LegDetection> legs;
  for (const auto& s : segment_scan(scan, seg)) {
    const SegmentFeatures f = features_of(s);
    switch (classify(f, rules)) {
      case LegShape::none:
        break;
      case LegShape::one_leg:
        legs.push_back(leg_at(f.centroid, f.width_m, rules.max_single_width_m));
        break;
      case LegShape::two_legs: {
        const std::size_t cut = f.pair_split;
        const double w = 0.5 * f.width_m;
        legs.push_back(leg_at(mean_of(s.points, 0, cut), w, rules.max_single_width_m));
        legs.push_back(leg_at(mean_of(s.points, cut, s.points.size()), w, rules.max_single_width_m));
        break;
      }
    }
  }
  return legs;
}

}  // namespace minder::core::people
