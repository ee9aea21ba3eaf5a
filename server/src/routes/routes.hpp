// Internal: the REST routes, grouped by resource, each group added by one function. They see
// the application only through AppServices, so a route file needs no knowledge of the wiring.
#pragma once

#include <minder/api/router.hpp>
#include <minder/core/attention/object_registry.hpp>
#include <minder/hardware/devices.hpp>
#include <minder/server/background_queue.hpp>
#include <minder/server/enrolment.hpp>
#include <minder/server/track_sampler.hpp>
#include <minder/server/strangers/stranger_book.hpp>
#include <minder/server/config/config_store.hpp>

#include <boost/asio/any_io_executor.hpp>
#include <nlohmann/json.hpp>

#include <functional>

namespace minder::server {

// The names every route file uses (an internal header: these stay inside server/src).
namespace http = boost::beast::http;
using api::Access;
using api::ApiError;
using api::Request;
using api::Response;

// A write the data directory refused. full: no space left (507 insufficient_storage);
// unavailable: it cannot be written, read-only or failing (503 storage_unavailable). The message
// names the problem and says what was not saved; nothing was changed.
enum class StorageFault { full, unavailable };
[[nodiscard]] inline ApiError storage_fault(StorageFault fault, const std::string& what) {
  return fault == StorageFault::full
             ? ApiError(http::status::insufficient_storage, "insufficient_storage", "the data directory is full: " + what)
             : ApiError(http::status::service_unavailable, "storage_unavailable",
                        "the data directory cannot be written: " + what);
}

struct AppServices {
  ConfigStore& config;
  // Work that must not run on an I/O thread (file writes, restarts) is posted here.
  boost::asio::any_io_executor control;
  std::function<nlohmann::json()> health;
  std::function<nlohmann::json()> status;
  std::function<nlohmann::json()> tracks;     // the newest tracks message
  std::function<nlohmann::json()> attention;  // everyone's current attention
  std::function<nlohmann::json(std::uint64_t)> events_since;
  std::function<nlohmann::json(std::uint64_t)> audit_since;  // the audit log's entries after N
};

// /api/v1/health, /status, /config (+ /schema), /tracks, /attention, /events, /audit.
void add_system_routes(api::Router& router, const AppServices& services);

// /api/v1/objects and /api/v1/objects/{id}.
void add_object_routes(api::Router& router, std::shared_ptr<core::attention::ObjectRegistry> objects);

// /api/v1/devices and /api/v1/devices/{name}; `devices` returns the current set (may be null).
void add_device_routes(api::Router& router, std::function<std::shared_ptr<hw::Devices>()> devices);

struct PeopleServices {
  Enrolment& enrolment;
  TrackSampler& sampler;
  BackgroundQueue& gallery_work;   // uploads' decoding and detection, gallery writes
  BackgroundQueue& gallery_reads;  // gallery reads: never behind an upload
  std::function<bool(int)> track_alive;
  // Applies an identity correction to a live track at once: a person, or empty = stranger.
  std::function<void(int, std::optional<core::recognize::Person>)> correct_track;
  std::function<std::optional<int>()> follow_track;
  std::function<void(std::optional<int>)> set_follow_track;
  // A laser person of the latest scan: nullopt = none such; else the face track paired with it.
  std::function<std::optional<std::optional<int>>(int)> laser_face_track;
  // Follow that laser person instead of the master (ControlLoop::set_target_person).
  std::function<void(int)> follow_laser_person;
  // The laser person followed so (ControlLoop::target_person); nullopt = none.
  std::function<std::optional<int>()> followed_laser_person;
};

// /api/v1/people…, /api/v1/master, /api/v1/tracks/{id}/identity.
void add_people_routes(api::Router& router, PeopleServices services);

struct StrangerServices {
  Enrolment& enrolment;
  StrangerBook& book;
  BackgroundQueue& gallery_work;   // the people routes' queues
  BackgroundQueue& gallery_reads;
};

// /api/v1/strangers[/{id}[/thumbnails/{tid}|/enrol]|/purge].
void add_stranger_routes(api::Router& router, StrangerServices services);

// GET /api/v1/openapi.json and GET /metrics (Prometheus text; `metrics_text` renders it).
void add_meta_routes(api::Router& router, std::function<std::string()> metrics_text);

// The config as clients see it: secrets replaced by "***".
[[nodiscard]] nlohmann::json redacted_config(nlohmann::json config);

}  // namespace minder::server
