// synthetic source — a generated scene of moving shapes, so the server runs with no camera and
// no files. Two drawn faces (see drawn_face.hpp: the Haar cascades accept them, so the tracker
// has something to follow) and a few boxes bounce around a gradient. Every frame is a pure function of (seed, seq): the same spec gives the same video.
#include "sources.hpp"

#include <minder/core/source/drawn_face.hpp>

#include <opencv2/imgproc.hpp>

#include <cmath>

namespace minder::core::detail {
namespace {

struct Mover {
  cv::Point2d start;
  cv::Point2d velocity;  // pixels per frame
  cv::Size size;
  cv::Scalar colour;
};

// Position after `n` frames of bouncing inside [0, extent - size]: fold the straight-line path.
double bounce(double start, double v, double n, double span) {
  if (span <= 0) return 0;
  double p = std::fmod(start + v * n, 2 * span);
  if (p < 0) p += 2 * span;
  return p <= span ? p : 2 * span - p;
}

class SyntheticSource final : public FrameSource {
 public:
  explicit SyntheticSource(const SourceSpec& spec) : spec_(spec), fps_(spec.fps.value_or(30.0)) {
    cv::RNG rng(spec.seed);
    const int w = spec.width, h = spec.height;
    const int face = std::max(32, h / 4);
    for (int i = 0; i < 2; ++i)
      faces_.push_back({{rng.uniform(0.0, w * 0.6), rng.uniform(0.0, h * 0.5)},
                        {rng.uniform(1.0, 3.0) * (i ? -1 : 1), rng.uniform(0.5, 2.0)},
                        {face, face * 5 / 4},
                        cv::Scalar(120 + 10 * i, 150, 200 - 10 * i)});
    for (int i = 0; i < 3; ++i)
      boxes_.push_back({{rng.uniform(0.0, w * 0.8), rng.uniform(0.0, h * 0.8)},
                        {rng.uniform(-2.0, 2.0), rng.uniform(-2.0, 2.0)},
                        {rng.uniform(w / 16, w / 6), rng.uniform(h / 16, h / 6)},
                        cv::Scalar(rng.uniform(0, 255), rng.uniform(0, 255), rng.uniform(0, 255))});
  }

  std::optional<Frame> next() override {
    Frame f;
    f.seq = seq_++;
    f.t = fps_ > 0 ? static_cast<double>(f.seq) / fps_ : 0.0;
    f.image = render(static_cast<double>(f.seq));
    return f;
  }

  double fps() const override { return fps_; }
  bool live() const override { return false; }
  std::string description() const override {
    return "synthetic " + std::to_string(spec_.width) + "x" + std::to_string(spec_.height);
  }

 private:
  cv::Point position(const Mover& m, double n) const {
    return {static_cast<int>(bounce(m.start.x, m.velocity.x, n, spec_.width - m.size.width)),
            static_cast<int>(bounce(m.start.y, m.velocity.y, n, spec_.height - m.size.height))};
  }

  cv::Mat render(double n) const {
    cv::Mat img(spec_.height, spec_.width, CV_8UC3);
    for (int y = 0; y < img.rows; ++y)
      img.row(y).setTo(cv::Scalar(90 + 60.0 * y / img.rows, 80, 70 + 40.0 * y / img.rows));
    for (const auto& b : boxes_) cv::rectangle(img, cv::Rect(position(b, n), b.size), b.colour, cv::FILLED);
    for (const auto& fm : faces_) {
      const cv::Point tl = position(fm, n);
      draw_face(img, tl + cv::Point(fm.size.width / 2, fm.size.height / 2), fm.size.width * 4 / 5, fm.colour);
    }
    return img;
  }

  SourceSpec spec_;
  double fps_;
  std::vector<Mover> faces_;
  std::vector<Mover> boxes_;
  std::uint64_t seq_ = 0;
};

}  // namespace

std::unique_ptr<FrameSource> open_synthetic_source(const SourceSpec& spec) {
  return std::make_unique<SyntheticSource>(spec);
}

}  // namespace minder::core::detail
