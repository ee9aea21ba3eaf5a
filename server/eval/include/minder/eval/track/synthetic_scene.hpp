// Synthetic multi-face sequences with exact ground truth for the tracking evaluation (Fahn &
// Wang, section 6.3's types): A = one face, B = several faces moving without overlap (separate
// lanes), C = several faces crossing and occluding each other (shared lanes, fixed depth order).
// Faces are real photo crops pasted with a feathered elliptical mask on a smooth random
// background (other annotated faces of the same photo, i.e. sharing its image buffer, are cut
// out of the crop's context, so every face in a frame has its ground truth), moving at constant velocity and bouncing off the borders. A face counts as hidden
// on a frame when less than half of its box is free of the faces in front of it.
// Deterministic for a given seed; render() is const and thread-safe.
#pragma once

#include <minder/eval/track/metrics.hpp>

#include <opencv2/core.hpp>

#include <cstdint>
#include <vector>

namespace minder::core::track {

struct FacePhoto {
  cv::Mat image;    // BGR
  cv::Rect2f face;  // the face's box in `image`
};

enum class SceneType { A, B, C };

struct SceneParams {
  SceneType type = SceneType::A;
  int frames = 300;
  std::uint64_t seed = 1;
  double fps = 30.0;
  int faces = 3;               // for B and C (A always has one)
  float face_width = 56.f;     // of the pasted face box, pixels
  float margin = 0.35f;        // context pasted around the face box, in face widths, each side
  float min_speed = 1.5f;      // pixels per frame
  float max_speed = 3.0f;
};

struct SceneFrame {
  cv::Mat image;
  double t = 0.0;
  std::vector<GroundTruthFace> faces;
};

class SyntheticScene {
 public:
  // Throws std::invalid_argument when `photos` is empty or a face box lies outside its photo.
  SyntheticScene(const std::vector<FacePhoto>& photos, const SceneParams& params);
  [[nodiscard]] SceneFrame render(int k) const;
  [[nodiscard]] cv::Size size() const { return size_; }
  // Per face (GroundTruthFace::id = index), the index in `photos` it was cut from.
  [[nodiscard]] std::vector<std::size_t> photo_indices() const;

 private:
  struct Actor {
    cv::Mat sprite;       // BGR
    cv::Mat alpha;        // CV_32F in [0, 1]
    cv::Rect2f face;      // face box inside the sprite
    cv::Point2f start;    // sprite top-left at frame 0
    cv::Point2f velocity; // pixels per frame
    cv::Rect2f bounds;    // where the sprite's top-left may go (bouncing inside)
    std::size_t photo = 0;  // index in the photos it was cut from
  };
  [[nodiscard]] cv::Point2f position(const Actor& a, int k) const;

  SceneParams params_;
  cv::Size size_;
  cv::Mat background_;  // CV_32FC3
  std::vector<Actor> actors_;  // back to front
};

}  // namespace minder::core::track
