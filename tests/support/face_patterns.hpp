// Synthetic "faces" for recognition tests: a smooth random pattern per identity (seeded), and
// noisy copies of it as that person's samples and probes.
#pragma once

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <cstdint>

namespace minder::test {

inline const cv::Size kPatternFace{46, 56};

inline cv::Mat face_pattern(int seed) {
  cv::theRNG().state = static_cast<std::uint64_t>(seed);
  cv::Mat small(7, 6, CV_8U), face;
  cv::randu(small, 0, 256);
  cv::resize(small, face, kPatternFace, 0, 0, cv::INTER_CUBIC);
  return face;
}

inline cv::Mat noisy_copy(const cv::Mat& face, int seed) {
  cv::theRNG().state = static_cast<std::uint64_t>(seed) + 1000;
  cv::Mat n(face.size(), CV_16S), f16, out;
  cv::randn(n, 0, 6);
  face.convertTo(f16, CV_16S);
  cv::Mat(f16 + n).convertTo(out, CV_8U);
  return out;
}

}  // namespace minder::test
