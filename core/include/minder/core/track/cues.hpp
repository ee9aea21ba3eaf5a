// The observation cues of Fahn & Wang (section 5.1): Bhattacharyya similarity of discrete
// distributions, and the motion likelihood M_v of Eq. (24)-(28). Pure functions and a small
// value type for the centre history; thread-safe, no hidden state.
#pragma once

#include <opencv2/core.hpp>

#include <cstddef>
#include <deque>
#include <span>
#include <vector>

namespace minder::core::track {

// Bhattacharyya coefficient sum_k sqrt(p_k q_k) of two histograms of equal length, each
// normalised to unit mass first (non-negative entries). 1 = identical distributions,
// 0 = disjoint support. An all-zero histogram has no distribution: the result is 0.
// Throws std::invalid_argument when the lengths differ.
[[nodiscard]] double bhattacharyya(std::span<const float> p, std::span<const float> q);

// The terms of Eq. (28): dis = distance of the candidate centre to the mean of the past
// centres, adis = mean distance of the candidate to each past centre (Eq. 26), vote = share of
// the past orientations that fall in the candidate's orientation (see motion_terms).
struct MotionTerms {
  double dis = 0.0;
  double adis = 0.0;
  double vote = 0.0;
};

// Eq. (28) exactly: 0.25 dis/adis + 0.2 vote + 0.6 when dis <= adis, otherwise
// 0.35 dis/adis + 0.2 vote + 0.2. adis = 0 (candidate on every past centre) gives the
// stationary value 0.6 + 0.2 vote. Not clamped: values above 1 are possible by the formula.
[[nodiscard]] double motion_likelihood(const MotionTerms& m);

// Orientation of Eq. (27): atan((y - Ay)/(x - Ax)) in degrees, in [-90, 90], split into four
// 45-degree bins 0..3 from -90. A vertical move (x = Ax) is +-90 (bin 3 or 0 by the sign of dy).
[[nodiscard]] int orientation_bin(cv::Point2d from_mean, cv::Point2d to);

// Orientation of Eq. (27) in degrees, unbinned: atan((y - Ay)/(x - Ax)) in [-90, 90]; a
// vertical move is +-90 by the sign of dy.
[[nodiscard]] double orientation_deg(cv::Point2d from_mean, cv::Point2d to);

// The last `capacity` centres of one target and the orientation each one had when it was
// recorded (relative to the mean of the centres before it), in degrees; orientations() gives
// their bins. Value type; copyable.
class CentreHistory {
 public:
  explicit CentreHistory(std::size_t capacity = 20) : capacity_(capacity) {}
  void push(cv::Point2d centre);
  void clear();
  [[nodiscard]] std::size_t size() const { return centres_.size(); }
  [[nodiscard]] std::size_t capacity() const { return capacity_; }
  [[nodiscard]] const std::deque<cv::Point2d>& centres() const { return centres_; }
  [[nodiscard]] std::vector<int> orientations() const;  // the bins of angles()
  [[nodiscard]] const std::deque<double>& angles() const { return angles_; }
  [[nodiscard]] cv::Point2d mean() const;

 private:
  std::size_t capacity_;
  std::deque<cv::Point2d> centres_;
  std::deque<double> angles_;  // one orientation per centre that had predecessors
};

// How the vote of Eq. (28) counts past orientations that agree with the candidate's.
//   bins:    the paper's: those in the candidate's own fixed 45-degree bin (orientation_bin).
//   centred: those within 22.5 degrees of the candidate's orientation (a 45-degree window
//            centred on it, modulo 180). Fixed bins split a horizontal (or vertical or
//            diagonal) motion at a bin edge: past orientations a little above and below
//            horizontal fall in two bins, and whichever side holds more of them rewards
//            candidates that drift that way, which then add more orientations on that side.
//            The centred window is symmetric about every candidate, so it has no such edge.
enum class OrientationVote { bins, centred };

// Terms of Eq. (24)-(27) for a candidate centre against the history. The paper's vote is the
// "majority voting on the corresponding orientation": here the share of past orientations that
// agree with the candidate's (`vote`), so it equals the largest share exactly when the
// candidate moves the way the target mostly moved, and it still discriminates between
// candidates (the largest share alone is the same number for every particle). Empty history:
// all terms 0.
[[nodiscard]] MotionTerms motion_terms(const CentreHistory& history, cv::Point2d candidate,
                                       OrientationVote vote = OrientationVote::bins);

// motion_likelihood(motion_terms(...)) clamped to [0, 1] so that it can enter M of Eq. (29).
// An empty history (new target) gives 1: no motion evidence against any candidate.
[[nodiscard]] double motion_cue(const CentreHistory& history, cv::Point2d candidate,
                                OrientationVote vote = OrientationVote::bins);

// Eq. (29): M = (1 - alpha) beta Mc + alpha beta Me + (1 - beta) Mv with beta = 1 - alpha, so
// M = beta^2 Mc + alpha beta Me + alpha Mv, a convex combination (weights sum to 1).
[[nodiscard]] double combine_cues(double colour, double edge, double motion, double alpha);

}  // namespace minder::core::track
