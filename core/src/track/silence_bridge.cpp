#include <minder/core/track/silence_bridge.hpp>

#include <opencv2/imgproc.hpp>

namespace minder::core::track {
namespace {

// KCF's peak response below which the frame counts as a failure (KCF's own default is 0.5).
constexpr float kMinResponse = 0.2f;

// KCF refuses boxes that leave the image, and needs a few pixels to correlate.
std::optional<cv::Rect> inside(const cv::Rect2f& box, const cv::Size& size) {
  const cv::Rect r = cv::Rect(box) & cv::Rect(0, 0, size.width, size.height);
  if (r.width < 4 || r.height < 4) return std::nullopt;
  return r;
}

// KCF's feature extraction expects three channels (a one-channel frame throws in OpenCV 4.6):
// a grey frame is given to it as three equal channels.
cv::Mat three_channel(const cv::Mat& image) {
  if (image.channels() == 3) return image;
  cv::Mat out;
  cv::cvtColor(image, out, image.channels() == 4 ? cv::COLOR_BGRA2BGR : cv::COLOR_GRAY2BGR);
  return out;
}

}  // namespace

void SilenceBridge::remember(const cv::Mat& image, const cv::Rect2f& box) {
  // A copy: the caller's frame buffer is reused by the source.
  three_channel(image).copyTo(frame_);
  box_ = box;
  filter_.reset();
}

std::optional<cv::Rect2f> SilenceBridge::follow(const cv::Mat& image) {
  const cv::Mat frame = three_channel(image);
  if (!filter_) {
    if (frame_.empty()) return std::nullopt;
    const std::optional<cv::Rect> r = inside(box_, frame_.size());
    if (!r) return std::nullopt;
    // KCF on grey features only (compressed to one channel: the shared sequences are grey, and
    // OpenCV 4.6's uncompressed grey-only mode throws): 1.8 ms per update against 5.2 ms with
    // colour names. MOSSE (0.35 ms) stops moving for good once its peak drops under an
    // occlusion (lost on FaceOcc2 from frame 317 on). The response threshold is lowered from
    // KCF's 0.5, which gives up under FaceOcc2's hat and never moves again (README, Tracking).
    cv::TrackerKCF::Params params;
    params.desc_pca = cv::TrackerKCF::GRAY;
    params.desc_npca = cv::TrackerKCF::GRAY;
    params.compressed_size = 1;
    params.detect_thresh = kMinResponse;
    filter_ = cv::TrackerKCF::create(params);
    // Set up on the detection's frame; OpenCV's KCF takes its first sample on its first update
    // (the first silent frame, at the detection's box) and searches from the second on. Spending
    // that update on the detection's frame instead (so the box would not trail the face)
    // measured worse on FaceOcc2 (0.83-0.89 success against 0.97; README, Tracking).
    filter_->init(frame_, *r);
    frame_.release();
  }
  cv::Rect found;
  // The filter reports a lost face (peak response below kMinResponse) as false.
  if (!filter_->update(frame, found) || found.area() == 0) return std::nullopt;
  // Only the centre is the filter's answer; the size stays the remembered one.
  return cv::Rect2f(static_cast<float>(found.x + found.width / 2.0) - box_.width / 2,
                    static_cast<float>(found.y + found.height / 2.0) - box_.height / 2, box_.width, box_.height);
}

void SilenceBridge::forget() {
  frame_.release();
  filter_.reset();
}

}  // namespace minder::core::track
