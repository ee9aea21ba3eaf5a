#include "json_lines.hpp"

#include <fstream>
#include <sstream>

#include <minder/hardware/record/link_log.hpp>

namespace minder::server::recording {
namespace fs = std::filesystem;
using hw::RecordingError;
using nlohmann::json;

std::string read_all(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw RecordingError(p, 0, "cannot open");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void for_each_json_line(const fs::path& file, bool torn_tail, const std::string& what,
                        const std::function<void(const json&, std::uint64_t)>& on_line) {
  const std::string text = read_all(file);
  std::size_t at = 0;
  while (at < text.size()) {
    const std::size_t end = text.find('\n', at);
    if (end == std::string::npos && torn_tail) break;
    if (end == std::string::npos) throw RecordingError(file, at, "truncated line (no newline at the end)");
    try {
      on_line(json::parse(text.substr(at, end - at)), at);
    } catch (const json::exception& e) {  // parse_error, type_error, out_of_range (1e309)
      throw RecordingError(file, at, what + ": " + e.what());
    }
    at = end + 1;
  }
}

fs::path inside(const fs::path& dir, const fs::path& index, std::uint64_t offset, const std::string& rel) {
  const fs::path p(rel);
  if (rel.empty() || p.is_absolute() || rel.find("..") != std::string::npos)
    throw RecordingError(index, offset, "bad file name \"" + rel + "\"");
  return dir / p;
}

}  // namespace minder::server::recording
