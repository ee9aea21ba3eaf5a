// The built-in scenarios of the simulated robot, seeded (positions, heights, timings jitter with
// the seed; the same seed gives the same run):
//   follow     the master walks a path with turns and pauses; a stranger crosses between robot
//              and master;
//   crowd      several people standing and strolling, the master among them, and a passer-by
//              crossing between robot and master every ~17 s;
//   attention  one person standing by a table with objects on it;
//   household  the master walks as in follow, and three strangers walk about the room, each
//              crossing between robot and master now and then (only the master is enrolled);
//   behind     the master faces the robot at the start, then walks a loop through the room with
//              corners and stops and never looks back; a stranger crosses between robot and
//              master now and then;
//   corridor   as behind, in a corridor 2.4 m wide and 14 m long: the master walks its length with
//              stops and stands at the far end; a stranger steps across between robot and master.
// A table with objects stands in every room but the corridor. Pure.
#pragma once

#include <string>
#include <vector>

#include <minder/server/sim/world.hpp>

namespace minder::server::sim {

inline const std::vector<std::string> kScenarios{"follow", "crowd", "attention", "household", "behind", "corridor"};

// Throws std::invalid_argument for an unknown scenario name.
[[nodiscard]] World make_scenario(const std::string& name, unsigned seed);

}  // namespace minder::server::sim
