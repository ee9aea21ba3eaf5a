#include <minder/server/sim/sim_config.hpp>

#include <minder/server/config/section_reader.hpp>

namespace minder::server::sim {

SimConfig parse_sim_config(const nlohmann::json& sim) {
  SimConfig c;
  SectionReader r(sim, "sim");
  r.one_of("scenario", c.scenario);
  r.integer("seed", c.seed);
  r.number("fps", c.camera.fps);
  r.integer("width", c.camera.camera.width);
  r.integer("height", c.camera.camera.height);
  r.number("hfov_deg", c.camera.camera.hfov_deg);
  r.string("face_dir", c.camera.face_dir);
  r.finish();
  c.camera.seed = c.seed;
  return c;
}

}  // namespace minder::server::sim
