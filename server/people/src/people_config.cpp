#include <minder/server/people/people_config.hpp>

#include <minder/server/config/section_reader.hpp>

namespace minder::server {

PeopleParams parse_people_config(const nlohmann::json& people) {
  PeopleParams p;
  SectionReader r(people, "people");
  r.boolean("enabled", p.enabled);
  r.number("gate_deg", p.identity.gate_deg);
  r.number("identity_hold_s", p.identity.identity_hold_s);
  r.number("face_width_m", p.identity.face_width_m);
  r.number("range_ratio_max", p.identity.range_ratio_max);
  r.boolean("body_appearance", p.body_appearance);
  r.number("max_rate_hz", p.max_rate_hz);
  r.finish();
  return p;
}

}  // namespace minder::server
