// Deterministic benchmark inputs: frames with drawn faces (core/source/drawn_face.hpp, which
// the Haar cascades accept) on a textured background, and the boxes where the faces are. No
// data files, so the benchmarks run anywhere. Pure; thread-safe.
// Every benchmark runs on one thread: kOneThread turns OpenCV's pool off before main().
#pragma once

#include <minder/core/source/drawn_face.hpp>
#include <minder/core/types.hpp>

#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>

#include <vector>

namespace minder::bench {

inline const bool kOneThread = (cv::setNumThreads(1), true);

struct Scene {
  cv::Mat image;                   // BGR
  std::vector<cv::Rect2f> faces;   // drawn faces' boxes
};

// `faces` faces about a fifth of the height wide, on a grid, in a `width` x 3/4 `width` frame;
// `shift` moves every face right by that many pixels (consecutive frames of a slow pan).
inline Scene make_scene(int width, int faces, int shift = 0) {
  const int height = width * 3 / 4;
  Scene s;
  s.image.create(height, width, CV_8UC3);
  cv::RNG rng(42);
  rng.fill(s.image, cv::RNG::UNIFORM, 60, 110);
  cv::GaussianBlur(s.image, s.image, {0, 0}, 3.0);
  const int cols = faces <= 1 ? 1 : faces <= 4 ? 2 : 4;
  const int rows = (faces + cols - 1) / cols;
  const int size = std::min(width / (cols + 1), height / (rows + 1)) * 4 / 5;
  for (int i = 0; i < faces; ++i) {
    const cv::Point c(width * (i % cols + 1) / (cols + 1) + shift, height * (i / cols + 1) / (rows + 1));
    core::draw_face(s.image, c, size);
    s.faces.push_back(cv::Rect2f(static_cast<float>(c.x - size / 2), static_cast<float>(c.y - size / 2),
                                 static_cast<float>(size), static_cast<float>(size)));
  }
  return s;
}

}  // namespace minder::bench
