#include <minder/core/recognize/normalize.hpp>

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <stdexcept>

namespace minder::core::recognize {

std::optional<Lighting> parse_lighting(std::string_view s) {
  if (s == "none") return Lighting::none;
  if (s == "equalize") return Lighting::equalize;
  if (s == "clahe") return Lighting::clahe;
  if (s == "tan_triggs") return Lighting::tan_triggs;
  return std::nullopt;
}

std::string_view to_string(Lighting l) {
  switch (l) {
    case Lighting::none: return "none";
    case Lighting::equalize: return "equalize";
    case Lighting::clahe: return "clahe";
    case Lighting::tan_triggs: return "tan_triggs";
  }
  return "none";
}

namespace {

cv::Mat to_grey(const cv::Mat& image) {
  if (image.channels() == 1) return image;
  cv::Mat grey;
  cv::cvtColor(image, grey, image.channels() == 4 ? cv::COLOR_BGRA2GRAY : cv::COLOR_BGR2GRAY);
  return grey;
}

// Tan & Triggs (2010) with their published constants. The result is stretched back to 8 bits
// so that every recogniser (LBPH included) sees the same kind of crop.
cv::Mat tan_triggs(const cv::Mat& grey) {
  constexpr double kGamma = 0.2, kSigma0 = 1.0, kSigma1 = 2.0, kAlpha = 0.1, kTau = 10.0;
  cv::Mat x;
  grey.convertTo(x, CV_32F, 1.0 / 255.0);
  cv::pow(x + 1e-3f, kGamma, x);
  cv::Mat g0, g1;
  cv::GaussianBlur(x, g0, cv::Size(), kSigma0);
  cv::GaussianBlur(x, g1, cv::Size(), kSigma1);
  x = g0 - g1;
  cv::Mat a;
  cv::pow(cv::abs(x), kAlpha, a);
  x /= std::pow(cv::mean(a)[0], 1.0 / kAlpha) + 1e-6;
  cv::pow(cv::min(cv::abs(x), kTau), kAlpha, a);
  x /= std::pow(cv::mean(a)[0], 1.0 / kAlpha) + 1e-6;
  // tau * tanh(x / tau), elementwise.
  cv::Mat e;
  cv::exp(x * (-2.0 / kTau), e);
  x = kTau * (1.0 - e) / (1.0 + e);
  cv::Mat out;
  cv::normalize(x, out, 0, 255, cv::NORM_MINMAX, CV_8U);
  return out;
}

}  // namespace

cv::Mat normalize_lighting(const cv::Mat& grey, const NormalizeParams& p) {
  switch (p.lighting) {
    case Lighting::none: return grey.clone();
    case Lighting::equalize: {
      cv::Mat out;
      cv::equalizeHist(grey, out);
      return out;
    }
    case Lighting::clahe: {
      cv::Mat out;
      cv::createCLAHE(p.clahe_clip, cv::Size(p.clahe_tiles, p.clahe_tiles))->apply(grey, out);
      return out;
    }
    case Lighting::tan_triggs: return tan_triggs(grey);
  }
  return grey.clone();
}

cv::Mat normalize_face(const cv::Mat& image, const cv::Rect2f& box,
                       const std::optional<EyeCentres>& eyes, const NormalizeParams& p) {
  if (image.empty()) throw std::invalid_argument("normalize_face: empty image");
  const cv::Mat grey = to_grey(image);
  cv::Mat crop;
  if (eyes) {
    // Similarity transform taking the eye midpoint and the eye axis to their canonical place.
    const cv::Point2f d = eyes->right - eyes->left;
    const double dist = std::hypot(d.x, d.y);
    if (dist < 1.0) throw std::invalid_argument("normalize_face: eyes coincide");
    const double scale = p.eye_distance * p.size.width / dist;
    const double angle = std::atan2(d.y, d.x) * 180.0 / CV_PI;
    const cv::Point2f mid = (eyes->left + eyes->right) * 0.5f;
    cv::Mat m = cv::getRotationMatrix2D(mid, angle, scale);
    m.at<double>(0, 2) += p.size.width * 0.5 - mid.x;
    m.at<double>(1, 2) += p.size.height * p.eye_row - mid.y;
    cv::warpAffine(grey, crop, m, p.size, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  } else {
    const cv::Rect r = cv::Rect(box) & cv::Rect(0, 0, grey.cols, grey.rows);
    if (r.area() <= 0) throw std::invalid_argument("normalize_face: box outside the image");
    // INTER_AREA averages when shrinking, which is the usual case and suppresses aliasing.
    cv::resize(grey(r), crop, p.size, 0, 0, cv::INTER_AREA);
  }
  return normalize_lighting(crop, p);
}

}  // namespace minder::core::recognize
