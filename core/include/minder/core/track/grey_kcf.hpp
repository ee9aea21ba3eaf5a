// A kernelized correlation filter (KCF: Henriques et al., the Gaussian-kernel ridge regression
// over all cyclic shifts of a window) on one grey feature channel, computed as OpenCV's
// TrackerKCF computes it with grey features (the silence bridge's former configuration), but
// only on the target's window: the padded search window (twice the box) is cut from the frame
// and converted there, so a frame costs the same whatever its size, and nothing of the frame is
// copied or kept between frames.
//
// Same rules as OpenCV's KCF: a box larger than `max_patch_area` pixels is tracked on a
// half-resolution copy of its window; the window is 2x the box (rounded to the nearest size
// the DFT factors well: OpenCV's is exactly 2x); the label is a Gaussian of
// sqrt(box area) * `output_sigma_factor`; numerator and denominator of the filter are learnt
// separately at `interp_factor` per frame; the box keeps its start size. The first update()
// takes the first sample at the start box and returns it; each later update() searches the
// window around the last position, moves to the response peak and retrains there. A peak below
// `min_response` is a failure: nothing moves or learns, and the next update() searches again
// from the same place. Differences to OpenCV's: single-precision arithmetic, one feature channel
// instead of the same grey channel twice (compressed and uncompressed: the kernel is the same),
// the model's spectrum updated by linearity instead of re-transformed, and the window's size
// (tests/core/test_track_grey_kcf.cpp: the same boxes as OpenCV's KCF where the window sizes
// agree, within 2 px where they do not).
// Deterministic. Not thread-safe: one instance per target.
#pragma once

#include <opencv2/core.hpp>

#include <optional>

namespace minder::core::track {

struct GreyKcfParams {
  double sigma = 0.2;                        // Gaussian kernel bandwidth
  double lambda = 0.01;                      // ridge regularisation
  double interp_factor = 0.075;              // per-frame learning rate of the filter and the model
  double output_sigma_factor = 1.0 / 16.0;   // label bandwidth, of sqrt(box area)
  int max_patch_area = 80 * 80;              // a larger box is tracked at half resolution
  double min_response = 0.5;                 // a peak below it is a lost target (OpenCV's default)
};

class GreyKcf {
 public:
  // `box` in pixels of the frames to come, at least 2x2 (else std::invalid_argument; the caller
  // keeps it inside them).
  explicit GreyKcf(const cv::Rect& box, const GreyKcfParams& params = {});

  // One frame (grey, BGR or BGRA, 8 bit; anything else: std::invalid_argument). nullopt: the
  // response peak was below min_response, or the window lies wholly outside the frame.
  [[nodiscard]] std::optional<cv::Rect> update(const cv::Mat& image);

 private:
  // The window at roi_, grey in [-0.5, 0.5] times the Hann window; false if wholly outside.
  bool sample(const cv::Mat& image, cv::Mat& features);
  // Gaussian kernel correlation of two windows given by their spectra and squared norms.
  void kernel(const cv::Mat& af, double aa, const cv::Mat& bf, double bb, cv::Mat& kf);
  void train(const cv::Mat& x);

  GreyKcfParams p_;
  int factor_ = 1;        // frame pixels per window pixel (1 or 2)
  cv::Rect2d roi_;        // the padded window, in window pixels
  cv::Size box_size_;     // the start box's, in frame pixels
  double label_coeff_ = 0.0;
  cv::Mat hann_;          // CV_32F, the window's size
  cv::Mat yf_;            // spectrum of the label, CV_32FC2
  cv::Mat z_, zf_;        // the model window and its spectrum
  cv::Mat num_, den_;     // the filter's numerator and denominator spectra
  int frames_ = 0;
  // Scratch, kept to reuse its allocation (a fresh buffer per frame can cost more in page faults
  // than the filter's arithmetic).
  cv::Mat grey_, small_, patch_, x_, xf_, xy_, kf_, spec_, response_, new_num_, new_den_;
};

}  // namespace minder::core::track
