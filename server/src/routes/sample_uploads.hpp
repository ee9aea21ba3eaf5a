// Internal: the images of a POST /api/v1/people/{id}/samples request. Either the raw body with
// its image/* content type (one image), or multipart/form-data whose parts are all files in
// the field "image" (one image each, in order). Throws ApiError: 415 for another content type
// or a part that is not image/*, 400 for an empty image, a malformed body or another field,
// 413 for too many parts (api/multipart.hpp). Runs on the I/O thread: parsing only, no
// decoding. Pure; thread-safe.
#pragma once

#include "routes.hpp"

#include <string>
#include <vector>

namespace minder::server {

struct ImageUpload {
  std::string bytes;
  std::string content_type;
  std::string label;  // how errors name it: "the body", or "image 2 (b.jpg)"
};

struct SampleUploads {
  std::vector<ImageUpload> images;
  bool multipart = false;  // the reply lists samples; a raw body gets the one sample
};

[[nodiscard]] SampleUploads sample_uploads(Request& req);

}  // namespace minder::server
