// /api/v1/objects: the objects people may look at (registered over REST, or detected in the
// scene), listed together with stable ids.
#include "routes.hpp"

#include <minder/server/stream_messages.hpp>

#include <set>

namespace minder::server {

using core::attention::ObjectRegistry;
using nlohmann::json;

namespace {

ApiError bad_field(const std::string& field, const std::string& why) {
  return ApiError(http::status::bad_request, "invalid_field", field + ": " + why, field);
}

json object_json(const core::attention::SceneObject& o) {
  auto opt = [](const std::optional<double>& v) { return v ? json(*v) : json(nullptr); };
  return {{"id", o.id},
          {"name", o.name},
          {"source", core::attention::to_string(o.source)},
          {"number", o.number},
          {"box", o.box ? box_json(*o.box) : json(nullptr)},
          {"bearing_deg", opt(o.bearing_deg)},
          {"width_deg", o.width_deg},
          {"range_m", opt(o.range_m)},
          {"azimuth_deg", opt(o.azimuth_deg)},
          {"azimuth_width_deg", o.azimuth_width_deg}};
}

// Reads the fields an object body may carry, with the type checks JSON needs; range and
// consistency checks are the registry's (it names the field too).
struct ObjectFields {
  std::optional<std::string> name;
  std::optional<cv::Rect2f> box;
  std::optional<double> bearing_deg, width_deg, range_m;
};

ObjectFields read_fields(const json& body) {
  if (!body.is_object()) throw ApiError(http::status::bad_request, "bad_json", "the body must be a JSON object");
  static const std::set<std::string> known = {"name", "box", "bearing_deg", "width_deg", "range_m"};
  for (const auto& [k, v] : body.items())
    if (!known.count(k)) throw bad_field(k, "unknown field");
  ObjectFields f;
  if (body.contains("name")) {
    if (!body["name"].is_string()) throw bad_field("name", "must be a string");
    f.name = body["name"].get<std::string>();
  }
  if (body.contains("box") && !body["box"].is_null()) {
    const auto& b = body["box"];
    if (!b.is_array() || b.size() != 4 || !std::all_of(b.begin(), b.end(), [](const json& x) { return x.is_number(); }))
      throw bad_field("box", "must be [x, y, w, h] in scene pixels");
    f.box = cv::Rect2f(b[0].get<float>(), b[1].get<float>(), b[2].get<float>(), b[3].get<float>());
  }
  auto number = [&](const char* key, std::optional<double>& out) {
    if (!body.contains(key) || body[key].is_null()) return;
    if (!body[key].is_number()) throw bad_field(key, "must be a number");
    out = body[key].get<double>();
  };
  number("bearing_deg", f.bearing_deg);
  number("width_deg", f.width_deg);
  number("range_m", f.range_m);
  return f;
}

Response result_or_error(const core::attention::ObjectResult& r, http::status ok) {
  if (const auto* e = std::get_if<core::attention::ValidationError>(&r)) throw bad_field(e->field, e->message);
  return Response::json(object_json(std::get<core::attention::SceneObject>(r)), ok);
}

}  // namespace

void add_object_routes(api::Router& router, std::shared_ptr<ObjectRegistry> objects) {
  router.add_sync(http::verb::get, "/api/v1/objects", Access::read, [objects](const Request&) {
    const auto snap = objects->snapshot();
    json list = json::array();
    for (const auto& o : snap.objects) list.push_back(object_json(o));
    json scene = snap.scene_size ? json{{"width", snap.scene_size->width}, {"height", snap.scene_size->height}} : json(nullptr);
    return Response::json({{"objects", list}, {"scene", scene}});
  });
  router.add_sync(http::verb::get, "/api/v1/objects/{id}", Access::read, [objects](const Request& req) {
    const auto o = objects->get(req.params.at("id"));
    if (!o) throw ApiError(http::status::not_found, "not_found", "no object " + req.params.at("id"));
    return Response::json(object_json(*o));
  });
  router.add_sync(http::verb::post, "/api/v1/objects", Access::write, [objects](const Request& req) {
    const ObjectFields f = read_fields(req.json_body());
    if (!f.name) throw bad_field("name", "is required");
    core::attention::ObjectSpec spec;
    spec.name = *f.name;
    spec.box = f.box;
    spec.bearing_deg = f.bearing_deg;
    if (f.width_deg) spec.width_deg = *f.width_deg;
    spec.range_m = f.range_m;
    return result_or_error(objects->add(spec), http::status::created);
  });
  router.add_sync(http::verb::patch, "/api/v1/objects/{id}", Access::write, [objects](const Request& req) {
    const ObjectFields f = read_fields(req.json_body());
    core::attention::ObjectPatch patch{f.name, f.box, f.bearing_deg, f.width_deg, f.range_m};
    const auto r = objects->patch(req.params.at("id"), patch);
    if (!r) throw ApiError(http::status::not_found, "not_found", "no object " + req.params.at("id"));
    return result_or_error(*r, http::status::ok);
  });
  router.add_sync(http::verb::delete_, "/api/v1/objects/{id}", Access::write, [objects](const Request& req) {
    switch (objects->remove(req.params.at("id"))) {
      case core::attention::RemoveOutcome::removed: {
        Response r;
        r.status = http::status::no_content;
        r.content_type.clear();
        return r;
      }
      case core::attention::RemoveOutcome::read_only:
        throw ApiError(http::status::conflict, "read_only", "detected objects cannot be deleted, only renamed");
      case core::attention::RemoveOutcome::not_found: break;
    }
    throw ApiError(http::status::not_found, "not_found", "no object " + req.params.at("id"));
  });
}

}  // namespace minder::server
