#include "sample_uploads.hpp"

#include <minder/api/multipart.hpp>

namespace minder::server {

namespace {

constexpr const char* kField = "image";
// More files than this in one request is a batch job, not an enrolment; 413 says so early.
constexpr std::size_t kMaxImages = 20;

ApiError unsupported(const std::string& why) {
  return ApiError(http::status::unsupported_media_type, "unsupported_media_type", why);
}

}  // namespace

SampleUploads sample_uploads(Request& req) {
  SampleUploads out;
  if (req.content_type.rfind("image/", 0) == 0) {
    if (req.body.empty()) throw ApiError(http::status::bad_request, "empty_body", "the body holds no image");
    out.images.push_back({std::move(req.body), req.content_type, "the body"});
    return out;
  }
  if (req.content_type != "multipart/form-data")
    throw unsupported("send the photo as the raw body with its image/* content type, or as multipart/form-data "
                      "files in the field \"image\"");
  out.multipart = true;
  api::MultipartLimits limits;
  limits.max_parts = kMaxImages;
  auto parts = api::parse_multipart(req.body, api::multipart_boundary(req.content_type_full), limits);
  for (std::size_t i = 0; i < parts.size(); ++i) {
    auto& p = parts[i];
    const std::string label =
        "image " + std::to_string(i + 1) + (p.filename && !p.filename->empty() ? " (" + *p.filename + ")" : "");
    if (p.name != kField)
      throw ApiError(http::status::bad_request, "invalid_field", "unknown form field '" + p.name + "' (send files as \"image\")",
                     p.name);
    if (p.content_type.rfind("image/", 0) != 0)
      throw unsupported(label + " has content type " + p.content_type + ", not image/*");
    if (p.body.empty()) throw ApiError(http::status::bad_request, "empty_body", label + " is empty", kField);
    out.images.push_back({std::move(p.body), p.content_type, label});
  }
  return out;
}

}  // namespace minder::server
