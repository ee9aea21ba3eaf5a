#include <minder/core/track/silence_bridge.hpp>

namespace minder::core::track {
namespace {

// The peak response below which the frame counts as a failure (OpenCV's KCF default is 0.5):
// at 0.5 the filter gives up under a partial occlusion (a hat over the face), and a failed KCF
// never moves again.
constexpr double kMinResponse = 0.2;

// The filter needs its box inside the frame, and a few pixels to correlate.
std::optional<cv::Rect> inside(const cv::Rect2f& box, const cv::Size& size) {
  const cv::Rect r = cv::Rect(box) & cv::Rect(0, 0, size.width, size.height);
  if (r.width < 4 || r.height < 4) return std::nullopt;
  return r;
}

}  // namespace

void SilenceBridge::remember(const cv::Mat& image, const cv::Rect2f& box) {
  box_ = box;
  frame_ = image.size();
  filter_.reset();
}

std::optional<cv::Rect2f> SilenceBridge::follow(const cv::Mat& image) {
  if (!filter_) {
    if (!box_) return std::nullopt;
    const std::optional<cv::Rect> r = inside(*box_, frame_);
    if (!r) return std::nullopt;
    // Grey features only: they work on grey cameras and cost far less than colour names. MOSSE
    // is cheaper still but stops moving for good once its peak drops under an occlusion. The
    // filter takes its first sample on this first silent frame at the detection's box; sampling
    // the detection's own frame instead (so the box would not trail the face) tracked worse
    // through long detector silences.
    GreyKcfParams params;
    params.min_response = kMinResponse;
    filter_.emplace(*r, params);
  }
  const std::optional<cv::Rect> found = filter_->update(image);
  if (!found || found->area() == 0) return std::nullopt;
  // Only the centre is the filter's answer; the size stays the remembered one.
  const cv::Rect2f& box = *box_;
  return cv::Rect2f(static_cast<float>(found->x + found->width / 2.0) - box.width / 2,
                    static_cast<float>(found->y + found->height / 2.0) - box.height / 2, box.width, box.height);
}

void SilenceBridge::forget() {
  box_.reset();
  filter_.reset();
}

}  // namespace minder::core::track
