// Builds the face detector that DetectorParams::method selects.
#pragma once

#include <minder/core/detect/params.hpp>
#include <minder/core/face_detector.hpp>

#include <memory>

namespace minder::core {

// Throws std::invalid_argument naming the problem when a parameter is out of range or a model
// file (cascade, SSD graph) is missing or unreadable. The detector is not thread-safe.
[[nodiscard]] std::unique_ptr<FaceDetector> create_face_detector(const DetectorParams& params);

}  // namespace minder::core
