// Scan -> segments -> leg candidates: jump-distance segmentation and a documented geometric rule
// set that tells leg-shaped segments from walls, furniture legs and clutter. Pure; thread-safe.
#pragma once

#include <minder/core/people/scan.hpp>

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace minder::core::people {

// Consecutive valid echoes closer than the jump distance, in beam order, in the sensor frame.
struct Segment {
  std::vector<Eigen::Vector2d> points;
  std::size_t first_beam = 0;
  std::size_t last_beam = 0;
  // The neighbouring echo just outside this end (at most one beam without echo between) is
  // closer to the sensor: something in front hides the segment's continuation there.
  bool occluded_before = false;
  bool occluded_after = false;
};

struct SegmentationParams {
  // Two neighbouring echoes further apart than this start a new segment. 0.13 m is the
  // benchmark's own clustering distance: a leg stays whole, two people side by side do not merge.
  double jump_m = 0.13;
  // A run of echoes is also cut at a step that stands out of its own beam-to-beam spacing (wider
  // than this many times its median step, and than half the jump distance): a leg standing just
  // in front of something else (another person's leg, a wall's edge) comes out on its own.
  double step_ratio = 4.0;
  double max_range_m = 12.0;  // echoes beyond are ignored (no scanner here reaches further)
};

[[nodiscard]] std::vector<Segment> segment_scan(const PlanarScan& scan, const SegmentationParams& params = {});

struct SegmentFeatures {
  int points = 0;
  double width_m = 0.0;         // first to last point
  double depth_m = 0.0;         // mean distance of the points from that chord, towards the sensor positive
  // Two legs merged into one segment are cut where they meet: at the widest step between
  // neighbouring echoes, not halfway (a person seen obliquely or from close by returns unequal
  // numbers of echoes from the two legs). The parts are points [0, pair_split) and
  // [pair_split, points); half_depth_m is the smaller of their depths, each from its own chord.
  std::size_t pair_split = 0;
  double half_depth_m = 0.0;
  double part_widths_m[2] = {0.0, 0.0};  // of the two parts, first to last point
  double obliquity = 0.0;       // |cos| of the angle between the chord and the line of sight (0 = faces the sensor)
  bool seen_through_gap = false; // occluded at both ends: its true extent is unknown
  double range_m = 0.0;         // of the centroid
  Eigen::Vector2d centroid{0.0, 0.0};
};

[[nodiscard]] SegmentFeatures features_of(const Segment& segment);

// The rule set. A leg seen by a planar scanner at knee-to-shin height is a short convex arc
// 6-18 cm wide; two legs side by side merge into one arc up to ~0.45 m. Chair and table legs are
// narrower, walls and furniture sides are wider and straight.
struct LegRules {
  int min_points = 3;             // the benchmark's own visibility rule
  double min_width_m = 0.07;      // trades missing thin trousers legs against taking table legs
  double max_single_width_m = 0.20;
  double max_pair_width_m = 0.45; // a merged two-leg segment is split in two legs
  // A segment at least flat_check_min_width_m wide whose points bulge towards the sensor by less
  // than this fraction of its width is a flat surface (wall, cupboard side), not a leg; a merged
  // pair must bulge so in each of its two parts, and each part be one leg wide. Narrower
  // segments are exempt: their arc is lost in the noise.
  double min_depth_ratio = 0.06;
  double flat_check_min_width_m = 0.10;
  // A leg's visible arc faces the sensor; a run of echoes along the line of sight is a wall seen
  // at a grazing angle, however short. Above this obliquity (45 deg off facing) it is not a leg.
  double max_obliquity = 0.7;
  // A segment hidden at both ends (a wall glimpsed between two legs) may be any width: not a leg.
};

enum class LegShape { none, one_leg, two_legs };

[[nodiscard]] LegShape classify(const SegmentFeatures& f, const LegRules& rules = {});

// A leg detection: where the leg's axis is (the centroid pushed back along the ray by a leg
// radius estimate), in the sensor frame.
struct LegDetection {
  Eigen::Vector2d position{0.0, 0.0};
};

// All leg detections of one scan: classified segments, merged two-leg segments split in halves.
[[nodiscard]] std::vector<LegDetection> detect_legs(const PlanarScan& scan, const SegmentationParams& seg = {},
                                                    const LegRules& rules = {});

}  // namespace minder::core::people
