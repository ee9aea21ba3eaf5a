// The improved particle filter of Fahn & Wang, section 5, as a TargetTracker.
//
// Per frame: the particle set of the previous frame is moved by the dynamic model and jittered
// (propagation), each particle is weighed by M of Eq. (29) over the colour, edge and motion
// cues, Dis = sqrt(1 - M), pi = exp(-Dis^2 / (2 sigma^2)) / (sqrt(2 pi) sigma) (observation),
// particles at or above the threshold are duplicated into even-weighted copies and the rest
// dropped (selection), and the estimate is taken (the heaviest particle, or the weighted mean of
// the kept ones). The first pass has 30 particles; further passes of 10 particles search locally
// with a shrinking spread until the estimate moves less than `settle_px`.
//
// Beyond the paper (each switchable, measured by `minder-eval tracking`): a constant-velocity
// dynamic model instead of a random walk, the weighted-mean estimate, quadrant histograms, and
// in occlusion mode a hidden face (appearance below `visible_similarity`) coasts on its velocity
// instead of following particles onto the face in front of it. In occlusion mode (another
// face is near, the tracker says so) the velocity is held (damped by `coast_damping`) and the
// estimate stays within `occlusion_max_step` widths per frame of the prediction, and the
// motion cue's orientation vote is the centred one instead of the paper's bins
// (OrientationVote in cues.hpp). The velocity is measured on the detection-corrected positions.
// Detector silence: a KCF correlation filter set up from the last detection (SilenceBridge)
// takes its first sample on the first frame no detection corrected (at the detection's box, so
// it trails the face by one frame's motion, not by bridge_after_s of it), follows the face on
// every further silent frame, and once no detection has corrected the filter for
// `bridge_after_s` pulls the estimate `bridge_gain` of the way onto its box each frame; the box
// keeps the size of the last detection (the particles' scale jitter would otherwise random-walk
// it). Whether the face is
// seen is still the face model's call, not the bridge's. Never in occlusion mode: there the
// filter would latch onto the face in front, so the bridge is dropped until the next detection.
// Detections pull the size only `detection_size_gain` of the way (the face's size changes
// slowly; one detection's scale is noisy), the position `detection_gain`.
// Deterministic for a given seed. Not thread-safe.
#pragma once

#include <minder/core/track/appearance.hpp>
#include <minder/core/track/target.hpp>

#include <cstdint>
#include <memory>

namespace minder::core::track {

enum class Estimator { heaviest, weighted_mean };

struct ParticleFilterParams {
  int first_pass_particles = 30;
  int local_pass_particles = 10;
  int max_local_passes = 3;
  double settle_px = 1.0;
  double sigma = 0.15;               // of the weight Gaussian, on Dis
  double selection_threshold = 0.5;  // kept when pi >= this x the heaviest pi
  // Motion weight of Eq. (29) with beta = 1 - alpha, so M = beta^2 Mc + alpha beta Me + alpha Mv.
  double alpha = 0.3;
  double occlusion_alpha = 0.7;      // in occlusion mode the weights move toward motion
  int motion_history = 20;           // num of Eq. (24)-(26)
  double position_noise = 0.10;      // std of the centre jitter, in box widths (first pass)
  // Std of the log-scale jitter (first pass). 0 (default): the box size follows the detections
  // alone (detection_size_gain), because the particles' scale random walk between detections
  // set the size a detector silence is held at, and that size then depended on the seed.
  double scale_noise = 0.0;
  double local_shrink = 0.5;         // spread factor per local pass
  bool constant_velocity = true;     // false = the paper's random walk around the last estimate
  double velocity_smoothing = 0.6;   // weight of the old velocity in its running estimate
  Estimator estimator = Estimator::weighted_mean;
  double model_adapt = 0.03;         // face model learning rate from a visible estimate
  double detection_adapt = 0.3;      // from an associated detection
  double detection_gain = 0.8;       // how far a detection pulls the position onto itself
  double detection_size_gain = 0.3;  // how far a detection pulls the box size onto its own
  double bridge_after_s = 0.05;      // no detection this long: the KCF bridge corrects the estimate
  double bridge_gain = 0.8;          // how far the bridge's box pulls the estimate per frame (0 = off)
  double visible_similarity = 0.6;   // appearance at or above = the face is seen
  double coast_damping = 0.97;       // velocity factor per frame in occlusion mode
  double occlusion_max_step = 0.05;  // in occlusion mode, widths the estimate may stray per frame
  CueParams cues;

  bool operator==(const ParticleFilterParams&) const = default;
};

[[nodiscard]] std::unique_ptr<TargetTracker> make_particle_filter(const ParticleFilterParams& params,
                                                                  std::uint64_t seed);

}  // namespace minder::core::track
