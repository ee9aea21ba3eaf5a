#include <minder/core/detect/skin_rules.hpp>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <cmath>

namespace mc = minder::core;

namespace {

constexpr double kEps = 1e-6;

// Every 5th level of each channel: 52^3 colours, enough to cover every branch of every rule.
cv::Mat colour_grid() {
  cv::Mat img(52 * 52, 52, CV_8UC3);
  for (int b = 0; b < 52; ++b)
    for (int g = 0; g < 52; ++g)
      for (int r = 0; r < 52; ++r)
        img.at<cv::Vec3b>(b * 52 + g, r) = cv::Vec3b(static_cast<uchar>(b * 5), static_cast<uchar>(g * 5),
                                                     static_cast<uchar>(r * 5));
  return img;
}

}  // namespace

TEST(SkinRules, YuvEqualsOpenCvBgr2YuvMinus128) {
  const cv::Mat grid = colour_grid();
  cv::Mat yuv;
  cv::cvtColor(grid, yuv, cv::COLOR_BGR2YUV);
  for (int y = 0; y < grid.rows; ++y)
    for (int x = 0; x < grid.cols; ++x) {
      const cv::Vec3b p = grid.at<cv::Vec3b>(y, x);
      const mc::Yuv c = mc::bgr_to_yuv(p[0], p[1], p[2]);
      const cv::Vec3b o = yuv.at<cv::Vec3b>(y, x);
      ASSERT_NEAR(c.y, o[0], 1.0);
      ASSERT_NEAR(std::clamp(c.u + 128.0, 0.0, 255.0), o[1], 1.0) << p;
      ASSERT_NEAR(std::clamp(c.v + 128.0, 0.0, 255.0), o[2], 1.0) << p;
    }
}

TEST(SkinRules, YCrCbEqualsOpenCvBgr2YCrCb) {
  const cv::Mat grid = colour_grid();
  cv::Mat ycc;
  cv::cvtColor(grid, ycc, cv::COLOR_BGR2YCrCb);
  for (int y = 0; y < grid.rows; ++y)
    for (int x = 0; x < grid.cols; ++x) {
      const cv::Vec3b p = grid.at<cv::Vec3b>(y, x);
      const mc::YCrCb c = mc::bgr_to_ycrcb(p[0], p[1], p[2]);
      const cv::Vec3b o = ycc.at<cv::Vec3b>(y, x);
      ASSERT_NEAR(std::clamp(c.cr, 0.0, 255.0), o[1], 1.0) << p;
      ASSERT_NEAR(std::clamp(c.cb, 0.0, 255.0), o[2], 1.0) << p;
    }
}

TEST(SkinRules, GreyHasZeroChroma) {
  for (int i = 0; i < 256; i += 15) {
    const auto v = static_cast<std::uint8_t>(i);
    const mc::Yuv c = mc::bgr_to_yuv(v, v, v);
    EXPECT_NEAR(c.y, i, 1e-9);
    EXPECT_NEAR(c.u, 0.0, 1e-9);
    EXPECT_NEAR(c.v, 0.0, 1e-9);
    EXPECT_NEAR(mc::bgr_to_ycrcb(v, v, v).cr, 128.0, 1e-9);
  }
}

// Real skin tones: the ColorChecker "dark skin" and "light skin" patches (sRGB 115,82,68 and
// 194,150,130). With this scaling light skin has V = 29.0: inside V < 30 of the linear and
// nonlinear rules, just outside the simple rule's V < 28.8. Clear non-skin colours fail all.
TEST(SkinRules, SkinTonesAcceptedOtherColoursRejected) {
  const mc::Yuv light = mc::bgr_to_yuv(130, 150, 194);
  EXPECT_NEAR(light.u, -15.2, 0.1);
  EXPECT_NEAR(light.v, 29.0, 0.1);
  for (mc::SkinRule rule : mc::kSkinRules) {
    EXPECT_TRUE(mc::is_skin(rule, 68, 82, 115)) << mc::to_string(rule);
    EXPECT_EQ(mc::is_skin(rule, 130, 150, 194), rule != mc::SkinRule::uv_simple)
        << mc::to_string(rule);
  }
  const std::array<cv::Vec3b, 4> other{cv::Vec3b(200, 60, 40), cv::Vec3b(40, 200, 40),
                                       cv::Vec3b(30, 30, 230), cv::Vec3b(200, 200, 60)};
  for (const auto& p : other)
    for (mc::SkinRule rule : mc::kSkinRules)
      EXPECT_FALSE(mc::is_skin(rule, p[0], p[1], p[2])) << mc::to_string(rule) << " " << p;
}

TEST(SkinRules, YCrCbBoundaries) {
  const double cb_mid = 207.0 - 0.6 * 150.0;  // inside the plane band at Cr = 150
  EXPECT_TRUE(mc::skin_ycrcb(150.0, cb_mid));
  EXPECT_FALSE(mc::skin_ycrcb(138.0, 207.0 - 0.6 * 138.0));
  EXPECT_TRUE(mc::skin_ycrcb(138.0 + kEps, 207.0 - 0.6 * 138.0));
  EXPECT_FALSE(mc::skin_ycrcb(178.0, 207.0 - 0.6 * 178.0));
  EXPECT_TRUE(mc::skin_ycrcb(178.0 - kEps, 207.0 - 0.6 * 178.0));
  EXPECT_FALSE(mc::skin_ycrcb(150.0, 200.0 - 90.0));
  EXPECT_TRUE(mc::skin_ycrcb(150.0, 200.0 - 90.0 + kEps));
  EXPECT_FALSE(mc::skin_ycrcb(150.0, 215.0 - 90.0));
  EXPECT_TRUE(mc::skin_ycrcb(150.0, 215.0 - 90.0 - kEps));
}

