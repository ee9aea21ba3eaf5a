// Which face is which laser person, and who each person is. Pure state over value types.
//
// On each frame every seen face is given a bearing from the robot (camera model and PTZ pan) and,
// from its box, a range; faces and people are paired one to one, closest bearings first, within
// the gate and only where the ranges agree (IdentityParams::range_ratio_max). A face within the
// gate of more than one person is paired but changes no identity (it could be any of them).
// A paired person takes the face's identity when recognition named the face; it keeps that identity after
// the face leaves the view (or while recognition is undecided on it) until
//   - its laser track ends (retain() no longer lists it),
//   - a face named as someone else is paired with it (the newer identity replaces it), or one
//     that recognition calls a stranger on at least `stranger_votes` votes,
//   - the same identity is confirmed on another person (one person has one body), or
//   - no face has confirmed it for `identity_hold_s`.
// Body appearance (on_bodies(), after on_faces() of the same frame) is evidence for the people no
// face is paired with: a body claimed as a person's identity (BodyEvidence) at their bearing
// re-confirms that identity, or gives it back to a person holding none when no one else holds
// it — only to the person who last carried it (a face called it a stranger) or to a laser
// track born since it was lost (the track that carried it ended in an occlusion) nearer the
// carrier's last position than anyone else's then, never to a person the laser tracked apart
// from its carrier all along; a body claimed as anyone else's drops the person's identity. A
// body claimed as an identity another person carries gives that identity to nobody and marks the
// carrier (body_seen_elsewhere, unless a face confirms the carrier on the same frame): its track
// may have passed to someone else (IdentityDoubt). A claim within the gate of more than one
// person (with a face or not) changes nothing, as such a face does: it could be either body.
//
// Bearings: degrees, 0 ahead, counter-clockwise (left) positive, from the robot; positions in the
// robot's frame (x ahead, y left), metres. Times in seconds on one monotonic clock of the caller.
// Not thread-safe (plain state); deterministic.
#pragma once

#include <minder/core/types.hpp>
#include <minder/server/people/people_config.hpp>

#include <Eigen/Core>

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace minder::server {

struct PersonIdentity {
  std::int64_t person_id = 0;
  std::string name;
  core::Role role = core::Role::known;
  double share = 0.0;  // how sure recognition was when it last named the face: votes / window
};

struct FaceSighting {
  int track_id = 0;
  double bearing_deg = 0.0;
  std::optional<PersonIdentity> identity;  // empty: a stranger, or recognition still undecided
  int stranger_votes = 0;                  // without identity: votes behind "a stranger" (0 = undecided)
  std::optional<double> range_m{};         // from the camera, judged by the box (face_range_m); empty: unknown
};

struct PersonAt {
  int id = 0;
  Eigen::Vector2d position{0.0, 0.0};  // robot frame
};

struct PersonIdentityState {
  Eigen::Vector2d born_at{0.0, 0.0};       // where on_faces() first had the person
  Eigen::Vector2d position{0.0, 0.0};      // ... and where on the latest frame
  std::optional<int> face_track;           // the face paired with the person on the latest frame
  std::optional<PersonIdentity> identity;  // carried from a face
  double confirmed_t = 0.0;                // when a face (or the body) last showed that identity
  bool confirmed_now = false;              // the face paired on the latest frame showed it
  bool body_confirmed_now = false;         // the latest on_bodies() claims showed it
  bool body_seen_elsewhere = false;        // ... or showed its body on another person (no face here now)
};

struct BodyClaim;

// A face's bearing from the robot: core::people::camera_bearing_deg of its box centre (the camera
// model's horizontal field of view) plus the head's pan (positive = to the right, as the PTZ
// reports it).
[[nodiscard]] double face_bearing_deg(const cv::Rect2f& box, int frame_width, double hfov_deg, double pan_deg);

// A face box's range from the camera for a face face_width_m wide (core::people::camera_range_m).
[[nodiscard]] double face_range_m(const cv::Rect2f& box, int frame_width, double hfov_deg, double face_width_m);

[[nodiscard]] double bearing_deg_of(const Eigen::Vector2d& robot_frame);

class PersonIdentities {
 public:
  explicit PersonIdentities(IdentityParams params = {}) : params_(params) {}

  // One frame's faces at time t against the people where the laser places them now.
  void on_faces(const std::vector<PersonAt>& people, const std::vector<FaceSighting>& faces, double t);
  // The same frame's body claims (see above); people unknown to on_faces() are ignored.
  void on_bodies(const std::vector<PersonAt>& people, const std::vector<BodyClaim>& claims, double t);
  // The laser's live people: everyone else is forgotten; identities past their hold are dropped.
  void retain(const std::vector<int>& person_ids, double t);

  [[nodiscard]] const PersonIdentityState* find(int person_id) const;
  void set_params(const IdentityParams& params) { params_ = params; }

 private:
  // Where an identity went when it left its carrier for nobody (a dropping face or body, the
  // hold, the track's end): the carrier, and the newest person the laser tracked then.
  struct Lost {
    int carrier = 0;
    int newest_then = 0;
    Eigen::Vector2d where{0.0, 0.0};       // the carrier's last position
    std::vector<Eigen::Vector2d> others;  // everyone else's then
  };
  void lose(int person, PersonIdentityState& s);  // s (person's) no longer carries its identity
  // Whether a body may give `identity` back to `person`: its last carrier, or a track born
  // since it was lost (person ids grow) nearer where the carrier was last than where anyone
  // else was then; never someone the laser tracked apart all along.
  [[nodiscard]] bool may_take_back(int person, std::int64_t identity) const;

  IdentityParams params_;
  std::map<int, PersonIdentityState> states_;
  std::map<std::int64_t, PersonIdentity> named_;  // every identity a face has shown, as last shown
  std::map<std::int64_t, Lost> lost_;            // identities nobody carries, since a face last gave them
};

}  // namespace minder::server
