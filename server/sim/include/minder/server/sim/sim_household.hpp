// The simulated household, enrolled automatically when minderd runs on the simulated robot:
// "master" (role master: the face the scenario's master wears) and up to `friends` friends
// "friend N" (role known: faces nobody in the room wears; recognition needs several people to
// learn what tells faces apart, and the stranger must stay unknown). Each is
// enrolled from views rendered by the head camera of the person standing in front of the robot
// at several distances and offsets — uploaded through Enrolment::check_upload exactly as a
// user's photographs, so the production detector must find the face in each. Strangers and
// guests are never enrolled; perception learns nothing else from the simulation. With no friends
// (the household scenario) the faces nobody wears are instead strangers the robot has seen
// (Enrolment::set_seen_strangers): background for the stranger decision, never named.
//
// Idempotent: people of these names whose samples came from the same faces (source
// "sim:seed=S") are kept; otherwise both are replaced. Call on one thread at a time with the
// other check_upload() callers (the App's gallery work queue).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include <minder/server/enrolment.hpp>
#include <minder/server/sim/sim_frame_source.hpp>

namespace minder::server::sim {

inline constexpr const char* kMasterName = "master";
inline constexpr const char* kFriendPrefix = "friend ";
inline constexpr std::size_t kFriends = 8;

// The friends enrolled with the master: none in the household scenario (the master alone, as a
// one-person household enrols), kFriends otherwise.
[[nodiscard]] inline std::size_t friends_enrolled_in(const std::string& scenario) {
  return scenario == "household" ? 0 : kFriends;
}

struct HouseholdOutcome {
  std::int64_t master_id = 0;
  int people = 0, samples = 0;  // in the gallery now
  bool enrolled = false;        // false: kept from an earlier run
};

// The enrolment views of a person of height `height_m` wearing `face` (320×240 by `camera`).
[[nodiscard]] std::vector<cv::Mat> enrolment_views(const cv::Mat& face, double height_m, const CameraModel& camera);

// Throws std::runtime_error when a person ends up with fewer than 3 accepted views (the message
// says why the views were rejected), and the gallery's errors.
HouseholdOutcome enrol_household(const SimFrameSource& camera, const World& world, unsigned seed,
                                 Enrolment& enrolment, std::size_t friends = kFriends);

}  // namespace minder::server::sim