TEST(SkinRules, UvSimpleBoundaries) {
  EXPECT_TRUE(mc::skin_uv_simple(-10.0, 10.0));
  EXPECT_FALSE(mc::skin_uv_simple(-30.0, 10.0));
  EXPECT_TRUE(mc::skin_uv_simple(-30.0 + kEps, 10.0));
  EXPECT_FALSE(mc::skin_uv_simple(5.0, 10.0));
  EXPECT_TRUE(mc::skin_uv_simple(5.0 - kEps, 10.0));
  EXPECT_FALSE(mc::skin_uv_simple(-10.0, -4.2));
  EXPECT_TRUE(mc::skin_uv_simple(-10.0, -4.2 + kEps));
  EXPECT_FALSE(mc::skin_uv_simple(-10.0, 28.8));
  EXPECT_TRUE(mc::skin_uv_simple(-10.0, 28.8 - kEps));
}

TEST(SkinRules, UvLinearBoundaries) {
  // Each line probed where it is the binding constraint.
  const double v1 = 20.0, u_low1 = 0.45 * v1 - 37.65;  // (6) binds at V = 20 (-28.65 > -65)
  EXPECT_FALSE(mc::skin_uv_linear(u_low1, v1));
  EXPECT_TRUE(mc::skin_uv_linear(u_low1 + kEps, v1));
  const double v2 = 0.0, u_low2 = -2.37 * v2 - 17.65;  // (7) binds at V = 0
  EXPECT_FALSE(mc::skin_uv_linear(u_low2, v2));
  EXPECT_TRUE(mc::skin_uv_linear(u_low2 + kEps, v2));
  const double u_high = 0.206 * v1 + 2.94;  // (8)
  EXPECT_FALSE(mc::skin_uv_linear(u_high, v1));
  EXPECT_TRUE(mc::skin_uv_linear(u_high - kEps, v1));
  EXPECT_FALSE(mc::skin_uv_linear(-10.0, 30.0));  // (5)
  EXPECT_TRUE(mc::skin_uv_linear(-10.0, 30.0 - kEps));
}

TEST(SkinRules, UvNonlinearBoundaries) {
  for (double v : {-5.0, 0.0, 10.0, 15.0, 25.0}) {
    const double low = 0.08 * v * v - 2.4 * v - 17.2;
    const double high = 0.206 * v + 2.94;
    ASSERT_LT(low, high) << v;
    EXPECT_FALSE(mc::skin_uv_nonlinear(low, v)) << v;
    EXPECT_TRUE(mc::skin_uv_nonlinear(low + kEps, v)) << v;
    EXPECT_FALSE(mc::skin_uv_nonlinear(high, v)) << v;
    EXPECT_TRUE(mc::skin_uv_nonlinear(high - kEps, v)) << v;
  }
  EXPECT_FALSE(mc::skin_uv_nonlinear(0.0, 30.0));
  EXPECT_TRUE(mc::skin_uv_nonlinear(0.0, 30.0 - kEps));
  // The parabola turns upward: at V = 28 its floor is -21.7, so U = -25 is out although the
  // linear rule's floor there (-25.05) would let it in.
  EXPECT_FALSE(mc::skin_uv_nonlinear(-25.0, 28.0));
  EXPECT_TRUE(mc::skin_uv_linear(-25.0, 28.0));
}

TEST(SkinRules, MaskMatchesPixelRulePixelByPixel) {
  const cv::Mat grid = colour_grid();
  for (mc::SkinRule rule : mc::kSkinRules) {
    const cv::Mat mask = mc::skin_mask(grid, rule);
    ASSERT_EQ(mask.type(), CV_8UC1);
    int skin = 0;
    for (int y = 0; y < grid.rows; ++y)
      for (int x = 0; x < grid.cols; ++x) {
        const cv::Vec3b p = grid.at<cv::Vec3b>(y, x);
        const bool expected = mc::is_skin(rule, p[0], p[1], p[2]);
        ASSERT_EQ(mask.at<uchar>(y, x), expected ? 255 : 0) << mc::to_string(rule) << p;
        skin += expected ? 1 : 0;
      }
    EXPECT_GT(skin, 0) << mc::to_string(rule);
    EXPECT_LT(skin, grid.total() / 4) << mc::to_string(rule);
  }
}

TEST(SkinRules, GreyImageMaskIsEmptyAndOtherTypesThrow) {
  const cv::Mat grey(40, 30, CV_8UC1, cv::Scalar(140));
  EXPECT_EQ(cv::countNonZero(mc::skin_mask(grey, mc::SkinRule::uv_nonlinear)), 0);
  EXPECT_THROW((void)mc::skin_mask(cv::Mat(4, 4, CV_32FC3), mc::SkinRule::ycrcb),
               std::invalid_argument);
}

TEST(SkinRules, HasColourTellsColourFromGrey) {
  cv::Mat grey(60, 80, CV_8UC1);
  cv::randu(grey, 0, 255);
  cv::Mat grey3;
  cv::cvtColor(grey, grey3, cv::COLOR_GRAY2BGR);
  EXPECT_FALSE(mc::has_colour(grey));
  EXPECT_FALSE(mc::has_colour(grey3));
  EXPECT_TRUE(mc::has_colour(colour_grid()));
}

TEST(SkinRules, NamesRoundTrip) {
  for (mc::SkinRule rule : mc::kSkinRules)
    EXPECT_EQ(mc::skin_rule_from_string(mc::to_string(rule)), rule);
  EXPECT_FALSE(mc::skin_rule_from_string("hsv").has_value());
}
