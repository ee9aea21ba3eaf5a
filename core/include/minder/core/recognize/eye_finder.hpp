// Eye centres for the normalisation's alignment (normalize.hpp), from 68-point landmarks.
//
// find_eyes() fits the landmarks in the face box and returns the two eye centres, or nothing
// when the fit fails or is implausible (an eye outside the box, eyes closer than a fifth of the
// box width, or tilted by more than 45°): the caller then normalises from the box alone.
// Thread-safe when the detector's concurrent_fit() is true (create_shared_landmark_detector()).
#pragma once

#include <minder/core/attention/landmark_detector.hpp>
#include <minder/core/recognize/normalize.hpp>

#include <opencv2/core.hpp>

#include <optional>

namespace minder::core::recognize {

// `image` is BGR or grey; `box` the face as the detector or tracker gives it (the landmark
// detector adapts it to its model itself).
[[nodiscard]] std::optional<EyeCentres> find_eyes(const cv::Mat& image, const cv::Rect2f& box,
                                                  attention::LandmarkDetector& landmarks);

// The eyes as fractions of `box` (x from its left, y from its top) and back: a track's eyes move
// with its box between two landmark fits.
[[nodiscard]] EyeCentres eyes_in_box(const EyeCentres& eyes, const cv::Rect2f& box);
[[nodiscard]] EyeCentres eyes_from_box(const EyeCentres& fractions, const cv::Rect2f& box);

}  // namespace minder::core::recognize
