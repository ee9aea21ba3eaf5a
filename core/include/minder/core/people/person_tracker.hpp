// Leg detections -> person tracks. Each person is one constant-velocity Kalman filter (position
// and velocity in the fixed frame) that takes up to two legs per scan: legs are assigned to the
// tracks' two leg slots by a global nearest-neighbour assignment (Hungarian) inside a gate, a
// track with both legs is updated with their midpoint, with one leg with a looser measurement.
// Legs no track takes pair up into new tentative tracks. Management: tentative -> confirmed after
// enough hits and, when odometry places the scanner in a fixed frame, once there is evidence that
// it is no static object: it has moved away from where it started, or its legs stand where
// earlier scans saw through (free_space.hpp: something moved in). Furniture, door frames and bins
// never walk and are never seen through; a person standing still since before the laser first
// saw their place is reported once they take their first steps. Deleted after missed scans
// (tentative) or coasting too long (confirmed); of two tracks on one person the younger is deleted.
//
// Not thread-safe: one tracker per laser, fed in scan order. Deterministic.
#pragma once

#include <minder/core/people/free_space.hpp>
#include <minder/core/people/scan.hpp>
#include <minder/core/people/segments.hpp>

#include <Eigen/Core>

#include <optional>
#include <vector>

namespace minder::core::people {

struct PersonTrackerParams {
  SegmentationParams segmentation;
  LegRules legs;
  FreeSpaceParams free_space;
  double accel_noise = 2.0;         // white-acceleration density (m^2/s^3): how fast walkers turn and stop
  double pair_sd_m = 0.06;          // measurement noise of a two-leg midpoint
  double single_sd_m = 0.15;        // of one leg standing for the person (the other leg is up to 0.4 m away)
  double initial_speed_sd = 1.0;    // m/s, a new track's velocity uncertainty
  double leg_gate_m = 0.55;         // a leg further than this (plus the track's own 2-sigma) is not its leg
  double max_gate_m = 1.0;
  double second_leg_cost_m = 0.15;  // extra cost of a track's second leg: spreads legs over close tracks
  double pair_max_m = 0.6;          // two unassigned legs closer than this start one person
  int confirm_hits = 3;             // hits a tentative track needs
  int tentative_misses = 2;         // missed scans in a row that delete a tentative track
  // With odometry a tentative track also needs either evidence that it is no static object:
  double min_travel_m = 0.5;        // distance from where it started, or
  int free_views = 2;               // remembered scans that saw through a leg's place (one could be a stray echo)...
  int free_hits = 2;                // ...on this many of the scans the track took legs
  double max_coast_s = 1.5;         // a confirmed track unseen this long is deleted
  double duplicate_m = 0.3;         // two tracks this close are one person...
  double duplicate_speed_mps = 0.5; // ...if tentative, or if their velocities differ by less than this
};

enum class TrackState { tentative, confirmed };

struct PersonTrack {
  int id = 0;
  TrackState state = TrackState::tentative;
  Eigen::Vector2d position{0.0, 0.0};  // fixed frame
  Eigen::Vector2d velocity{0.0, 0.0};  // m/s, fixed frame
  Eigen::Matrix4d covariance = Eigen::Matrix4d::Identity();  // of (x, y, vx, vy)
  int hits = 0;       // scans with at least one leg
  int scans = 0;      // scans since birth, including it
  int misses = 0;     // scans in a row without a leg
  double last_seen_s = 0.0;
  int legs_seen = 0;  // legs taken on the last scan (0, 1 or 2)
  Eigen::Vector2d origin{0.0, 0.0};  // where it started, fixed frame
  int free_hits = 0;  // scans on which it took a leg standing where earlier scans saw through
};

class PersonTracker {
 public:
  explicit PersonTracker(PersonTrackerParams params = {});

  // One sweep; `sensor` places the scanner in the fixed frame at the sweep's time (odometry; an
  // identity pose for a scanner known to stand still). Without it the sensor frame is the fixed
  // frame and motion is no evidence: tracks are confirmed on hits alone. Scans must come in time
  // order; a scan not later than the previous one is ignored.
  void update(const PlanarScan& scan, const std::optional<Pose2>& sensor = std::nullopt);

  [[nodiscard]] const std::vector<PersonTrack>& tracks() const { return tracks_; }
  // The people the tracker reports: the confirmed tracks.
  [[nodiscard]] std::vector<PersonTrack> people() const;
  // The leg detections of the last scan taken, in the fixed frame.
  [[nodiscard]] const std::vector<Eigen::Vector2d>& legs() const { return legs_; }

 private:
  void predict(double dt);
  // taken[k]: indices of the legs track k took.
  void associate(const std::vector<Eigen::Vector2d>& legs, std::vector<std::vector<std::size_t>>& taken,
                 std::vector<bool>& used) const;
  void correct(PersonTrack& t, const std::vector<Eigen::Vector2d>& legs) const;
  void start_tracks(const std::vector<Eigen::Vector2d>& legs, const std::vector<bool>& used,
                    const std::vector<bool>& moved_in, double t_s);
  void manage(double t_s, bool fixed_frame_known);

  PersonTrackerParams params_;
  std::vector<PersonTrack> tracks_;
  std::vector<Eigen::Vector2d> legs_;
  FreeSpaceMemory free_space_;
  std::optional<double> last_t_s_;
  int next_id_ = 1;
};

}  // namespace minder::core::people
