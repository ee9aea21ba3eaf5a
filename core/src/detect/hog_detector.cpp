#include "hog_detector.hpp"

#include <dlib/image_processing/frontal_face_detector.h>
#include <dlib/opencv/cv_image.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace minder::core::detail {

namespace {

// dlib decodes its detector from a compressed string on every get_frontal_face_detector() call,
// which costs 0.15-0.3 s of CPU; a copy of the decoded filters costs nearly nothing. Decoded
// once per process (a magic static: safe when two threads build scanners at once) and only ever
// read, so concurrent copies are safe too. This matters beyond start-up: DetectorPool builds its
// second instance on the first frame that scans two windows at once.
const dlib::frontal_face_detector& decoded_frontal_detector() {
  static const dlib::frontal_face_detector detector = dlib::get_frontal_face_detector();
  return detector;
}

}  // namespace

struct HogScanner::Impl {
  dlib::frontal_face_detector detector = decoded_frontal_detector();
};

HogScanner::HogScanner(int max_levels) : impl_(std::make_unique<Impl>()) {
  if (max_levels < 0) throw std::invalid_argument("HogScanner: max_levels must be >= 0");
  if (max_levels == 0) return;
  // The same five filters over a shallower pyramid: a caller that already knows the face's
  // scale pays for those few levels only.
  dlib::frontal_face_detector::image_scanner_type scanner;
  scanner.copy_configuration(impl_->detector.get_scanner());
  scanner.set_max_pyramid_levels(static_cast<unsigned long>(max_levels));
  std::vector<dlib::frontal_face_detector::feature_vector_type> filters;
  for (unsigned long i = 0; i < impl_->detector.num_detectors(); ++i)
    filters.push_back(impl_->detector.get_w(i));
  impl_->detector = dlib::frontal_face_detector(scanner, impl_->detector.get_overlap_tester(), filters);
}
HogScanner::~HogScanner() = default;

std::vector<Detection> HogScanner::scan(const cv::Mat& grey, int upsample, double min_margin) {
  dlib::array2d<unsigned char> img;
  dlib::assign_image(img, dlib::cv_image<unsigned char>(grey));
  for (int i = 0; i < upsample; ++i) dlib::pyramid_up(img);
  const double scale = std::ldexp(1.0, -upsample);
  std::vector<dlib::rect_detection> found;
  impl_->detector(img, found, min_margin);
  std::vector<Detection> out;
  out.reserve(found.size());
  for (const auto& d : found) {
    const auto& r = d.rect;
    out.push_back({cv::Rect2f(static_cast<float>(r.left() * scale), static_cast<float>(r.top() * scale),
                              static_cast<float>(r.width() * scale), static_cast<float>(r.height() * scale)),
                   static_cast<float>(d.detection_confidence)});
  }
  return out;
}

float margin_to_score(double margin) { return static_cast<float>(1.0 / (1.0 + std::exp(-2.0 * margin))); }

HogDetector::HogDetector(const HogParams& params) : params_(params) {
  if (params.upsample < 0 || params.upsample > 3)
    throw std::invalid_argument("hog.upsample must be in 0..3");
}

std::vector<Detection> HogDetector::detect_roi(const cv::Mat& image, const cv::Rect& roi) {
  auto faces = scanner_.scan(to_grey(image(roi)), params_.upsample, params_.min_score);
  for (auto& f : faces) {
    f.box += cv::Point2f(roi.tl());
    f.score = margin_to_score(f.score);
  }
  return faces;
}

}  // namespace minder::core::detail
