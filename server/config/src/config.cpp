#include <minder/server/config/config.hpp>
#include <minder/server/config/schema.hpp>
#include <minder/server/config/semantic_checks.hpp>

#include <algorithm>

namespace minder::server {

using nlohmann::json;

Config read_config(json document) {
  document = with_defaults(config_schema(), std::move(document));
  validate(config_schema(), document);
  Config c;
  c.detector = detector_params_from_json(document["detector"]);
  core::track::TrackingStageParams tracking;
  tracking.detector = c.detector;
  c.tracking = parse_tracker_config(document["tracker"], std::move(tracking));
  c.recognition = parse_recognition_config(document["recognition"]);
  c.attention = attention_config_from_json(document["attention"]);
  c.devices = devices_config_from_json(document["devices"]);
  c.control = parse_control_config(document["control"]);
  c.sim = sim::parse_sim_config(document["sim"]);
  c.people = parse_people_config(document["people"]);
  c.mqtt = parse_mqtt_config(document["mqtt"]);
  check_semantics(document);
  c.document = std::move(document);
  return c;
}

bool ConfigChange::changed(std::initializer_list<std::string_view> any_of) const {
  return std::any_of(any_of.begin(), any_of.end(), [&](std::string_view key) {
    return std::find(sections.begin(), sections.end(), key) != sections.end();
  });
}

std::vector<std::string> changed_sections(const json& before, const json& after) {
  std::vector<std::string> keys;
  for (const auto* doc : {&before, &after})
    for (const auto& [key, value] : doc->items())
      if (before.value(key, json()) != after.value(key, json()) && std::find(keys.begin(), keys.end(), key) == keys.end())
        keys.push_back(key);
  std::sort(keys.begin(), keys.end());
  return keys;
}

}  // namespace minder::server
