// Folder-per-subject face datasets for the recognition subcommands: DIR/<subject>/<image>
// (pgm, png, jpg), every image normalised for recognition. Without a detector each image is
// taken as a face crop; with one, the largest face it finds (images without a face are
// counted and skipped), and with a landmark fitter too, that face aligned by its eye centres
// (normalize_face's eye alignment; a failed fit falls back to the box). Subjects and images in
// name order. Shared by the commands that train recognisers (recognition, retrain, pipeline's
// gallery). Not thread-safe (the detector).
#pragma once

#include <minder/core/attention/landmark_detector.hpp>
#include <minder/core/face_detector.hpp>
#include <minder/core/recognize/normalize.hpp>

#include <opencv2/core.hpp>

#include <cstddef>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

namespace minder::eval {

struct Subject {
  std::string name;
  std::vector<cv::Mat> faces;  // normalised crops
};

// Throws UsageError when `dir` is not a directory. At most `max_per_subject` images are read
// per subject (the first in name order).
[[nodiscard]] std::vector<Subject> load_dataset(
    const std::filesystem::path& dir, const core::recognize::NormalizeParams& np, core::FaceDetector* detector,
    std::size_t& undetected, core::attention::LandmarkDetector* landmarks = nullptr,
    std::size_t max_per_subject = std::numeric_limits<std::size_t>::max());

// Every image directly in `dir` (each a different person: strangers, a background cohort),
// normalised the same way. Throws UsageError when `dir` is not a directory.
[[nodiscard]] std::vector<cv::Mat> load_faces(const std::filesystem::path& dir, const core::recognize::NormalizeParams& np,
                                              core::FaceDetector* detector, std::size_t& undetected,
                                              core::attention::LandmarkDetector* landmarks = nullptr);

}  // namespace minder::eval
