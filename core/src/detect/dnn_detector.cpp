#include "dnn_detector.hpp"

#include <filesystem>
#include <stdexcept>

namespace minder::core::detail {

namespace {

std::string config_path(const DnnParams& p) {
  if (!p.config.empty()) return p.config;
  return std::filesystem::path(p.model).replace_extension(".pbtxt").string();
}

// The graph's companion text file is named after the float model (opencv_face_detector.pbtxt
// next to opencv_face_detector_uint8.pb): try that spelling too before giving up.
std::string find_config(const DnnParams& p) {
  std::string path = config_path(p);
  if (p.config.empty() && !std::filesystem::is_regular_file(path)) {
    std::string stem = std::filesystem::path(p.model).stem().string();
    if (const auto cut = stem.rfind("_uint8"); cut != std::string::npos) stem.erase(cut);
    path = (std::filesystem::path(p.model).parent_path() / (stem + ".pbtxt")).string();
  }
  return path;
}

}  // namespace

DnnDetector::DnnDetector(const DnnParams& params) : params_(params) {
  if (params.model.empty()) throw std::invalid_argument("detector.dnn_model is not set");
  if (!std::filesystem::is_regular_file(params.model))
    throw std::invalid_argument("dnn model file not found: " + params.model);
  const std::string config = find_config(params);
  if (!std::filesystem::is_regular_file(config))
    throw std::invalid_argument("dnn config (.pbtxt) not found: " + config);
  if (params.input_size < 32) throw std::invalid_argument("dnn.input_size must be >= 32");
  try {
    net_ = cv::dnn::readNetFromTensorflow(params.model, config);
  } catch (const cv::Exception& e) {
    throw std::invalid_argument("cannot load dnn model " + params.model + ": " + e.what());
  }
  if (net_.empty()) throw std::invalid_argument("cannot load dnn model " + params.model);
}

std::vector<Detection> DnnDetector::detect_roi(const cv::Mat& image, const cv::Rect& roi) {
  const cv::Mat bgr = to_bgr(image(roi));
  const cv::Size input(params_.input_size, params_.input_size);
  net_.setInput(cv::dnn::blobFromImage(bgr, 1.0, input, cv::Scalar(104, 177, 123), false, false));
  const cv::Mat out = net_.forward();  // [1, 1, N, 7]: image, class, confidence, x0, y0, x1, y1
  const cv::Mat rows(out.size[2], out.size[3], CV_32F, const_cast<float*>(out.ptr<float>()));
  std::vector<Detection> faces;
  const cv::Rect2f bounds(0, 0, static_cast<float>(roi.width), static_cast<float>(roi.height));
  for (int i = 0; i < rows.rows; ++i) {
    const float confidence = rows.at<float>(i, 2);
    if (confidence < params_.min_confidence) continue;
    const float x0 = rows.at<float>(i, 3) * roi.width, y0 = rows.at<float>(i, 4) * roi.height;
    const float x1 = rows.at<float>(i, 5) * roi.width, y1 = rows.at<float>(i, 6) * roi.height;
    const cv::Rect2f box = cv::Rect2f(x0, y0, x1 - x0, y1 - y0) & bounds;
    if (box.area() <= 0.f) continue;
    faces.push_back({box + cv::Point2f(roi.tl()), confidence});
  }
  return faces;
}

}  // namespace minder::core::detail
