#include <minder/core/detect/grouping.hpp>

#include <opencv2/objdetect.hpp>

#include <algorithm>
#include <cmath>

namespace minder::core {

float iou(const cv::Rect2f& a, const cv::Rect2f& b) {
  const float inter = (a & b).area();
  const float uni = a.area() + b.area() - inter;
  return uni > 0.f ? inter / uni : 0.f;
}

namespace {

struct Cluster {
  double cx = 0, cy = 0, w = 0, h = 0;  // running sums of centre and size
  int n = 0;
  [[nodiscard]] cv::Point2d centre() const { return {cx / n, cy / n}; }
  [[nodiscard]] cv::Rect2f box() const {
    const double mw = w / n, mh = h / n;
    return {static_cast<float>(cx / n - mw / 2), static_cast<float>(cy / n - mh / 2),
            static_cast<float>(mw), static_cast<float>(mh)};
  }
  void add(const Cluster& o) { cx += o.cx; cy += o.cy; w += o.w; h += o.h; n += o.n; }
};

Cluster from_hit(const cv::Rect& r) {
  return {r.x + r.width / 2.0, r.y + r.height / 2.0, static_cast<double>(r.width),
          static_cast<double>(r.height), 1};
}

bool centre_inside(const Cluster& a, const Cluster& b) {
  const cv::Point2d c = a.centre();
  return b.box().contains(cv::Point2f(static_cast<float>(c.x), static_cast<float>(c.y)));
}

}  // namespace

std::vector<Detection> cluster_hits(const std::vector<cv::Rect>& hits, double distance,
                                    int min_hits) {
  // Larger hits first: a cluster's threshold is then set by its biggest, most reliable scale.
  std::vector<cv::Rect> sorted = hits;
  std::sort(sorted.begin(), sorted.end(),
            [](const cv::Rect& a, const cv::Rect& b) { return a.width > b.width; });
  std::vector<Cluster> clusters;
  for (const cv::Rect& r : sorted) {
    const Cluster hit = from_hit(r);
    auto it = std::find_if(clusters.begin(), clusters.end(), [&](const Cluster& c) {
      const double limit = distance * std::min(c.w / c.n, hit.w);
      const cv::Point2d d = c.centre() - hit.centre();
      return std::hypot(d.x, d.y) < limit;
    });
    if (it == clusters.end()) clusters.push_back(hit);
    else it->add(hit);
  }
  std::erase_if(clusters, [&](const Cluster& c) { return c.n < std::max(1, min_hits); });
  // Overlapping survivors describe one face seen at two scales: average them.
  std::sort(clusters.begin(), clusters.end(),
            [](const Cluster& a, const Cluster& b) { return a.n > b.n; });
  std::vector<Cluster> merged;
  for (const Cluster& c : clusters) {
    auto it = std::find_if(merged.begin(), merged.end(), [&](const Cluster& m) {
      return centre_inside(c, m) || centre_inside(m, c);
    });
    if (it == merged.end()) merged.push_back(c);
    else it->add(c);
  }
  std::vector<Detection> out;
  out.reserve(merged.size());
  const double k = std::max(1, min_hits);
  for (const Cluster& c : merged) out.push_back({c.box(), static_cast<float>(c.n / (c.n + k))});
  return out;
}

std::vector<Detection> group_similar(const std::vector<cv::Rect>& hits, double eps) {
  // cv::partition takes &hits[0] before looking at the size: undefined on an empty vector.
  if (hits.empty()) return {};
  std::vector<int> labels;
  const int n = cv::partition(hits, labels, cv::SimilarRects(eps));
  std::vector<Cluster> groups(static_cast<std::size_t>(n));
  for (std::size_t i = 0; i < hits.size(); ++i) groups[static_cast<std::size_t>(labels[i])].add(from_hit(hits[i]));
  std::stable_sort(groups.begin(), groups.end(), [](const Cluster& a, const Cluster& b) { return a.n > b.n; });
  std::vector<Detection> out;
  out.reserve(groups.size());
  for (const Cluster& g : groups) out.push_back({g.box(), static_cast<float>(g.n / (g.n + 1.0))});
  return out;
}

std::vector<Detection> suppress_overlaps(std::vector<Detection> detections, float max_iou) {
  std::stable_sort(detections.begin(), detections.end(),
                   [](const Detection& a, const Detection& b) { return a.score > b.score; });
  std::vector<Detection> kept;
  for (const Detection& d : detections) {
    const bool overlaps = std::any_of(kept.begin(), kept.end(), [&](const Detection& k) {
      return iou(k.box, d.box) > max_iou;
    });
    if (!overlaps) kept.push_back(d);
  }
  return kept;
}

}  // namespace minder::core
