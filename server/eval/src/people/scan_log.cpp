#include <minder/eval/people/scan_log.hpp>

#include <opencv2/core/persistence.hpp>

#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <stdexcept>
#include <string_view>

namespace minder::core::people {

namespace {

[[noreturn]] void fail(const std::filesystem::path& file, std::size_t line, const std::string& what) {
  throw std::runtime_error(file.string() + ":" + std::to_string(line) + ": " + what);
}

double number(std::string_view s, const std::filesystem::path& file, std::size_t line) {
  if (s == "inf" || s == "+inf") return std::numeric_limits<double>::infinity();
  if (s == "-inf") return -std::numeric_limits<double>::infinity();
  if (s == "nan") return std::numeric_limits<double>::quiet_NaN();
  double v = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size()) fail(file, line, "not a number: '" + std::string(s) + "'");
  return v;
}

std::vector<std::string_view> split(std::string_view s, char sep) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= s.size(); ++i)
    if (i == s.size() || s[i] == sep) {
      out.push_back(s.substr(start, i - start));
      start = i + 1;
    }
  return out;
}

// Rows of a CSV file after its header, each split at commas; `columns` is the expected count.
template <class RowFn>
void read_csv(const std::filesystem::path& file, std::size_t columns, RowFn&& row) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  std::string text;
  std::getline(in, text);  // header
  for (std::size_t line = 2; std::getline(in, text); ++line) {
    if (!text.empty() && text.back() == '\r') text.pop_back();
    if (text.empty()) continue;
    const auto cells = split(text, ',');
    if (cells.size() != columns) fail(file, line, "expected " + std::to_string(columns) + " columns");
    row(cells, line);
  }
}

// Stamps are written with 6 decimals in every file, so they join exactly at microseconds.
long long micros(double t) { return std::llround(t * 1e6); }

}  // namespace

ScanLog load_scan_log(const std::filesystem::path& dir) {
  ScanLog log;
  log.name = dir.filename().string();
  if (log.name.empty()) log.name = dir.parent_path().filename().string();
  const auto meta_path = dir / "scan_meta.json";
  if (!std::filesystem::exists(meta_path)) throw std::runtime_error("cannot read " + meta_path.string());
  cv::FileStorage meta(meta_path.string(), cv::FileStorage::READ | cv::FileStorage::FORMAT_JSON);
  const double angle_min = meta["angle_min"].real(), increment = meta["angle_increment"].real();
  const double range_min = meta["range_min"].real();
  log.range_max_m = meta["range_max"].real();
  const int count = static_cast<int>(meta["count"]);
  if (count <= 0 || increment <= 0.0 || log.range_max_m <= 0.0)
    throw std::runtime_error(meta_path.string() + ": needs count, angle_increment and range_max > 0");

  std::map<long long, std::size_t> index;  // stamp (us) -> scan
  const auto scans_path = dir / "scans.csv";
  read_csv(scans_path, 2, [&](const std::vector<std::string_view>& cells, std::size_t line) {
    LoggedScan s;
    s.scan.t_s = number(cells[0], scans_path, line);
    s.scan.angle_min_rad = angle_min;
    s.scan.angle_increment_rad = increment;
    const auto ranges = split(cells[1], ';');
    if (ranges.size() != static_cast<std::size_t>(count))
      fail(scans_path, line, "expected " + std::to_string(count) + " ranges, got " + std::to_string(ranges.size()));
    s.scan.ranges_m.reserve(ranges.size());
    for (const auto r : ranges) {
      const double v = number(r, scans_path, line);
      s.scan.ranges_m.push_back(std::isfinite(v) && v >= range_min && v <= log.range_max_m
                                    ? std::optional<float>(static_cast<float>(v))
                                    : std::nullopt);
    }
    if (!log.scans.empty() && s.scan.t_s <= log.scans.back().scan.t_s) fail(scans_path, line, "scans out of time order");
    index[micros(s.scan.t_s)] = log.scans.size();
    log.scans.push_back(std::move(s));
  });
  const auto scan_at = [&](double t, const std::filesystem::path& file, std::size_t line) -> LoggedScan& {
    const auto it = index.find(micros(t));
    if (it == index.end()) fail(file, line, "no scan has this time");
    return log.scans[it->second];
  };
  const auto gt_path = dir / "people_gt.csv";
  read_csv(gt_path, 4, [&](const std::vector<std::string_view>& cells, std::size_t line) {
    const double id = number(cells[1], gt_path, line);
    scan_at(number(cells[0], gt_path, line), gt_path, line)
        .people.push_back({static_cast<int>(id), {number(cells[2], gt_path, line), number(cells[3], gt_path, line)}});
  });
  const auto pose_path = dir / "laser_pose.csv";
  if (std::filesystem::exists(pose_path))
    read_csv(pose_path, 4, [&](const std::vector<std::string_view>& cells, std::size_t line) {
      scan_at(number(cells[0], pose_path, line), pose_path, line).sensor =
          Pose2{number(cells[1], pose_path, line), number(cells[2], pose_path, line), number(cells[3], pose_path, line)};
    });
  return log;
}

}  // namespace minder::core::people
