#include <minder/core/source/drawn_face.hpp>

#include <opencv2/imgproc.hpp>

namespace minder::core {

void draw_face(cv::Mat& image, cv::Point c, int s, cv::Scalar tone) {
  auto p = [&](double x, double y) { return c + cv::Point(static_cast<int>(x * s), static_cast<int>(y * s)); };
  auto sz = [&](double w, double h) { return cv::Size(static_cast<int>(w * s), static_cast<int>(h * s)); };
  // Proportions follow the Haar features' expectations: dark eye band over brighter cheeks,
  // dark brows above, a brighter nose bridge between the eyes.
  cv::ellipse(image, c, sz(0.42, 0.55), 0, 0, 360, cv::Scalar(40, 40, 50), -1);  // hair
  cv::ellipse(image, p(0, 0.08), sz(0.38, 0.5), 0, 0, 360, tone, -1);
  for (int side : {-1, 1}) {
    cv::ellipse(image, p(side * 0.16, -0.02), sz(0.08, 0.035), 0, 0, 360, cv::Scalar(30, 30, 40), -1);
    cv::ellipse(image, p(side * 0.16, -0.11), sz(0.1, 0.025), 0, 0, 360, cv::Scalar(40, 50, 70), -1);
  }
  cv::ellipse(image, p(0, 0.15), sz(0.05, 0.1), 0, 0, 360, tone * 0.85, -1);
  cv::ellipse(image, p(0, 0.32), sz(0.13, 0.04), 0, 0, 360, cv::Scalar(60, 60, 130), -1);
  const cv::Rect around = cv::Rect(c.x - s, c.y - s, 2 * s, 2 * s) & cv::Rect(0, 0, image.cols, image.rows);
  if (!around.empty()) {
    cv::Mat roi = image(around);
    cv::GaussianBlur(roi, roi, cv::Size(0, 0), s / 40.0);
  }
}

}  // namespace minder::core
