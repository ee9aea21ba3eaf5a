#include <minder/server/sim/sim_config.hpp>

#include <algorithm>

#include <minder/server/config_error.hpp>
#include <minder/server/sim/scenarios.hpp>

namespace minder::server::sim {

SimConfig parse_sim_config(const nlohmann::json& sim) {
  if (!sim.is_object()) throw ConfigError("sim", "must be an object");
  SimConfig c;
  for (const auto& [key, v] : sim.items()) {
    const std::string k = "sim." + key;
    const auto number = [&](double lo, double hi) {
      if (!v.is_number() || v.get<double>() < lo || v.get<double>() > hi)
        throw ConfigError(k, "must be a number between " + std::to_string(lo) + " and " + std::to_string(hi));
      return v.get<double>();
    };
    const auto integer = [&](long long lo, long long hi) {
      if (!v.is_number_integer() || v.get<long long>() < lo || v.get<long long>() > hi)
        throw ConfigError(k, "must be an integer between " + std::to_string(lo) + " and " + std::to_string(hi));
      return v.get<long long>();
    };
    if (key == "scenario") {
      if (!v.is_string() || std::find(kScenarios.begin(), kScenarios.end(), v.get<std::string>()) == kScenarios.end())
        throw ConfigError(k, "must be follow, crowd or attention");
      c.scenario = v.get<std::string>();
    } else if (key == "seed") {
      c.seed = static_cast<unsigned>(integer(0, 4294967295LL));
    } else if (key == "fps") {
      c.camera.fps = number(0, 120);
      if (c.camera.fps <= 0) throw ConfigError(k, "must be > 0");
    } else if (key == "width") {
      c.camera.camera.width = static_cast<int>(integer(64, 1920));
    } else if (key == "height") {
      c.camera.camera.height = static_cast<int>(integer(48, 1080));
    } else if (key == "hfov_deg") {
      c.camera.camera.hfov_deg = number(10, 120);
    } else if (key == "face_dir") {
      if (!v.is_string() || v.get<std::string>().empty()) throw ConfigError(k, "must be a non-empty path");
      c.camera.face_dir = v.get<std::string>();
    } else {
      throw ConfigError(k, "unknown key");
    }
  }
  c.camera.seed = c.seed;
  return c;
}

}  // namespace minder::server::sim
