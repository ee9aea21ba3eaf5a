#include <minder/core/source/frame_source.hpp>

#include <charconv>
#include <stdexcept>

namespace minder::core {
namespace {

std::invalid_argument bad(const std::string& spec, const std::string& why) {
  return std::invalid_argument("source '" + spec + "': " + why);
}

double parse_number(const std::string& spec, const std::string& key, const std::string& v) {
  try {
    std::size_t used = 0;
    const double d = std::stod(v, &used);
    if (used == v.size()) return d;
  } catch (const std::exception&) {
  }
  throw bad(spec, key + " expects a number, got '" + v + "'");
}

bool parse_bool(const std::string& spec, const std::string& key, const std::string& v) {
  if (v == "true" || v == "1") return true;
  if (v == "false" || v == "0") return false;
  throw bad(spec, key + " expects true or false, got '" + v + "'");
}

void apply_option(SourceSpec& s, const std::string& spec, const std::string& key, const std::string& v) {
  if (key == "fps") {
    const double fps = parse_number(spec, key, v);
    if (fps < 0 || fps > 1000) throw bad(spec, "fps must be in [0, 1000]");
    s.fps = fps;
  } else if (key == "loop") {
    s.loop = parse_bool(spec, key, v);
  } else if (s.kind == SourceSpec::Kind::synthetic && (key == "width" || key == "height")) {
    const double d = parse_number(spec, key, v);
    if (d < 32 || d > 4096 || d != static_cast<int>(d)) throw bad(spec, key + " must be an integer in [32, 4096]");
    (key == "width" ? s.width : s.height) = static_cast<int>(d);
  } else if (s.kind == SourceSpec::Kind::synthetic && key == "seed") {
    const double d = parse_number(spec, key, v);
    if (d < 0 || d != static_cast<unsigned>(d)) throw bad(spec, "seed must be a non-negative integer");
    s.seed = static_cast<unsigned>(d);
  } else {
    throw bad(spec, "unknown option '" + key + "'");
  }
}

}  // namespace

SourceSpec parse_source_spec(const std::string& spec) {
  SourceSpec s;
  const auto q = spec.find('?');
  const std::string head = spec.substr(0, q);
  const auto colon = head.find(':');
  const std::string kind = head.substr(0, colon);
  s.target = colon == std::string::npos ? "" : head.substr(colon + 1);

  if (kind == "camera") {
    s.kind = SourceSpec::Kind::camera;
  } else if (kind == "video") {
    s.kind = SourceSpec::Kind::video;
  } else if (kind == "images") {
    s.kind = SourceSpec::Kind::images;
  } else if (kind == "synthetic") {
    s.kind = SourceSpec::Kind::synthetic;
    if (!s.target.empty()) throw bad(spec, "synthetic takes no target");
  } else {
    throw bad(spec, "unknown kind '" + kind + "' (expected camera:, video:, images: or synthetic)");
  }
  if (s.kind != SourceSpec::Kind::synthetic && s.target.empty())
    throw bad(spec, kind + " needs a target after ':'");

  if (q != std::string::npos) {
    std::string rest = spec.substr(q + 1);
    std::size_t pos = 0;
    while (pos <= rest.size()) {
      const auto amp = rest.find('&', pos);
      const std::string kv = rest.substr(pos, amp == std::string::npos ? std::string::npos : amp - pos);
      const auto eq = kv.find('=');
      if (kv.empty() || eq == std::string::npos || eq == 0) throw bad(spec, "options must be key=value");
      apply_option(s, spec, kv.substr(0, eq), kv.substr(eq + 1));
      if (amp == std::string::npos) break;
      pos = amp + 1;
    }
  }
  return s;
}

}  // namespace minder::core
