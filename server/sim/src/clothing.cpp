#include <minder/server/sim/clothing.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>

#include <opencv2/imgproc.hpp>

#include <minder/server/sim/sim_frame_source.hpp>

namespace minder::server::sim {
namespace {

// BGR. No shirt in beige, pink or orange (skin tones).
const std::array<cv::Scalar, 14> kShirts{{
    {90, 40, 20},     // navy
    {180, 90, 30},    // royal blue
    {160, 120, 80},   // light denim
    {40, 90, 30},     // dark green
    {70, 150, 60},    // green
    {40, 110, 110},   // olive
    {40, 25, 110},    // maroon
    {120, 40, 100},   // purple
    {120, 120, 20},   // teal
    {60, 220, 220},   // lemon
    {200, 60, 200},   // magenta
    {30, 30, 30},     // black
    {235, 235, 235},  // white
    {120, 120, 120},  // grey
}};
const std::array<cv::Scalar, 6> kTrousers{{
    {130, 80, 40},    // denim
    {25, 25, 25},     // black
    {90, 90, 90},     // grey
    {120, 160, 170},  // khaki
    {40, 60, 90},     // brown
    {70, 30, 20},     // navy
}};
const std::array<cv::Scalar, 2> kStripes{{{240, 240, 240}, {20, 20, 20}}};

constexpr double kHipShare = 0.53;      // hip height over body height
constexpr double kStripePeriodM = 0.08, kStripeWidthM = 0.03;
constexpr double kShadeToHips = 0.15;   // the shirt darkens this much from shoulders to hips

cv::Scalar jittered(cv::Scalar c, std::mt19937& rng) {
  std::uniform_real_distribution<double> f(0.88, 1.12);
  for (int i = 0; i < 3; ++i) c[i] = std::clamp(c[i] * f(rng), 0.0, 255.0);
  return c;
}

void fill_row(cv::Mat& image, int y, int x0, int x1, const cv::Scalar& colour) {
  if (y < 0 || y >= image.rows) return;
  x0 = std::max(x0, 0), x1 = std::min(x1, image.cols);
  if (x0 < x1) image(cv::Rect(x0, y, x1 - x0, 1)).setTo(colour);
}

}  // namespace

double RoomLight::at(double x, double y) const { return std::clamp(base + per_m_x * x + per_m_y * y, 0.45, 1.3); }

Wardrobe dress(std::size_t people, unsigned seed) {
  std::mt19937 rng(seed * 7919u + 17u);
  std::vector<std::size_t> shirts(kShirts.size());
  for (std::size_t i = 0; i < shirts.size(); ++i) shirts[i] = i;
  std::shuffle(shirts.begin(), shirts.end(), rng);
  std::uniform_int_distribution<std::size_t> trousers(0, kTrousers.size() - 1), stripe(0, kStripes.size() - 1);
  std::bernoulli_distribution striped(0.3);
  Wardrobe w;
  for (std::size_t i = 0; i < people; ++i) {
    Outfit o;
    o.shirt = jittered(kShirts[shirts[i % shirts.size()]], rng);
    o.trousers = jittered(kTrousers[trousers(rng)], rng);
    if (striped(rng)) o.stripes = kStripes[stripe(rng)];
    w.outfits.push_back(o);
  }
  std::uniform_real_distribution<double> base(0.75, 1.1), slope(-0.08, 0.08);
  w.light = {base(rng), slope(rng), slope(rng)};
  return w;
}

cv::Rect shirt_box(const cv::Rect& body, const Person& p, double ppm) {
  const double shirt_m = std::max(0.1, p.height_m - kFaceCropM - kHipShare * p.height_m);
  return {body.x, body.y, body.width, std::min(body.height, static_cast<int>(shirt_m * ppm))};
}

void draw_body(cv::Mat& image, const cv::Rect& body, const Person& p, double ppm, const Outfit& outfit, double brightness) {
  const int shirt_rows = shirt_box(body, p, ppm).height;
  const int first = std::max(body.y, 0), last = std::min(body.y + body.height, image.rows);
  for (int y = first; y < last; ++y) {
    const int row = y - body.y;
    cv::Scalar c = outfit.trousers;
    double shade = 1.0 - kShadeToHips;
    if (row < shirt_rows) {
      shade = 1.0 - kShadeToHips * row / std::max(1, shirt_rows);
      const double m = row / ppm;
      const bool in_stripe = outfit.stripes && std::fmod(m, kStripePeriodM) < kStripeWidthM;
      c = in_stripe ? *outfit.stripes : outfit.shirt;
    }
    fill_row(image, y, body.x, body.x + body.width, c * (brightness * shade));
  }
}

}  // namespace minder::server::sim
