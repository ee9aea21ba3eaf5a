// The config document read once into typed values. Each key is described once, in its section's
// schema fragment (server/config/schema/<section>.json): type, bounds, enum, default and
// description. Each section's reader names only the key and the field it fills (SectionReader
// takes the rest from the schema), and read_config() runs every reader on one document.
// ConfigStore calls it once per accepted document and hands the typed value to whoever needs the
// config; nothing else parses a section of the effective config again. The document itself stays
// for what keeps or sends the config as a document: GET /api/v1/config, the overrides file and a
// recording.
//
// Pure and thread-safe (read_config reads the TLS files the mqtt section names, and the host
// name).
#pragma once

#include <minder/server/config/api_config.hpp>
#include <minder/server/config/attention_config.hpp>
#include <minder/server/config/detector_config.hpp>
#include <minder/server/config/mqtt_config.hpp>
#include <minder/server/config/recognition_config.hpp>
#include <minder/server/config/source_config.hpp>
#include <minder/server/config/tracker_config.hpp>
#include <minder/server/control/control_config.hpp>
#include <minder/server/device_config.hpp>
#include <minder/server/log.hpp>
#include <minder/server/people/people_config.hpp>
#include <minder/server/sim/sim_config.hpp>

#include <nlohmann/json.hpp>

#include <concepts>
#include <filesystem>
#include <memory>
#include <optional>

namespace minder::server {

struct Config {
  // The document it was read from (schema defaults filled in, tokens hashed).
  nlohmann::json document;
  ApiConfig api;
  StreamConfig stream;
  SourceConfig source;
  LogLevel log_level = LogLevel::info;
  std::optional<std::filesystem::path> data_dir;  // nullopt: the default (default_data_dir())
  core::DetectorParams detector;
  core::track::TrackingStageParams tracking;  // tracking.detector is `detector`
  RecognitionConfig recognition;
  AttentionConfig attention;
  hw::DevicesConfig devices;
  ControlParams control;
  sim::SimConfig sim;
  PeopleParams people;
  std::optional<mqtt::BridgeParams> mqtt;  // nullopt: mqtt.url is null (no bridge)
};

// Reads a whole document: fills in the schema defaults, validates it against the schema and runs
// every section's reader, each top-level key read by exactly one. Throws ConfigError naming the
// key of the first violation and of anything a reader refuses, the checks the schema cannot state
// among them (a source spec that parses, a listen address that is an IP, a token when listening
// beyond loopback).
[[nodiscard]] Config read_config(nlohmann::json document);

// One section's typed values on either side of a change; they differ.
template <class Section>
struct SectionChange {
  const Section& before;
  const Section& after;
};

// A change of the effective config, as ConfigStore's listeners get it: the typed values before
// and after (shared, so work posted elsewhere can keep them). A listener asks for each section it
// applies and re-applies only those that differ.
struct ConfigChange {
  std::shared_ptr<const Config> before;
  std::shared_ptr<const Config> after;

  // The typed difference of one section: its values before and after when they differ, nullopt
  // when they do not. `change.of(&Config::stream)->after.jpeg_quality`. Every section's value
  // type compares member by member (a defaulted operator==), so a difference is a difference of
  // what the section's reader filled in, not of the document's text. `tracking` holds the
  // detector's parameters too, so it differs whenever `detector` does. The references live as
  // long as the change's shared values.
  template <std::equality_comparable Section>
  [[nodiscard]] std::optional<SectionChange<Section>> of(Section Config::*section) const {
    const Section& b = (*before).*section;
    const Section& a = (*after).*section;
    if (b == a) return std::nullopt;
    return SectionChange<Section>{b, a};
  }
};

}  // namespace minder::server
