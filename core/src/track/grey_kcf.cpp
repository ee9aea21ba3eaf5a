#include <minder/core/track/grey_kcf.hpp>

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <stdexcept>

namespace minder::core::track {
namespace {

// out = a / b, elementwise over complex spectra (CV_32FC2).
void divide_spectra(const cv::Mat& a, const cv::Mat& b, cv::Mat& out) {
  out.create(a.size(), a.type());
  for (int r = 0; r < a.rows; ++r) {
    const auto* pa = a.ptr<cv::Vec2f>(r);
    const auto* pb = b.ptr<cv::Vec2f>(r);
    auto* po = out.ptr<cv::Vec2f>(r);
    for (int c = 0; c < a.cols; ++c) {
      const float inv = 1.f / (pb[c][0] * pb[c][0] + pb[c][1] * pb[c][1]);
      po[c] = {(pa[c][0] * pb[c][0] + pa[c][1] * pb[c][1]) * inv, (pa[c][1] * pb[c][0] - pa[c][0] * pb[c][1]) * inv};
    }
  }
}

void blend(cv::Mat& into, const cv::Mat& with, double rate) {
  cv::addWeighted(into, 1.0 - rate, with, rate, 0.0, into);
}

// The size nearest to n that OpenCV's DFT factors well (2, 3, 5); the larger one on a tie.
int nearest_fast_size(int n) {
  const int up = cv::getOptimalDFTSize(n);
  int down = n;
  while (down > 1 && cv::getOptimalDFTSize(down) != down) --down;
  return n - down < up - n ? down : up;
}

}  // namespace

GreyKcf::GreyKcf(const cv::Rect& box, const GreyKcfParams& params) : p_(params) {
  if (box.width < 2 || box.height < 2) throw std::invalid_argument("GreyKcf: the box is smaller than 2x2");
  // The label's bandwidth is taken from the box in frame pixels before any halving, as
  // OpenCV's KCF does (so a halved window gets a label twice as wide in its own pixels).
  const double output_sigma = std::sqrt(static_cast<double>(box.area())) * p_.output_sigma_factor;
  label_coeff_ = -0.5 / (output_sigma * output_sigma);
  cv::Rect2d roi(box);
  if (roi.area() > p_.max_patch_area) {
    factor_ = 2;
    roi = {roi.x / 2, roi.y / 2, roi.width / 2, roi.height / 2};
  }
  // The window is twice the box, rounded to the nearest size the DFT factors well (2, 3, 5): on
  // a size with a large prime factor (a 91 x 104 window: 7 x 13, 8 x 13) OpenCV's DFT takes its
  // generic path, which costs more than the rest of a frame's tracking. Nearest rather than next
  // larger (or the exact 2x): it tracked best through long detector silences.
  const cv::Size size(nearest_fast_size(cvRound(roi.width * 2)), nearest_fast_size(cvRound(roi.height * 2)));
  roi_ = {roi.x + roi.width / 2 - size.width / 2.0, roi.y + roi.height / 2 - size.height / 2.0,
          static_cast<double>(size.width), static_cast<double>(size.height)};
  box_size_ = box.size();
  // The Hann window as OpenCV's KCF builds it (cv::createHanningWindow takes its square root).
  hann_.create(size, CV_32F);
  for (int i = 0; i < size.height; ++i)
    for (int j = 0; j < size.width; ++j)
      hann_.at<float>(i, j) = static_cast<float>(0.25 * (1.0 - std::cos(2.0 * CV_PI * i / (size.height - 1))) *
                                                 (1.0 - std::cos(2.0 * CV_PI * j / (size.width - 1))));
  cv::Mat y(size, CV_32F);
  for (int i = 0; i < size.height; ++i)
    for (int j = 0; j < size.width; ++j) {
      const double di = i - roi_.height / 2 + 1;
      const double dj = j - roi_.width / 2 + 1;
      y.at<float>(i, j) = static_cast<float>(std::exp(label_coeff_ * (di * di + dj * dj)));
    }
  cv::dft(y, yf_, cv::DFT_COMPLEX_OUTPUT);
}

bool GreyKcf::sample(const cv::Mat& image, cv::Mat& features) {
  const cv::Rect window(cvRound(roi_.x), cvRound(roi_.y), hann_.cols, hann_.rows);
  const cv::Rect inner = window & cv::Rect(0, 0, image.cols / factor_, image.rows / factor_);
  if (inner.empty()) return false;
  // Only the window is cut and converted: the frame itself is never copied. The members own
  // their buffers (reused from frame to frame); the crop is a local header, as a member would
  // hold on to the caller's frame.
  const cv::Mat crop =
      image(cv::Rect(inner.x * factor_, inner.y * factor_, inner.width * factor_, inner.height * factor_));
  const cv::Mat* grey = &crop;
  if (crop.channels() != 1) {
    cv::cvtColor(crop, grey_, crop.channels() == 4 ? cv::COLOR_BGRA2GRAY : cv::COLOR_BGR2GRAY);
    grey = &grey_;
  }
  const cv::Mat* small = grey;
  if (factor_ == 2) {
    cv::resize(*grey, small_, inner.size(), 0, 0, cv::INTER_LINEAR);
    small = &small_;
  }
  // Outside the frame the window repeats its border pixels, as OpenCV's KCF pads it.
  cv::copyMakeBorder(*small, patch_, inner.y - window.y, window.br().y - inner.br().y, inner.x - window.x,
                     window.br().x - inner.br().x, cv::BORDER_REPLICATE);
  patch_.convertTo(features, CV_32F, 1.0 / 255.0, -0.5);
  cv::multiply(features, hann_, features);
  return true;
}

void GreyKcf::kernel(const cv::Mat& af, double aa, const cv::Mat& bf, double bb, cv::Mat& kf) {
  cv::mulSpectrums(af, bf, spec_, 0, true);
  cv::idft(spec_, xy_, cv::DFT_SCALE | cv::DFT_REAL_OUTPUT);
  // k = exp(-max(0, |a|^2 + |b|^2 - 2 a*b) / (n sigma^2)), n = the window's pixels.
  const double n = static_cast<double>(xy_.total());
  const double scale = -1.0 / (p_.sigma * p_.sigma * n);
  xy_.convertTo(xy_, CV_32F, -2.0, aa + bb);
  cv::max(xy_, 0.0, xy_);
  xy_ *= scale;
  cv::exp(xy_, xy_);
  cv::dft(xy_, kf, cv::DFT_COMPLEX_OUTPUT);
}

void GreyKcf::train(const cv::Mat& x) {
  cv::dft(x, xf_, cv::DFT_COMPLEX_OUTPUT);
  const double xx = x.dot(x);
  if (frames_ == 0) {
    x.copyTo(z_);
    xf_.copyTo(zf_);
  } else {
    blend(z_, x, p_.interp_factor);
    blend(zf_, xf_, p_.interp_factor);  // the transform is linear: the model's spectrum blends alike
  }
  kernel(xf_, xx, xf_, xx, kf_);
  cv::mulSpectrums(yf_, kf_, new_num_, 0);
  cv::add(kf_, cv::Scalar(p_.lambda, 0.0), spec_);
  cv::mulSpectrums(kf_, spec_, new_den_, 0);
  if (frames_ == 0) {
    new_num_.copyTo(num_);
    new_den_.copyTo(den_);
  } else {
    blend(num_, new_num_, p_.interp_factor);
    blend(den_, new_den_, p_.interp_factor);
  }
  ++frames_;
}

std::optional<cv::Rect> GreyKcf::update(const cv::Mat& image) {
  if (image.depth() != CV_8U || (image.channels() != 1 && image.channels() != 3 && image.channels() != 4))
    throw std::invalid_argument("GreyKcf: the frame is not 8-bit grey, BGR or BGRA");
  if (frames_ > 0) {
    if (!sample(image, x_)) return std::nullopt;
    cv::dft(x_, xf_, cv::DFT_COMPLEX_OUTPUT);
    kernel(xf_, x_.dot(x_), zf_, z_.dot(z_), kf_);
    cv::mulSpectrums(num_, kf_, spec_, 0);
    divide_spectra(spec_, den_, kf_);
    cv::idft(kf_, response_, cv::DFT_SCALE | cv::DFT_REAL_OUTPUT);
    double peak = 0.0;
    cv::Point at;
    cv::minMaxLoc(response_, nullptr, &peak, nullptr, &at);
    if (peak < p_.min_response) return std::nullopt;
    roi_.x += at.x - roi_.width / 2 + 1;
    roi_.y += at.y - roi_.height / 2 + 1;
  }
  if (!sample(image, x_)) return std::nullopt;
  train(x_);
  // The box keeps its start size, centred on the window.
  const double f = factor_;
  const cv::Point2d c((roi_.x + roi_.width / 2) * f, (roi_.y + roi_.height / 2) * f);
  return cv::Rect(cv::Rect2d(c.x - box_size_.width / 2.0, c.y - box_size_.height / 2.0, box_size_.width,
                             box_size_.height));
}

}  // namespace minder::core::track
