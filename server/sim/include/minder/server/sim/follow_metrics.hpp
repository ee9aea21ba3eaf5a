// FollowMetrics — how well the robot followed, scored from the simulation's ground truth (never
// shown to perception): each frame's tracks are matched to the people whose faces project into
// them, and the control decision to the person it targeted.
//
//   time_to_first_identity_ms  master's face first in view (the whole face box inside the image,
//                              not hidden behind a nearer person) → first track of the master
//                              named master
//   time_in_band               share of the time after that with the master 60–120 cm away (Fahn & Wang's band)
//   mean_distance_cm           robot front to the master's body, after the first identity
//   target_lost_s              after the first identity, time with no target (or not the master)
//   followed_wrong_person_s    time the control target was someone else (a face track: the person
//                              whose face is in its box; a laser person, `target_person`: the
//                              person whose body is nearest where the laser places it)
//   master_facing_share        share of the time after the first identity the master's face was
//                              turned to the robot (the renderer draws it), wherever the head looked
//   collisions, e_stops
//   *_direction_reversals_per_min  sign changes of the commanded speeds (DirectionReversals): PTZ
//                              pan + tilt speed; wheels' linear (mean) and turn (difference) speed
//
// Not thread-safe: one owner.
#pragma once

#include <cstdint>
#include <optional>

#include <nlohmann/json.hpp>

#include <minder/core/types.hpp>
#include <minder/server/sim/direction_reversals.hpp>
#include <minder/server/sim/sim_robot.hpp>

namespace minder::server::sim {

class FollowMetrics {
 public:
  explicit FollowMetrics(CameraModel camera) : camera_(camera) {}

  // One frame: the world and head it was rendered with, perception's result, the `control`
  // message of the decision taken on it, and the frame period.
  void observe(const World& world, const HeadPose& head, const core::FrameResult& result, const nlohmann::json& control,
               double dt);
  // The person (index) whose face projects into `box`, if any; faces hidden behind a nearer
  // person (as the camera view draws them) are in no box.
  [[nodiscard]] std::optional<std::size_t> person_in(const World& world, const HeadPose& head, const cv::Rect2f& box) const;
  // The person (index) whose body is within 0.6 m of where the laser places a person at
  // `bearing_deg` and `range_m` (from the robot's front edge), if any.
  [[nodiscard]] std::optional<std::size_t> person_at(const World& world, double bearing_deg, double range_m) const;

  // The output's JSON fields (without scenario/seed; docs/control.md); e_stops as given.
  [[nodiscard]] nlohmann::json summary(std::size_t collisions, std::uint64_t e_stops) const;
  [[nodiscard]] bool identified() const { return first_identity_t_.has_value(); }

 private:
  [[nodiscard]] bool hidden(const World& world, const HeadPose& head, std::size_t person, const Projection& face) const;
  [[nodiscard]] bool whole_face_inside(const Projection& face) const;  // the face's box, as drawn

  CameraModel camera_;
  double t_ = 0.0;
  std::optional<double> in_view_t_, first_identity_t_;
  double after_s_ = 0.0, in_band_s_ = 0.0, distance_sum_ = 0.0, lost_s_ = 0.0, wrong_s_ = 0.0, facing_s_ = 0.0;
  std::size_t distance_n_ = 0;
  // PTZ: any non-zero speed is motion; wheels: ±0.02 of full scale is standing still.
  DirectionReversals pan_, tilt_, linear_{0.02}, turn_{0.02};
};

}  // namespace minder::server::sim
