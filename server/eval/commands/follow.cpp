// `minder-eval follow`: the simulated robot following its master, closed loop with the full
// perception pipeline, the ControlLoop and the real serial drivers over the device simulators,
// faster than real time; prints the JSON scored from the simulation's ground truth.
#include <minder/eval/command.hpp>

#include <algorithm>
#include <fstream>
#include <iostream>

#include <minder/server/config_error.hpp>
#include <minder/eval/follow_run.hpp>
#include <minder/server/sim/scenarios.hpp>

namespace {

using minder::eval::UsageError;

nlohmann::json run(const minder::eval::Args& args) {
  minder::server::sim::FollowRunParams p;
  p.scenario = args.str_or("scenario", "follow");
  const auto& known = minder::server::sim::kScenarios;
  if (std::find(known.begin(), known.end(), p.scenario) == known.end())
    throw UsageError("--scenario must be follow, crowd, attention or household");
  const long long seed = args.integer_or("seed", 1);
  if (seed < 0 || seed > 4294967295LL) throw UsageError("--seed must be in [0, 4294967295]");
  p.seed = static_cast<unsigned>(seed);
  p.duration_s = args.number_or("duration", 60.0);
  if (!(p.duration_s > 0 && p.duration_s <= 3600)) throw UsageError("--duration must be in (0, 3600] seconds");
  p.control = args.str_or("control", "default");
  if (p.control != "default" && p.control != "paper") throw UsageError("--control must be default or paper");
  if (args.has("config")) {
    try {
      p.config_patch = nlohmann::json::parse(args.str("config"));
    } catch (const nlohmann::json::parse_error& e) {
      throw UsageError(std::string("--config: not JSON: ") + e.what());
    }
    if (!p.config_patch.is_object()) throw UsageError("--config must be a JSON object (a merge patch of the config)");
  }
  std::ofstream trace;
  if (args.has("trace")) {
    trace.open(args.str("trace"));
    if (!trace) throw UsageError("--trace: cannot write " + args.str("trace"));
    p.on_frame = [&trace](const minder::server::sim::World& w, const minder::core::FrameResult& f,
                          const nlohmann::json& control, const std::vector<std::optional<std::size_t>>& who,
                          const nlohmann::json& persons) {
      nlohmann::json people = nlohmann::json::array();
      for (const auto& q : w.people())
        people.push_back({{"name", q.name}, {"x", q.x}, {"y", q.y}, {"distance_m", w.distance_to(q)},
                          {"bearing_deg", w.bearing_to(q)}});
      nlohmann::json tracks = nlohmann::json::array();
      for (std::size_t i = 0; i < f.tracks.size(); ++i) {
        const auto& t = f.tracks[i];
        const auto& id = t.identity;
        tracks.push_back({{"id", t.id},
                          {"person", who[i] ? nlohmann::json(w.people()[*who[i]].name) : nlohmann::json()},
                          {"box", {t.box.x, t.box.y, t.box.width, t.box.height}},
                          {"state", static_cast<int>(t.state)},
                          {"role", static_cast<int>(id.role)},
                          {"name", id.name ? nlohmann::json(*id.name) : nlohmann::json()},
                          {"votes", id.votes},
                          {"window", id.window},
                          {"distance", id.distance ? nlohmann::json(*id.distance) : nlohmann::json()},
                          {"threshold", id.threshold ? nlohmann::json(*id.threshold) : nlohmann::json()},
                          {"verdict", id.verdict ? nlohmann::json(static_cast<int>(*id.verdict)) : nlohmann::json()}});
      }
      trace << nlohmann::json{{"t", w.time()}, {"robot", {w.robot().x, w.robot().y, w.robot().heading_deg}},
                              {"people", people}, {"detections", f.detections.size()}, {"tracks", tracks},
                              {"persons", persons}, {"control", control}}
                   .dump()
            << "\n";
    };
  }
  minder::server::sim::FollowRunResult r;
  try {
    r = minder::server::sim::run_follow(p);
  } catch (const minder::server::ConfigError& e) {
    throw UsageError(std::string("--config: ") + e.what());
  }
  std::cerr << "follow: " << r.summary["duration_s"].get<double>() << " s simulated in " << r.real_s << " s ("
            << r.summary["duration_s"].get<double>() / r.real_s << "x real time), " << r.unsettled
            << " settles timed out\n";
  return r.summary;
}

const minder::eval::Registration kFollow{
    {"follow",
     "--scenario follow|crowd|attention|household|behind|corridor --seed S --duration SECONDS [--control default|paper] [--config JSON] [--trace FILE.jsonl]",
     {"scenario", "seed", "duration", "control", "config", "trace"},
     {},
     run}};

}  // namespace
