// Constructors of the landmark implementations, for the factory only.
#pragma once

#include <minder/core/attention/landmark_detector.hpp>

namespace minder::core::attention {

std::unique_ptr<LandmarkDetector> make_dlib_landmarks(const LandmarkParams& params);
std::unique_ptr<LandmarkDetector> make_lbf_landmarks(const LandmarkParams& params);

}  // namespace minder::core::attention
