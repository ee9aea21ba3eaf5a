// Strangers, the anonymous people the robot keeps seeing (stranger_book.hpp):
//   GET /api/v1/strangers, GET|DELETE /api/v1/strangers/{id},
//   GET /api/v1/strangers/{id}/thumbnails/{tid}, POST /api/v1/strangers/{id}/enrol,
//   POST /api/v1/strangers/purge.
// Gallery work runs on the gallery's background queues, like the people routes (reads on their
// own); enrolling one retrains.
#include "gallery_routes.hpp"
#include "routes.hpp"

#include <cmath>

namespace minder::server {

using api::Reply;
using nlohmann::json;
using namespace gallery_routes;

namespace {

json stranger_json(const gallery::StrangerRecord& s) {
  json thumbs = json::array();
  for (const auto tid : s.thumbnails)
    thumbs.push_back({{"id", tid}, {"href", "/api/v1/strangers/" + std::to_string(s.id) + "/thumbnails/" + std::to_string(tid)}});
  return {{"id", s.id},
          {"label", "stranger " + std::to_string(s.id)},
          {"first_seen", s.first_seen},
          {"last_seen", s.last_seen},
          {"times_seen", s.times_seen},
          {"thumbnails", thumbs}};
}

}  // namespace

void add_stranger_routes(api::Router& router, StrangerServices s) {
  router.add(http::verb::get, "/api/v1/strangers", Access::read, [s](Request, Reply reply) {
    on_queue(s.gallery_reads, std::move(reply), [s] {
      json list = json::array();
      for (const auto& x : s.enrolment.gallery().list_strangers()) list.push_back(stranger_json(x));
      const auto p = s.book.params();
      return Response::json({{"enabled", p.enabled}, {"retention_days", p.retention_days}, {"strangers", list}});
    });
  });
  router.add(http::verb::get, "/api/v1/strangers/{id}", Access::read, [s](Request req, Reply reply) {
    const auto id = id_param(req, "id");
    on_queue(s.gallery_reads, std::move(reply), [s, id] { return Response::json(stranger_json(s.enrolment.gallery().get_stranger(id))); });
  });
  router.add(http::verb::get, "/api/v1/strangers/{id}/thumbnails/{tid}", Access::read, [s](Request req, Reply reply) {
    const auto id = id_param(req, "id"), tid = id_param(req, "tid");
    on_queue(s.gallery_reads, std::move(reply), [s, id, tid] {
      auto img = s.enrolment.gallery().stranger_thumbnail(id, tid);
      Response r;
      r.body = std::move(img.bytes);
      r.content_type = img.content_type;
      return r;
    });
  });
  router.add(http::verb::delete_, "/api/v1/strangers/{id}", Access::write, [s](Request req, Reply reply) {
    const auto id = id_param(req, "id");
    on_queue(s.gallery_work, std::move(reply), [s, id] {
      s.enrolment.gallery().delete_stranger(id);
      s.book.forget({id});
      return no_content();
    });
  });
  router.add(http::verb::post, "/api/v1/strangers/{id}/enrol", Access::write, [s](Request req, Reply reply) {
    const auto id = id_param(req, "id");
    // {"name", "role"}: a new person; {"person_id"}: more samples of an existing one.
    const json body = object_body(req, {"name", "role", "person_id"});
    std::optional<std::int64_t> into;
    std::string name;
    core::Role role = core::Role::known;
    if (body.contains("person_id")) {
      if (body.contains("name") || body.contains("role"))
        throw ApiError(http::status::bad_request, "invalid_field", "give either name (and role) or person_id", "person_id");
      if (!body["person_id"].is_number_integer()) throw bad_field("person_id", "must be an integer");
      into = body["person_id"].get<std::int64_t>();
    } else {
      name = name_field(body);
      role = role_field(body).value_or(core::Role::known);
    }
    on_queue(s.gallery_work, std::move(reply), [s, id, into, name, role] {
      auto& gallery = s.enrolment.gallery();
      const auto person = into ? gallery.enrol_stranger_as(id, *into) : gallery.enrol_stranger(id, name, role);
      s.book.forget({id});
      s.enrolment.retrain();
      return Response::json(person_json(person), into ? http::status::ok : http::status::created);
    });
  });
  router.add(http::verb::post, "/api/v1/strangers/purge", Access::write, [s](Request req, Reply reply) {
    // No body (or {}) purges every stranger; {"not_seen_for_days": D} only those not seen for D days.
    std::optional<double> days;
    if (!req.body.empty()) {
      const json body = object_body(req, {"not_seen_for_days"});
      if (body.contains("not_seen_for_days")) {
        const json& d = body["not_seen_for_days"];
        if (!d.is_number() || !std::isfinite(d.get<double>()) || d.get<double>() < 0)
          throw bad_field("not_seen_for_days", "must be a number >= 0");
        days = d.get<double>();
      }
    }
    on_queue(s.gallery_work, std::move(reply), [s, days] {
      std::optional<std::chrono::system_clock::time_point> cutoff;
      if (days) cutoff = std::chrono::system_clock::now() - days_duration(*days);
      const auto ids = s.enrolment.gallery().purge_strangers(cutoff);
      s.book.forget(ids);
      return Response::json({{"deleted", ids}});
    });
  });
}

}  // namespace minder::server
