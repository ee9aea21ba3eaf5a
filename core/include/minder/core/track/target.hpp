// One target's own tracker between detections: the seam behind which the particle filter (Fahn
// & Wang) and CAMSHIFT (the multimodal paper) sit. The multi-face tracker owns one per track and
// does the bookkeeping (ids, states, association); a TargetTracker only follows one face.
// Not thread-safe: one instance per track, used from the perception strand.
#pragma once

#include <opencv2/core.hpp>

#include <optional>
#include <vector>

namespace minder::core::track {

struct TargetEstimate {
  cv::Rect2f box;
  double appearance = 0.0;  // similarity of the estimate to the face model, in [0, 1]
  bool visible = false;     // the appearance is good enough to count the face as seen
};

struct Particle {
  cv::Rect2f box;
  double weight = 0.0;
};

// What a target tracker currently holds, for inspection and tests. `particles` is empty for
// trackers that have none (CAMSHIFT).
struct TargetSnapshot {
  cv::Rect2f box;
  cv::Point2f velocity;        // pixels per second
  double appearance = 0.0;
  int passes = 0;              // filtering passes run on the last frame
  bool occlusion_mode = false;
  std::vector<Particle> particles;
};

class TargetTracker {
 public:
  virtual ~TargetTracker() = default;
  // Start over on `box` (a detection or a seed) at time `t`: the face model is learnt afresh.
  virtual void reset(const cv::Mat& image, const cv::Rect2f& box, double t) = 0;
  // Follow the face into `image` at time `t`. `occlusion` = another face is near (Fahn &
  // Wang, 5.2). nullopt = this tracker gave the face up and hands it back to detection.
  virtual std::optional<TargetEstimate> step(const cv::Mat& image, double t, bool occlusion) = 0;
  // A detection associated with this target on the current frame: pull the state onto it and
  // adapt the face model.
  virtual void correct(const cv::Mat& image, const cv::Rect2f& box, double t) = 0;
  // Similarity in [0, 1] of the face model to the image inside `box` (for association).
  [[nodiscard]] virtual double appearance_at(const cv::Mat& image, const cv::Rect2f& box) const = 0;
  [[nodiscard]] virtual TargetSnapshot snapshot() const = 0;
  // Whether a correlation filter may carry the target through detector silence (trackers without
  // one ignore it). The multi-face tracker withholds it from a track that only the detector's
  // unconfirmed candidates have seen: a filter would hold such a track on whatever texture it
  // started on.
  virtual void allow_bridge(bool /*allowed*/) {}
};

}  // namespace minder::core::track
