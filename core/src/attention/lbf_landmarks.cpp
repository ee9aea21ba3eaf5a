// OpenCV's FacemarkLBF. Debian's OpenCV 4.6 writes all-zero points when fit() is given
// std::vector<std::vector<cv::Point2f>>, so the output is a std::vector<cv::Mat>.
#include "landmark_detectors.hpp"

#include <opencv2/face/facemark.hpp>
#include <opencv2/face/facemarkLBF.hpp>

#include <filesystem>
#include <stdexcept>

namespace minder::core::attention {
namespace {

class LbfLandmarkDetector final : public LandmarkDetector {
 public:
  explicit LbfLandmarkDetector(const LandmarkParams& params) : params_(params) {
    if (params.lbf_model.empty() || !std::filesystem::exists(params.lbf_model))
      throw std::runtime_error("FacemarkLBF model '" + params.lbf_model + "' not found");
    facemark_ = cv::face::FacemarkLBF::create();
    facemark_->loadModel(params.lbf_model);
  }

  std::string_view name() const override { return "lbf"; }

  std::optional<Landmarks> fit(const cv::Mat& grey, const cv::Rect2f& box) override {
    CV_Assert(grey.type() == CV_8UC1);
    const cv::Rect2f b = adapt_face_box(box, params_);
    const std::vector<cv::Rect> faces{cv::Rect(b)};
    std::vector<cv::Mat> shapes;
    if (!facemark_->fit(grey, faces, shapes) || shapes.empty()) return std::nullopt;
    const cv::Mat pts = shapes.front().reshape(2, static_cast<int>(shapes.front().total()));
    if (pts.rows != kLandmarkCount) return std::nullopt;
    Landmarks out;
    for (int i = 0; i < kLandmarkCount; ++i) out[static_cast<std::size_t>(i)] = pts.at<cv::Point2f>(i);
    return out;
  }

 private:
  LandmarkParams params_;
  cv::Ptr<cv::face::FacemarkLBF> facemark_;
};

}  // namespace

std::unique_ptr<LandmarkDetector> make_lbf_landmarks(const LandmarkParams& params) {
  return std::make_unique<LbfLandmarkDetector>(params);
}

}  // namespace minder::core::attention
