#include <minder/server/sim/sim_config.hpp>

#include <minder/server/config/section_reader.hpp>
#include <minder/server/sim/scenarios.hpp>

namespace minder::server::sim {

SimConfig parse_sim_config(const nlohmann::json& sim) {
  SimConfig c;
  SectionReader r(sim, "sim");
  r.one_of("scenario", c.scenario, {kScenarios.begin(), kScenarios.end()});
  r.integer("seed", c.seed, 0, 4294967295LL);
  r.number("fps", c.camera.fps, 0, 120, SectionReader::Lower::exclusive);
  r.integer("width", c.camera.camera.width, 64, 1920);
  r.integer("height", c.camera.camera.height, 48, 1080);
  r.number("hfov_deg", c.camera.camera.hfov_deg, 10, 120);
  r.string("face_dir", c.camera.face_dir);
  r.finish();
  c.camera.seed = c.seed;
  return c;
}

}  // namespace minder::server::sim
