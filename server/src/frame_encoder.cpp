#include <minder/server/frame_encoder.hpp>

#include <minder/server/stream_messages.hpp>

#include <boost/asio/post.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <vector>

namespace minder::server {

FrameEncoder::FrameEncoder(Executor strand, std::shared_ptr<api::Broadcaster> broadcaster)
    : strand_(std::move(strand)), broadcaster_(std::move(broadcaster)) {}

void FrameEncoder::set_quality(int jpeg_quality, int max_width) {
  quality_ = jpeg_quality;
  max_width_ = max_width;
}

void FrameEncoder::offer(const core::Frame& frame, const core::FrameResult& r,
                         std::chrono::steady_clock::time_point captured) {
  const double demand = broadcaster_->frame_demand_fps();
  if (demand <= 0 || r.t - last_t_ < 1.0 / demand - 1e-6) return;
  // Skipping beats queueing: a queued frame would be stale by the time it is sent.
  if (busy_.exchange(true)) {
    ++skipped_;
    return;
  }
  last_t_ = r.t;
  boost::asio::post(strand_, [this, image = frame.image, r, captured] {
    cv::Mat out = image;
    const int max_w = max_width_.load();
    if (out.cols > max_w) cv::resize(image, out, cv::Size(max_w, image.rows * max_w / image.cols), 0, 0, cv::INTER_AREA);
    std::vector<uchar> jpeg;
    cv::imencode(".jpg", out, jpeg, {cv::IMWRITE_JPEG_QUALITY, quality_.load()});
    broadcaster_->publish_frame(frame_header(r, out.cols, out.rows).dump(), std::string(jpeg.begin(), jpeg.end()), r.seq, r.t,
                                captured);
    ++encoded_;
    busy_ = false;
  });
}

}  // namespace minder::server
