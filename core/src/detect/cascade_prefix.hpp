// The first stages of an OpenCV cascade as a cascade of its own: a cheaper, more permissive
// filter that accepts every window the whole cascade accepts (a window passes the whole cascade
// only by passing each of its stages in turn). Pure loading functions, thread-safe.
#pragma once

#include <opencv2/objdetect.hpp>

#include <string>

namespace minder::core::detail {

// Stages in the (new-format, OpenCV 2.4+ `opencv_traincascade`) cascade XML at `path`.
// Throws std::invalid_argument when the file is not such a cascade.
[[nodiscard]] int cascade_stage_count(const std::string& path);

// The cascade at `path` cut to its first `stages` stages (1..cascade_stage_count(path)).
// Throws std::invalid_argument when the file is not a new-format cascade or `stages` is out of range.
[[nodiscard]] cv::CascadeClassifier load_cascade_prefix(const std::string& path, int stages);

}  // namespace minder::core::detail
