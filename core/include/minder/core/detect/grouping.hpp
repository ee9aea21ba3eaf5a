// Turning raw detector hits into faces. Pure functions: thread-safe, no state.
#pragma once

#include <minder/core/types.hpp>

#include <vector>

namespace minder::core {

// Intersection over union of two boxes; 0 when either is empty.
[[nodiscard]] float iou(const cv::Rect2f& a, const cv::Rect2f& b);

// Fahn & Wang's grouping of raw cascade hits (every window the cascade accepted, at every scale).
// A hit joins the first cluster whose mean centre lies closer than `distance` x the smaller of
// the two widths (the threshold grows with scale, like the scan's s x delta shift); each cluster
// with at least `min_hits` members becomes the average of its hits; clusters whose boxes then
// overlap (one centre inside the other box) are averaged into one, weighted by their hit counts.
// Score = hits / (hits + min_hits), in (0, 1). Output order: most hits first.
[[nodiscard]] std::vector<Detection> cluster_hits(const std::vector<cv::Rect>& hits,
                                                  double distance, int min_hits);

// OpenCV's grouping of raw hits (cv::partition with cv::SimilarRects(eps): two hits join when
// every side differs by less than eps x the mean size) that keeps every group, a lone hit too:
// for proposals that a verifier will check. Each group becomes the mean of its hits; score =
// hits / (hits + 1). Unlike cluster_hits, groups are never merged across scales, so two faces
// side by side stay two proposals. Output order: most hits first.
[[nodiscard]] std::vector<Detection> group_similar(const std::vector<cv::Rect>& hits, double eps);

// Greedy non-maximum suppression: keeps the best-scored box of every group overlapping with
// IoU > `max_iou`. Output sorted by descending score.
[[nodiscard]] std::vector<Detection> suppress_overlaps(std::vector<Detection> detections,
                                                       float max_iou);

}  // namespace minder::core
