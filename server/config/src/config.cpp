#include <minder/server/config/config.hpp>
#include <minder/server/config/schema.hpp>
#include <minder/server/config/section_reader.hpp>

namespace minder::server {

using nlohmann::json;

Config read_config(json document) {
  document = with_defaults(config_schema(), std::move(document));
  validate(config_schema(), document);
  Config c;
  // The whole document is read like a section, so finish() refuses a top-level key of the schema
  // that no reader takes.
  SectionReader r(document, "");
  const auto section = [&r](const char* key) -> const json& {
    static const json kEmpty = json::object();
    const json* v = r.find(key);
    return v ? *v : kEmpty;
  };
  c.detector = detector_params_from_json(section("detector"));
  core::track::TrackingStageParams tracking;
  tracking.detector = c.detector;
  c.tracking = parse_tracker_config(section("tracker"), std::move(tracking));
  c.recognition = parse_recognition_config(section("recognition"));
  c.attention = attention_config_from_json(section("attention"));
  c.devices = devices_config_from_json(section("devices"));
  c.control = parse_control_config(section("control"));
  c.sim = sim::parse_sim_config(section("sim"));
  c.people = parse_people_config(section("people"));
  c.mqtt = parse_mqtt_config(section("mqtt"));
  c.source = parse_source_config(section("source"));
  c.api = parse_api_config(section("api"));
  c.stream = parse_stream_config(section("stream"));
  r.choice("log_level", c.log_level, parse_log_level);
  std::string data_dir;
  r.nullable_string("data_dir", data_dir);
  if (!data_dir.empty()) c.data_dir = data_dir;
  r.finish();
  c.document = std::move(document);
  return c;
}

}  // namespace minder::server
