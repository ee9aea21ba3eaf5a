// Serving the dashboard's files from one directory. Requests cannot escape it: paths are
// decoded before they are checked, ".." and NUL are refused, and the resolved file (after
// symlinks) must still lie inside the root. "/" serves index.html.
// Thread-safe (reads files only).
#pragma once

#include <minder/api/router.hpp>

#include <filesystem>

namespace minder::api {

[[nodiscard]] Handler static_files(std::filesystem::path root);
[[nodiscard]] std::string mime_type(const std::filesystem::path& file);

}  // namespace minder::api
