// Folder-per-subject face datasets (ORL `sN/K.pgm`, Yale B `yaleBNN/*.png`, ...), shared by the
// evaluation commands that train recognisers (recognition, pipeline's gallery).
//
// Subjects are the sub-folders of a directory in name order, their images (pgm, png, jpg) in
// name order. Each image is a face crop already, or with a detector the largest face found in it
// (images without one are counted in `undetected` and skipped). Every face is normalised with
// the given NormalizeParams. Unreadable files are skipped with a line on stderr; a path that is
// not a directory throws UsageError.
#pragma once

#include "command.hpp"

#include <minder/core/face_detector.hpp>
#include <minder/core/recognize/normalize.hpp>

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

// At most `max_per_subject` images are read per subject (the first in name order).
[[nodiscard]] std::vector<Subject> load_dataset(
    const std::filesystem::path& dir, const core::recognize::NormalizeParams& np, core::FaceDetector* detector,
    std::size_t& undetected, std::size_t max_per_subject = std::numeric_limits<std::size_t>::max());

}  // namespace minder::eval
