#include <minder/server/replay/recording.hpp>

#include <opencv2/imgcodecs.hpp>

#include "json_lines.hpp"

#include <minder/server/record/recording_format.hpp>

namespace minder::server {
namespace fs = std::filesystem;
using hw::RecordingError;
using nlohmann::json;
using recording::inside;
using recording::read_all;

namespace {

// Whether `m` has no `key` or has it with a value `is` accepts.
template <class Is>
bool absent_or(const json& m, const char* key, Is is) {
  return !m.contains(key) || is(m[key]);
}

json parse_manifest(const fs::path& p) {
  const std::string text = read_all(p);
  json m;
  try {
    m = json::parse(text);
  } catch (const json::parse_error& e) {
    throw RecordingError(p, e.byte > 0 ? e.byte - 1 : 0, "not valid JSON");
  } catch (const json::out_of_range&) {  // a number beyond a double's range (1e309)
    throw RecordingError(p, 0, "not valid JSON (a number beyond a double's range)");
  }
  // value() with a json default: a key of another type is a mismatch, never a json::type_error.
  if (!m.is_object() || m.value("format", json()) != recording::kFormat)
    throw RecordingError(p, 0, std::string("not a minder recording (\"format\" is not \"") + recording::kFormat + "\")");
  const json version = m.value("format_version", json());
  if (!version.is_number_integer() || version.get<int>() < recording::kOldestReadableVersion ||
      version.get<int>() > recording::kFormatVersion)
    throw RecordingError(p, 0, "format_version " + version.dump() + ", this build reads " +
                                   std::to_string(recording::kOldestReadableVersion) + " to " +
                                   std::to_string(recording::kFormatVersion));
  if (!m.contains("config") || !m["config"].is_object()) throw RecordingError(p, 0, "no \"config\" object");
  if (!m.contains("links") || !m["links"].is_array()) throw RecordingError(p, 0, "no \"links\" array");
  const auto is_string = [](const json& v) { return v.is_string(); };
  if (!absent_or(m, "frames", [&](const json& f) { return f.is_object() && absent_or(f, "index", is_string); }))
    throw RecordingError(p, 0, "\"frames\" is not an object with a string \"index\"");
  if (!absent_or(m, "messages", is_string)) throw RecordingError(p, 0, "\"messages\" is not a string");
  if (version.get<int>() >= 2 && !(m.contains("gallery") && m["gallery"].is_string()))
    throw RecordingError(p, 0, "format_version " + version.dump() + " needs a \"gallery\" index");
  if (!absent_or(m, "complete", [](const json& v) { return v.is_boolean(); }))
    throw RecordingError(p, 0, "\"complete\" is not true or false");
  if (!absent_or(m, "frame_count", [](const json& v) { return v.is_number_unsigned(); }))
    throw RecordingError(p, 0, "\"frame_count\" is not a count");
  return m;
}

// libjpeg decodes a cut JPEG as a partly grey image with only a warning, so a cut file is found
// by its missing end marker (JPEG EOI, PNG IEND) instead.
bool has_end_marker(const std::string& data, const fs::path& file) {
  const auto ext = file.extension().string();
  const bool jpeg_ok = data.size() >= 2 && static_cast<unsigned char>(data[data.size() - 2]) == 0xFF &&
                       static_cast<unsigned char>(data.back()) == 0xD9;
  const bool png_ok = data.size() >= 12 && data.compare(data.size() - 8, 4, "IEND") == 0;
  return !((ext == ".jpg" && !jpeg_ok) || (ext == ".png" && !png_ok));
}

bool has_end_marker(const fs::path& file) { return has_end_marker(read_all(file), file); }

void check_complete(const fs::path& file) {
  const std::string data = read_all(file);
  if (!has_end_marker(data, file)) throw RecordingError(file, data.size(), "truncated frame image (no end marker)");
}

std::vector<RecordedFrame> parse_index(const fs::path& dir, const fs::path& index, bool torn_tail) {
  std::vector<RecordedFrame> frames;
  recording::for_each_json_line(index, torn_tail, "bad frame line", [&](const json& line, std::uint64_t at) {
    RecordedFrame f;
    f.seq = line.at("seq").get<std::uint64_t>();
    f.t = line.at("t").get<double>();
    f.t_ns = line.at("t_ns").get<std::int64_t>();
    f.file = inside(dir, index, at, line.at("file").get<std::string>());
    f.devices = line.value("devices", json(nullptr));
    if (!frames.empty() && (f.t < frames.back().t || f.seq <= frames.back().seq))
      throw RecordingError(index, at, "frames out of order");
    if (!fs::exists(f.file)) throw RecordingError(index, at, "frame file " + f.file.string() + " is missing");
    frames.push_back(std::move(f));
  });
  return frames;
}

}  // namespace

Recording open_recording(const fs::path& dir) {
  Recording r;
  r.dir = dir;
  const fs::path manifest = dir / recording::kManifest;
  r.manifest = parse_manifest(manifest);
  r.config = r.manifest["config"];
  const json frames = r.manifest.value("frames", json::object());
  const fs::path index = inside(dir, manifest, 0, frames.value("index", recording::kFrameIndex));
  // A recording whose manifest never said "complete" was cut by a crash: it is read up to its
  // last complete frame. A complete one with a cut file is corrupt, and an error.
  const bool cut = !r.manifest.value("complete", false);
  r.frames = parse_index(dir, index, cut);
  // The image is written before its index line, so only the last indexed frames can be cut (by a
  // power loss, which does not keep the order of writes).
  while (cut && !r.frames.empty() && !has_end_marker(r.frames.back().file)) r.frames.pop_back();
  if (r.manifest.value("complete", false) && r.manifest.value("frame_count", std::uint64_t{0}) != r.frames.size())
    throw RecordingError(index, fs::file_size(index),
                         "the manifest says " + std::to_string(r.manifest.value("frame_count", 0)) + " frames, the index has " +
                             std::to_string(r.frames.size()));
  for (const auto& link : r.manifest["links"]) {
    if (!link.is_object() || !link.contains("file") || !link["file"].is_string())
      throw RecordingError(manifest, 0, "a link without a \"file\"");
    r.links.push_back(hw::read_link_log(inside(dir, manifest, 0, link["file"].get<std::string>()),
                                        cut ? hw::TornTail::drop : hw::TornTail::error));
  }
  if (r.manifest.contains("gallery"))
    r.gallery = read_gallery_snapshots(dir, inside(dir, manifest, 0, r.manifest["gallery"].get<std::string>()), cut);
  r.messages = inside(dir, manifest, 0, r.manifest.value("messages", recording::kMessages));
  return r;
}

cv::Mat load_frame(const RecordedFrame& frame) {
  check_complete(frame.file);
  cv::Mat image = cv::imread(frame.file.string(), cv::IMREAD_UNCHANGED);
  if (image.empty()) {
    std::error_code ec;
    throw RecordingError(frame.file, 0, "cannot decode the frame image (" + std::to_string(fs::file_size(frame.file, ec)) + " bytes)");
  }
  return image;
}

}  // namespace minder::server
