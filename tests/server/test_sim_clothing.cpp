// The simulated people's clothes and the room's light: drawn per seed (the same seed, the same
// clothes), shirts that differ between people, light that varies across the room within its
// bounds, and bodies drawn as shirt over trousers, lit.
#include <gtest/gtest.h>

#include <minder/server/sim/clothing.hpp>

#include <cmath>

namespace minder::server::sim {
namespace {

double colour_gap(const cv::Scalar& a, const cv::Scalar& b) {
  return std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]);
}

TEST(SimClothing, TheSameSeedDressesAlikeAndOtherSeedsOtherwise) {
  const Wardrobe a = dress(5, 3), again = dress(5, 3), other = dress(5, 4);
  ASSERT_EQ(a.outfits.size(), 5u);
  bool differs = false;
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(colour_gap(a.outfits[i].shirt, again.outfits[i].shirt), 0.0);
    EXPECT_EQ(colour_gap(a.outfits[i].trousers, again.outfits[i].trousers), 0.0);
    differs = differs || colour_gap(a.outfits[i].shirt, other.outfits[i].shirt) > 0.0;
  }
  EXPECT_TRUE(differs);
  EXPECT_EQ(a.light.base, again.light.base);
}

TEST(SimClothing, ShirtsDifferBetweenPeopleOnEverySeed) {
  for (unsigned seed = 1; seed <= 30; ++seed) {
    const Wardrobe w = dress(6, seed);
    for (std::size_t i = 0; i < w.outfits.size(); ++i)
      for (std::size_t j = i + 1; j < w.outfits.size(); ++j)
        EXPECT_GT(colour_gap(w.outfits[i].shirt, w.outfits[j].shirt), 20.0) << "seed " << seed << ": " << i << ", " << j;
  }
}

TEST(SimClothing, RoomLightVariesAcrossTheRoomWithinItsBounds) {
  bool varies = false;
  for (unsigned seed = 1; seed <= 10; ++seed) {
    const RoomLight light = dress(1, seed).light;
    for (double x = 0.0; x <= 8.0; x += 1.0)
      for (double y = -3.5; y <= 3.5; y += 1.0) {
        EXPECT_GE(light.at(x, y), 0.45);
        EXPECT_LE(light.at(x, y), 1.3);
      }
    varies = varies || std::abs(light.at(0.0, 0.0) - light.at(7.0, 3.0)) > 0.05;
  }
  EXPECT_TRUE(varies);
  EXPECT_EQ((RoomLight{2.0, 0.0, 0.0}).at(1.0, 1.0), 1.3);
}

TEST(SimClothing, BodyIsShirtOverTrousersLitByTheRoom) {
  Person p;
  p.height_m = 1.75;
  const double ppm = 100.0;
  const cv::Rect body(20, 10, 44, 175);
  Outfit o;
  o.shirt = cv::Scalar(40, 160, 60), o.trousers = cv::Scalar(130, 80, 40);
  cv::Mat full(200, 100, CV_8UC3, cv::Scalar(0, 0, 0)), dim = full.clone();
  draw_body(full, body, p, ppm, o, 1.0);
  draw_body(dim, body, p, ppm, o, 0.5);
  const cv::Rect shirt = shirt_box(body, p, ppm);
  ASSERT_GT(shirt.height, 0);
  ASSERT_LT(shirt.height, body.height);
  const cv::Vec3b top = full.at<cv::Vec3b>(body.y + 1, body.x + 5), legs = full.at<cv::Vec3b>(shirt.y + shirt.height + 5, body.x + 5);
  EXPECT_NEAR(top[1], 160, 3);                  // the shirt, in full light at the shoulders
  EXPECT_NEAR(legs[0], 130 * 0.85, 3);          // the trousers, shaded
  EXPECT_NEAR(dim.at<cv::Vec3b>(body.y + 1, body.x + 5)[1], 80, 3);
  EXPECT_EQ(full.at<cv::Vec3b>(5, 5), cv::Vec3b(0, 0, 0));  // nothing outside the body
}

}  // namespace
}  // namespace minder::server::sim
