// One closed-loop run of the simulated robot, as `minder-eval follow` and the closed-loop test do
// it: the SimRig of the scenario, the household enrolled from rendered views, the production
// perception pipeline and ControlLoop built from the config (the embedded defaults with
// `config_patch` merged in), and the world stepped one frame at a time as fast as perception and
// control allow — in lockstep with the device simulators (SimRig::settle), so runs go faster
// than real time when the machine keeps up. Scored by FollowMetrics from the ground truth.
//
// Throws ConfigError for a bad patch or control method, std::runtime_error when the devices do
// not connect or the household cannot be enrolled.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <minder/core/types.hpp>
#include <minder/server/sim/world.hpp>

namespace minder::server::sim {

struct FollowRunParams {
  std::string scenario = "follow";
  unsigned seed = 1;
  double duration_s = 60.0;             // simulated
  std::string control = "default";      // control.method
  nlohmann::json config_patch = nlohmann::json::object();
  // Called after every frame's decision (tracing, debugging): ground truth, perception, control,
  // and for each of the result's tracks the person (index in World::people) whose face is in its
  // box, as FollowMetrics scores it; and the laser people as the loop had them for the decision
  // (the `persons` array of PeopleService::snapshot(): positions, legs, identities, doubt).
  std::function<void(const World&, const core::FrameResult&, const nlohmann::json& control,
                     const std::vector<std::optional<std::size_t>>& track_people, const nlohmann::json& persons)>
      on_frame;
};

struct FollowRunResult {
  // The output's JSON: scenario, seed, duration_s, then FollowMetrics', then `e_stop_reasons`
  // ({reason: count} of every safe stop during the run; e_stops is their total).
  nlohmann::json summary;
  std::optional<World> world;  // at the end (ground truth)
  double real_s = 0.0;     // wall-clock time of the loop
  std::size_t unsettled = 0;  // settles (two a frame) that timed out
};

[[nodiscard]] FollowRunResult run_follow(const FollowRunParams& params);

}  // namespace minder::server::sim
