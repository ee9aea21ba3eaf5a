#include <minder/core/detect/factory.hpp>

#include "dnn_detector.hpp"
#include "fused_detector.hpp"
#include "haar_detector.hpp"
#include "hog_detector.hpp"
#include "skin_detector.hpp"

namespace minder::core {

std::unique_ptr<FaceDetector> create_face_detector(const DetectorParams& params) {
  switch (params.method) {
    case DetectorMethod::haar: return std::make_unique<detail::HaarDetector>(params.haar);
    case DetectorMethod::skin: return std::make_unique<detail::SkinDetector>(params.skin);
    case DetectorMethod::dnn: return std::make_unique<detail::DnnDetector>(params.dnn);
    case DetectorMethod::hog: return std::make_unique<detail::HogDetector>(params.hog);
    case DetectorMethod::fused: return std::make_unique<detail::FusedDetector>(params.fused, params.dnn);
  }
  throw std::invalid_argument("unknown detector method");
}

}  // namespace minder::core
