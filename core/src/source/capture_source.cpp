// camera: and video: sources over cv::VideoCapture.
#include "sources.hpp"

#include <opencv2/videoio.hpp>

#include <chrono>
#include <stdexcept>

namespace minder::core::detail {
namespace {

class CaptureSource final : public FrameSource {
 public:
  explicit CaptureSource(const SourceSpec& spec) : spec_(spec) {
    open_capture();
    const double native = cap_.get(cv::CAP_PROP_FPS);
    fps_ = spec.fps.value_or(native > 0 && native < 1000 ? native : 30.0);
    start_ = std::chrono::steady_clock::now();
  }

  std::optional<Frame> next() override {
    cv::Mat image;
    if (!cap_.read(image) || image.empty()) {
      if (!spec_.loop || live()) return std::nullopt;
      // A looping file restarts from its first frame; timestamps keep increasing.
      cap_.set(cv::CAP_PROP_POS_FRAMES, 0);
      if (!cap_.read(image) || image.empty()) return std::nullopt;
    }
    Frame f;
    f.seq = seq_++;
    // A camera is stamped on arrival; a file on its own timeline, so replays are reproducible.
    f.t = live() ? std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count()
                 : (fps_ > 0 ? static_cast<double>(f.seq) / fps_ : 0.0);
    f.image = std::move(image);
    return f;
  }

  double fps() const override { return live() ? fps_ : spec_.fps.value_or(fps_); }
  bool live() const override { return spec_.kind == SourceSpec::Kind::camera; }
  std::string description() const override {
    return (live() ? "camera:" : "video:") + spec_.target;
  }

 private:
  void open_capture() {
    bool ok = false;
    if (live()) {
      const bool numeric = spec_.target.find_first_not_of("0123456789") == std::string::npos;
      ok = numeric ? cap_.open(std::stoi(spec_.target), cv::CAP_V4L2) : cap_.open(spec_.target, cv::CAP_V4L2);
    } else {
      ok = cap_.open(spec_.target, cv::CAP_FFMPEG) || cap_.open(spec_.target);
    }
    if (!ok || !cap_.isOpened())
      throw std::runtime_error("cannot open " + description());
  }

  SourceSpec spec_;
  cv::VideoCapture cap_;
  double fps_ = 30.0;
  std::uint64_t seq_ = 0;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace

std::unique_ptr<FrameSource> open_capture_source(const SourceSpec& spec) {
  return std::make_unique<CaptureSource>(spec);
}

}  // namespace minder::core::detail
