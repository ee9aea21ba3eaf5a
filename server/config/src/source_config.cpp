#include <minder/server/config/source_config.hpp>

#include <minder/server/config/section_reader.hpp>
#include <minder/server/sim/sim_rig.hpp>

#include <stdexcept>

namespace minder::server {

SourceConfig parse_source_config(const nlohmann::json& section) {
  SourceConfig s;
  SectionReader r(section, "source");
  r.string("spec", s.spec);
  r.boolean("loop", s.loop);
  r.finish();
  try {
    if (!simulated(s)) (void)core::parse_source_spec(s.spec);
  } catch (const std::invalid_argument& e) {
    r.fail("spec", e.what());
  }
  return s;
}

bool simulated(const SourceConfig& source) { return sim::is_sim_source(source.spec); }

core::SourceSpec frame_source_spec(const SourceConfig& source) {
  auto spec = core::parse_source_spec(source.spec);
  if (source.spec.find("loop=") == std::string::npos) spec.loop = source.loop;
  return spec;
}

}  // namespace minder::server
