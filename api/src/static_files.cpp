#include <minder/api/static_files.hpp>

#include <fstream>
#include <sstream>

namespace minder::api {

namespace fs = std::filesystem;

std::string mime_type(const fs::path& file) {
  const std::string ext = file.extension().string();
  if (ext == ".html") return "text/html; charset=utf-8";
  if (ext == ".js" || ext == ".mjs") return "text/javascript; charset=utf-8";
  if (ext == ".css") return "text/css; charset=utf-8";
  if (ext == ".json") return "application/json";
  if (ext == ".svg") return "image/svg+xml";
  if (ext == ".png") return "image/png";
  if (ext == ".jpg" || ext == ".jpeg") return "image/jpeg";
  if (ext == ".ico") return "image/x-icon";
  if (ext == ".woff2") return "font/woff2";
  if (ext == ".txt" || ext == ".md") return "text/plain; charset=utf-8";
  return "application/octet-stream";
}

Handler static_files(fs::path root) {
  std::error_code root_ec;
  const fs::path canonical_root = fs::weakly_canonical(root, root_ec);
  return [canonical_root](Request req, Reply reply) {
    const auto not_found = [&] {
      reply(Response::error(ApiError(http::status::not_found, "not_found", "no such file: " + req.path)));
    };
    // req.path is already percent-decoded, so "%2e%2e" arrives here as "..".
    for (const auto& seg : split_path(req.path))
      if (seg == ".." || seg == "." || seg.find('\\') != std::string::npos) return not_found();
    fs::path file = canonical_root / fs::path(req.path).relative_path();
    std::error_code ec;
    if (fs::is_directory(file, ec)) file /= "index.html";
    const fs::path resolved = fs::weakly_canonical(file, ec);
    if (ec) return not_found();
    const auto rel = resolved.lexically_relative(canonical_root);
    if (rel.empty() || *rel.begin() == "..") return not_found();
    if (!fs::is_regular_file(resolved, ec)) return not_found();
    std::ifstream in(resolved, std::ios::binary);
    if (!in) return not_found();
    std::ostringstream body;
    body << in.rdbuf();
    Response r;
    r.body = body.str();
    r.content_type = mime_type(resolved);
    r.headers.emplace_back("Cache-Control", "no-cache");
    r.headers.emplace_back("X-Content-Type-Options", "nosniff");
    reply(std::move(r));
  };
}

}  // namespace minder::api
