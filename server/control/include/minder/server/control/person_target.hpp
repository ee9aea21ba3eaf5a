// Following the master's laser person when the master's face is not followed: the value the
// people tracker hands the control loop, the choice of the person to follow, and where that
// person's bearing falls in the image, so the face controller steers by it unchanged.
// Pure; thread-safe.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <minder/core/control/commands.hpp>
#include <minder/core/types.hpp>

namespace minder::server {

// One confirmed laser person as the people tracker reports it, robot frame.
struct LaserPerson {
  int id = 0;
  double bearing_deg = 0.0;               // 0 ahead, counter-clockwise positive
  double range_m = 0.0;                   // from the laser to the person's track
  std::optional<std::int64_t> person_id;  // the identity carried from a face, if any
  core::Role role = core::Role::stranger; // that identity's role (meaningless without person_id)
  bool in_doubt = false;                  // the identity may have passed to someone else (a crossing)
};

// The people of one tracked scan.
using LaserPersons = std::vector<LaserPerson>;

enum class PersonChoice { none, follow, in_doubt };

struct MasterPerson {
  PersonChoice choice = PersonChoice::none;
  std::optional<LaserPerson> person;  // with `follow`: the one to follow; with `in_doubt`: who it was
};

// The one person carrying a master identity and not in doubt. A master identity in doubt, or
// carried by more than one person, is `in_doubt`: nobody is followed (never a stranger).
[[nodiscard]] MasterPerson master_person(const LaserPersons& persons);

// The controller's view of a target at `bearing_deg` from the body with the head at `pan_deg`
// (positive right): the image column where the bearing falls (beyond the image edge when it is
// outside the field of view, up to 80° off the optical axis), the row at the centre (the tilt
// holds), and the distance.
[[nodiscard]] core::control::TargetView view_of_bearing(double bearing_deg, double pan_deg, int width, int height,
                                                        double hfov_deg, std::optional<double> distance_cm);

}  // namespace minder::server
