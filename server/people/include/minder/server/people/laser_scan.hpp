// The seam between the laser drivers and the people tracker: a decoded scan of any configured
// scanner (hw::LaserScan: degrees, wall-clock stamp) as core's PlanarScan (radians, seconds).
// Pure; thread-safe.
#pragma once

#include <minder/core/people/scan.hpp>
#include <minder/hardware/laser.hpp>

namespace minder::server {

[[nodiscard]] core::people::PlanarScan to_planar_scan(const hw::LaserScan& scan);

}  // namespace minder::server
