#include <minder/server/replay/expect.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include <minder/hardware/record/link_log.hpp>

namespace minder::server {
using nlohmann::json;

json ExpectReport::to_json() const {
  return {{"frames", frames},
          {"matched", matched},
          {"mismatches", mismatches},
          {"mismatch_count", mismatch_count},
          {"identity_changes_expected", identity_changes_expected},
          {"identity_changes_got", identity_changes_got},
          {"commands_mismatched", commands_mismatched}};
}

std::vector<json> read_json_lines(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw hw::RecordingError(file, 0, "cannot open");
  std::ostringstream s;
  s << in.rdbuf();
  const std::string text = s.str();
  std::vector<json> out;
  std::size_t at = 0;
  while (at < text.size()) {
    std::size_t end = text.find('\n', at);
    if (end == std::string::npos) end = text.size();
    if (end > at) {
      try {
        out.push_back(json::parse(text.substr(at, end - at)));
      } catch (const json::exception&) {  // parse_error, or out_of_range for 1e309
        throw hw::RecordingError(file, at, "line is not JSON");
      }
      if (!out.back().is_object() || !out.back().contains("seq") || !out.back().contains("type"))
        throw hw::RecordingError(file, at, "a message needs \"type\" and \"seq\"");
    }
    at = end + 1;
  }
  return out;
}

namespace {

enum class Kind { box, time, millis, angle, value };

Kind kind_of(const std::string& key, Kind inherited) {
  if (key == "box" || key == "center" || key == "axes" || key == "detections") return Kind::box;
  if (key == "t") return Kind::time;
  if (key.size() > 3 && key.compare(key.size() - 3, 3, "_ms") == 0) return Kind::millis;
  if (key == "yaw" || key == "pitch" || key == "roll" || (key.size() > 4 && key.compare(key.size() - 4, 4, "_deg") == 0))
    return Kind::angle;
  return inherited;
}

bool close(double a, double b, Kind k, const Tolerances& tol) {
  const double d = std::abs(a - b);
  switch (k) {
    case Kind::box: return d <= tol.box_px;
    case Kind::time: return d <= tol.time_s;
    case Kind::millis: return d <= tol.time_s * 1000.0;
    case Kind::angle: return d <= tol.angle_deg;
    case Kind::value: break;
  }
  return d <= tol.value * std::max({1.0, std::abs(a), std::abs(b)});
}

// Appended, not `path + "/" + k`: GCC 12 warns falsely (-Wrestrict) on that concatenation.
std::string child(const std::string& path, const std::string& key) {
  std::string p = path;
  p += '/';
  p += key;
  return p;
}

struct Diff {
  std::string path;
  json expected, got;
};

// First difference between `e` and `g`, or nullopt.
std::optional<Diff> first_diff(const json& e, const json& g, const std::string& path, Kind kind, const Tolerances& tol) {
  if (e.is_number() && g.is_number()) {
    if (close(e.get<double>(), g.get<double>(), kind, tol)) return std::nullopt;
    return Diff{path, e, g};
  }
  if (e.type() != g.type()) return Diff{path, e, g};
  if (e.is_object()) {
    for (const auto& [k, v] : e.items()) {
      if (!g.contains(k)) return Diff{child(path, k), v, nullptr};
      if (auto d = first_diff(v, g[k], child(path, k), kind_of(k, kind), tol)) return d;
    }
    for (const auto& [k, v] : g.items())
      if (!e.contains(k)) return Diff{child(path, k), nullptr, v};
    return std::nullopt;
  }
  if (e.is_array()) {
    if (e.size() != g.size()) return Diff{child(path, "#size"), e.size(), g.size()};
    for (std::size_t i = 0; i < e.size(); ++i)
      if (auto d = first_diff(e[i], g[i], child(path, std::to_string(i)), kind, tol)) return d;
    return std::nullopt;
  }
  if (e != g) return Diff{path, e, g};
  return std::nullopt;
}

// Messages of one frame keyed by type, track and occurrence, so order within a frame does not matter.
using FrameMessages = std::map<std::string, json>;

std::map<std::uint64_t, FrameMessages> by_frame(const std::vector<json>& messages) {
  std::map<std::uint64_t, FrameMessages> frames;
  std::map<std::pair<std::uint64_t, std::string>, int> seen;
  for (const auto& m : messages) {
    const auto seq = m.value("seq", std::uint64_t{0});
    std::string key = m.value("type", "");
    if (m.contains("track_id")) {
      key += '#';
      key += m["track_id"].dump();
    }
    const int occurrence = seen[{seq, key}]++;
    key += '@';
    key += std::to_string(occurrence);
    frames[seq][key] = m;
  }
  return frames;
}

std::uint64_t count_type(const std::vector<json>& messages, const char* type) {
  std::uint64_t n = 0;
  for (const auto& m : messages) n += m.value("type", "") == type ? 1 : 0;
  return n;
}

}  // namespace

ExpectReport compare_messages(const std::vector<json>& expected, const std::vector<json>& got, const Tolerances& tol) {
  ExpectReport report;
  report.identity_changes_expected = count_type(expected, "identity");
  report.identity_changes_got = count_type(got, "identity");
  const auto e_frames = by_frame(expected), g_frames = by_frame(got);
  std::map<std::uint64_t, bool> seqs;
  for (const auto& [s, _] : e_frames) seqs[s] = true;
  for (const auto& [s, _] : g_frames) seqs[s] = true;
  static const FrameMessages kNone;
  auto note = [&](std::uint64_t seq, const std::string& type, const std::string& path, const json& e, const json& g) {
    ++report.mismatch_count;
    if (report.mismatches.size() < kMaxListed)
      report.mismatches.push_back({{"seq", seq}, {"type", type}, {"path", path}, {"expected", e}, {"got", g}});
  };
  for (const auto& [seq, _] : seqs) {
    ++report.frames;
    const auto ei = e_frames.find(seq), gi = g_frames.find(seq);
    const FrameMessages& e = ei == e_frames.end() ? kNone : ei->second;
    const FrameMessages& g = gi == g_frames.end() ? kNone : gi->second;
    bool ok = true, commands_ok = true;
    for (const auto& [key, em] : e) {
      const std::string type = em.value("type", "");
      const auto it = g.find(key);
      if (it == g.end()) {
        note(seq, type, "", em, nullptr);
        ok = false;
        if (type == "control") commands_ok = false;
        continue;
      }
      if (auto d = first_diff(em, it->second, "", Kind::value, tol)) {
        note(seq, type, d->path, d->expected, d->got);
        ok = false;
      }
      if (type == "control")
        for (const char* part : {"ptz", "wheels"})
          if (first_diff(em.value(part, json()), it->second.value(part, json()), "", Kind::value, tol)) commands_ok = false;
    }
    for (const auto& [key, gm] : g)
      if (!e.count(key)) {
        note(seq, gm.value("type", ""), "", nullptr, gm);
        ok = false;
        if (gm.value("type", "") == "control") commands_ok = false;
      }
    report.matched += ok ? 1 : 0;
    report.commands_mismatched += commands_ok ? 0 : 1;
  }
  return report;
}

}  // namespace minder::server
