// Recorded, annotated laser scans in the leg-tracker benchmark export: a folder with
// scan_meta.json (beam geometry), scans.csv (`t,ranges`, ranges `;`-joined metres with inf/nan
// for no echo), people_gt.csv (`t,person_id,x,y` in the laser frame, joined to scans by t) and,
// optionally, laser_pose.csv (`t,x,y,yaw` of the laser in the odometry frame, one row per scan).
// Echoes outside [range_min, range_max] (0 = masked) become "no echo".
#pragma once

#include <minder/eval/people/clear_mot.hpp>
#include <minder/core/people/scan.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace minder::core::people {

struct LoggedScan {
  PlanarScan scan;
  std::optional<Pose2> sensor;   // from laser_pose.csv when the folder has one
  std::vector<Labelled> people;  // labelled people, laser frame; empty = nobody labelled
};

struct ScanLog {
  std::string name;              // the folder's name
  double range_max_m = 0.0;
  std::vector<LoggedScan> scans; // in time order
};

// Throws std::runtime_error naming the file (and line) on a missing file or malformed row, and
// when a label's or a pose's time matches no scan.
[[nodiscard]] ScanLog load_scan_log(const std::filesystem::path& dir);

}  // namespace minder::core::people
