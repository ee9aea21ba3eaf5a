// People, samples, the master and identity corrections:
//   /api/v1/people[/{id}[/samples[/{sid}[/image]|/from-track]]], /api/v1/master,
//   /api/v1/tracks/{id}/identity.
// Gallery work (detection on uploads, SQLite writes with their fsync) runs on the gallery's
// background queue, never on an I/O thread or the perception pool; reads on a queue of their
// own, so they never wait behind uploads (either answers 503 gallery_busy when full). Every
// change that matters to the model starts a retraining.
#include "gallery_routes.hpp"
#include "routes.hpp"
#include "sample_uploads.hpp"

#include <minder/server/stream_messages.hpp>


#include <set>

namespace minder::server {

using api::Reply;
using gallery::GalleryError;
using nlohmann::json;
using namespace gallery_routes;

namespace {

json sample_json(const gallery::SampleRecord& s) {
  return {{"id", s.id}, {"person_id", s.person_id}, {"content_type", s.content_type}, {"source", s.source}, {"created", s.created}};
}

ApiError from_rejection(const Rejection& r) {
  return ApiError(http::status::unprocessable_entity, r.code, r.message);
}

void on_queue(const PeopleServices& s, Reply reply, std::function<Response()> work) {
  gallery_routes::on_queue(s.gallery_work, std::move(reply), std::move(work));
}
void on_read_queue(const PeopleServices& s, Reply reply, std::function<Response()> work) {
  gallery_routes::on_queue(s.gallery_reads, std::move(reply), std::move(work));
}

}  // namespace

void add_people_routes(api::Router& router, PeopleServices s) {
  auto& enrol = s.enrolment;

  router.add(http::verb::post, "/api/v1/people", Access::write, [s, &enrol](Request req, Reply reply) {
    const json body = object_body(req, {"name", "role"});
    const std::string name = name_field(body);
    const core::Role role = role_field(body).value_or(core::Role::known);
    on_queue(s, std::move(reply), [&enrol, name, role] {
      const auto p = enrol.gallery().create_person(name, role);
      enrol.retrain();
      return Response::json(person_json(p), http::status::created);
    });
  });
  router.add(http::verb::get, "/api/v1/people", Access::read, [s, &enrol](Request, Reply reply) {
    on_read_queue(s, std::move(reply), [&enrol] {
      json list = json::array();
      for (const auto& p : enrol.gallery().list_people()) list.push_back(person_json(p));
      return Response::json({{"people", list}});
    });
  });
  router.add(http::verb::get, "/api/v1/people/{id}", Access::read, [s, &enrol](Request req, Reply reply) {
    const auto id = id_param(req, "id");
    on_read_queue(s, std::move(reply), [&enrol, id] { return Response::json(person_json(enrol.gallery().get_person(id))); });
  });
  router.add(http::verb::patch, "/api/v1/people/{id}", Access::write, [s, &enrol](Request req, Reply reply) {
    const auto id = id_param(req, "id");
    const json body = object_body(req, {"name", "role"});
    std::optional<std::string> name;
    if (body.contains("name")) {
      if (!body["name"].is_string() || body["name"].get<std::string>().empty() || body["name"].get<std::string>().size() > 64)
        throw bad_field("name", "must be a string of 1 to 64 characters");
      name = body["name"].get<std::string>();
    }
    const auto role = role_field(body);
    on_queue(s, std::move(reply), [&enrol, id, name, role] {
      const auto p = enrol.gallery().patch_person(id, name, role);
      enrol.retrain();
      return Response::json(person_json(p));
    });
  });
  router.add(http::verb::delete_, "/api/v1/people/{id}", Access::write, [s, &enrol](Request req, Reply reply) {
    const auto id = id_param(req, "id");
    on_queue(s, std::move(reply), [&enrol, id] {
      enrol.gallery().delete_person(id);
      enrol.retrain();
      return no_content();
    });
  });

  router.add(http::verb::post, "/api/v1/people/{id}/samples", Access::write, [s, &enrol](Request req, Reply reply) {
    const auto id = id_param(req, "id");
    auto uploads = std::make_shared<SampleUploads>(sample_uploads(req));
    on_queue(s, std::move(reply), [&enrol, id, uploads] {
      (void)enrol.gallery().get_person(id);  // 404 before the detector's work
      // All or nothing: every image is checked before any is stored, in one transaction.
      std::vector<gallery::NewSample> samples;
      for (const auto& u : uploads->images) {
        auto checked = enrol.check_upload(u.bytes, u.content_type);
        if (auto* r = std::get_if<Rejection>(&checked))
          throw ApiError(http::status::unprocessable_entity, r->code,
                         uploads->multipart ? u.label + ": " + r->message : r->message);
        samples.push_back(std::move(std::get<gallery::NewSample>(checked)));
      }
      const auto records = enrol.gallery().add_samples(id, samples);
      enrol.retrain();
      if (!uploads->multipart) return Response::json(sample_json(records.front()), http::status::created);
      json list = json::array();
      for (const auto& rec : records) list.push_back(sample_json(rec));
      return Response::json({{"samples", list}}, http::status::created);
    });
  });
  router.add(http::verb::get, "/api/v1/people/{id}/samples", Access::read, [s, &enrol](Request req, Reply reply) {
    const auto id = id_param(req, "id");
    on_read_queue(s, std::move(reply), [&enrol, id] {
      json list = json::array();
      for (const auto& x : enrol.gallery().list_samples(id)) list.push_back(sample_json(x));
      return Response::json({{"samples", list}});
    });
  });
  router.add(http::verb::delete_, "/api/v1/people/{id}/samples/{sid}", Access::write, [s, &enrol](Request req, Reply reply) {
    const auto id = id_param(req, "id"), sid = id_param(req, "sid");
    on_queue(s, std::move(reply), [&enrol, id, sid] {
      enrol.gallery().delete_sample(id, sid);
      enrol.retrain();
      return no_content();
    });
  });
  router.add(http::verb::get, "/api/v1/people/{id}/samples/{sid}/image", Access::read, [s, &enrol](Request req, Reply reply) {
    const auto id = id_param(req, "id"), sid = id_param(req, "sid");
    on_read_queue(s, std::move(reply), [&enrol, id, sid] {
      auto img = enrol.gallery().sample_image(id, sid);
      Response r;
      r.body = std::move(img.bytes);
      r.content_type = img.content_type;
      return r;
    });
  });

  router.add(http::verb::post, "/api/v1/people/{id}/samples/from-track", Access::write, [s, &enrol](Request req, Reply reply) {
    const auto id = id_param(req, "id");
    const json body = object_body(req, {"track_id", "count"});
    if (!body.contains("track_id") || !body["track_id"].is_number_integer()) throw bad_field("track_id", "is required and must be an integer");
    const int count = body.value("count", 10);
    if (!body.value("count", json(10)).is_number_integer() || count < 1 || count > 50) throw bad_field("count", "must be an integer from 1 to 50");
    const int track = body["track_id"];
    if (!s.track_alive(track)) throw ApiError(http::status::not_found, "not_found", "no live track " + std::to_string(track));
    s.sampler.request(track, count, [s, &enrol, id, reply](TrackSampler::Outcome out) {
      if (out.error) return reply(Response::error(from_rejection(*out.error)));
      on_queue(s, reply, [&enrol, id, samples = std::move(out.samples)] {
        json list = json::array();
        for (const auto& rec : enrol.gallery().add_samples(id, samples)) list.push_back(sample_json(rec));
        enrol.retrain();
        return Response::json({{"samples", list}}, http::status::created);
      });
    });
  });

  router.add(http::verb::get, "/api/v1/master", Access::read, [s, &enrol](Request, Reply reply) {
    on_read_queue(s, std::move(reply), [&enrol, s] {
      const auto m = enrol.gallery().master();
      const auto t = s.follow_track();
      const auto laser = s.followed_laser_person();
      return Response::json({{"person", m ? person_json(*m) : json(nullptr)},
                             {"track_id", t ? json(*t) : json(nullptr)},
                             {"laser_track_id", laser ? json(*laser) : json(nullptr)}});
    });
  });
  router.add(http::verb::put, "/api/v1/master", Access::write, [s, &enrol](Request req, Reply reply) {
    const json body = object_body(req, {"person_id", "track_id", "laser_track_id"});
    if (body.contains("person_id") + body.contains("track_id") + body.contains("laser_track_id") != 1)
      throw ApiError(http::status::bad_request, "invalid_field", "give exactly one of person_id, track_id and laser_track_id",
                     "person_id");
    if (body.contains("laser_track_id")) {
      if (!body["laser_track_id"].is_number_integer()) throw bad_field("laser_track_id", "must be an integer");
      const int laser = body["laser_track_id"];
      const auto face = s.laser_face_track(laser);
      if (!face) throw ApiError(http::status::not_found, "not_found", "no person " + std::to_string(laser) + " in the latest scan");
      s.follow_laser_person(laser);
      // track_id: the face paired with the person now, if any (the person is followed either way).
      return reply(Response::json({{"person", nullptr}, {"track_id", *face ? json(**face) : json(nullptr)}, {"laser_track_id", laser}}));
    }
    if (body.contains("track_id")) {
      if (!body["track_id"].is_number_integer()) throw bad_field("track_id", "must be an integer");
      const int track = body["track_id"];
      if (!s.track_alive(track)) throw ApiError(http::status::not_found, "not_found", "no live track " + std::to_string(track));
      s.set_follow_track(track);
      return reply(Response::json({{"person", nullptr}, {"track_id", track}, {"laser_track_id", nullptr}}));
    }
    if (!body["person_id"].is_null() && !body["person_id"].is_number_integer()) throw bad_field("person_id", "must be an integer or null");
    const auto person = body["person_id"].is_null() ? std::nullopt : std::optional<std::int64_t>(body["person_id"].get<std::int64_t>());
    on_queue(s, std::move(reply), [&enrol, s, person] {
      enrol.gallery().set_master(person);
      s.set_follow_track(std::nullopt);
      enrol.retrain();
      const auto m = enrol.gallery().master();
      return Response::json({{"person", m ? person_json(*m) : json(nullptr)}, {"track_id", nullptr}, {"laser_track_id", nullptr}});
    });
  });

  router.add(http::verb::post, "/api/v1/tracks/{id}/identity", Access::write, [s, &enrol](Request req, Reply reply) {
    const auto track = static_cast<int>(id_param(req, "id"));
    const json body = object_body(req, {"person_id", "keep_sample"});
    if (!body.contains("person_id") || !(body["person_id"].is_null() || body["person_id"].is_number_integer()))
      throw bad_field("person_id", "is required: a person id, or null for \"not this person\" (stranger)");
    if (body.contains("keep_sample") && !body["keep_sample"].is_boolean()) throw bad_field("keep_sample", "must be a boolean");
    if (!s.track_alive(track)) throw ApiError(http::status::not_found, "not_found", "no live track " + std::to_string(track));
    const auto person = body["person_id"].is_null() ? std::nullopt : std::optional<std::int64_t>(body["person_id"].get<std::int64_t>());
    const bool keep = body.value("keep_sample", false);
    on_queue(s, std::move(reply), [s, &enrol, track, person, keep] {
      std::optional<gallery::PersonRecord> who;
      if (person) who = enrol.gallery().get_person(*person);
      s.correct_track(track, who ? std::optional<core::recognize::Person>(core::recognize::Person{who->id, who->name, who->role})
                                 : std::nullopt);
      if (keep && person) {
        s.sampler.request(track, 1, [s, &enrol, id = *person](TrackSampler::Outcome out) {
          if (out.error) return;
          // The correction stands even when its sample cannot be kept (a full queue, a failed write).
          (void)s.gallery_work.try_post([&enrol, id, samples = std::move(out.samples)] {
            try {
              enrol.gallery().add_samples(id, samples);
              enrol.retrain();
            } catch (const std::exception&) {
            }
          });
        });
      }
      return Response::json({{"track_id", track}, {"person", who ? person_json(*who) : json(nullptr)}});
    });
  });
}

}  // namespace minder::server
