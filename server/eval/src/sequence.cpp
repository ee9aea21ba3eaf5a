#include <minder/eval/sequence.hpp>

#include <cstdio>
#include <fstream>
#include <sstream>

namespace minder::eval {

std::vector<std::optional<cv::Rect2f>> read_gt(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw UsageError("--gt: cannot read " + path);
  std::vector<std::optional<cv::Rect2f>> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line == "\r") continue;
    for (auto& c : line)
      if (c == ',' || c == '\t') c = ' ';
    std::istringstream ls(line);
    float x = 0, y = 0, w = 0, h = 0;
    if (!(ls >> x >> y >> w >> h)) throw UsageError("--gt: bad line " + std::to_string(out.size() + 1) + ": " + line);
    out.push_back(w > 0 && h > 0 ? std::optional<cv::Rect2f>(cv::Rect2f(x, y, w, h)) : std::nullopt);
  }
  return out;
}

std::string frame_path(const std::string& pattern, long long k) {
  char buf[4096];
  const int n = std::snprintf(buf, sizeof buf, pattern.c_str(), static_cast<int>(k));
  if (n <= 0 || n >= static_cast<int>(sizeof buf)) throw UsageError("--frames: bad pattern " + pattern);
  return buf;
}

std::optional<cv::Rect2f> gt_at(const std::vector<std::optional<cv::Rect2f>>& gt, long long gt_first, long long k) {
  const long long line = k - gt_first;
  return line >= 0 && line < static_cast<long long>(gt.size()) ? gt[static_cast<std::size_t>(line)] : std::nullopt;
}

}  // namespace minder::eval
