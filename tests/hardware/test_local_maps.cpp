// The pure queries over laser scans and sonar readings.
#include <gtest/gtest.h>

#include <minder/hardware/laser.hpp>
#include <minder/hardware/sonar.hpp>

namespace minder::hw {
namespace {

LaserScan scan_from(double angle_min, double inc, std::vector<std::optional<float>> r) {
  LaserScan s;
  s.angle_min_deg = angle_min;
  s.angle_increment_deg = inc;
  s.ranges_m = std::move(r);
  return s;
}

TEST(TargetDistance, NearestEchoWithinTenDegreesOfTheBearing) {
  // 1° beams from −30° to +30°, wall at 4 m, person at 1.5 m around +12°, obstacle at 0.5 m at −25°.
  std::vector<std::optional<float>> r(61, 4.0F);
  for (int b = 10; b <= 14; ++b) r[static_cast<std::size_t>(b + 30)] = 1.5F;
  r[5] = 0.5F;
  r[42] = std::nullopt;
  const auto s = scan_from(-30.0, 1.0, r);
  EXPECT_FLOAT_EQ(static_cast<float>(*target_distance(s, 12.0)), 1.5F);
  EXPECT_FLOAT_EQ(static_cast<float>(*target_distance(s, 3.0)), 1.5F);    // +10° still reaches the person
  EXPECT_FLOAT_EQ(static_cast<float>(*target_distance(s, -1.0)), 4.0F);   // 11° away: not in the window
  EXPECT_FLOAT_EQ(static_cast<float>(*target_distance(s, -20.0)), 0.5F);
  EXPECT_FALSE(target_distance(s, 90.0));                                 // outside the scan
  EXPECT_FLOAT_EQ(static_cast<float>(*target_distance(s, -1.0, 12.0)), 1.5F);
}

TEST(TargetDistance, NoEchoInTheWindowIsNoDistance) {
  const auto s = scan_from(-2.0, 1.0, {std::nullopt, std::nullopt, std::nullopt, std::nullopt, std::nullopt});
  EXPECT_FALSE(target_distance(s, 0.0));
  const auto sum = summarize(s);
  EXPECT_EQ(sum.count, 5U);
  EXPECT_EQ(sum.valid, 0U);
  EXPECT_FALSE(sum.nearest_m);
}

TEST(ScanSummary, ReportsNearestEchoAndExtent) {
  const auto s = scan_from(-90.0, 0.5, {3.0F, 2.0F, std::nullopt, 1.0F, 5.0F});
  const auto sum = summarize(s);
  EXPECT_EQ(sum.valid, 4U);
  EXPECT_DOUBLE_EQ(sum.angle_max_deg, -88.0);
  EXPECT_FLOAT_EQ(static_cast<float>(*sum.nearest_m), 1.0F);
  EXPECT_DOUBLE_EQ(*sum.nearest_bearing_deg, -88.5);
}

TEST(SonarSectors, ThirtyTwoSectorsNearestObstacleEach) {
  std::array<std::optional<double>, kSonarCount> r{};
  r[0] = 1.0;   // ahead
  r[1] = 0.6;   // 22.5° left
  r[8] = 2.0;   // behind
  r[15] = 7.0;  // beyond max range: ignored
  const auto map = sonar_sectors(r);
  EXPECT_DOUBLE_EQ(SonarSectors::sector_bearing_deg(1), 11.25);
  EXPECT_DOUBLE_EQ(SonarSectors::sector_bearing_deg(31), -11.25);
  EXPECT_DOUBLE_EQ(*map[0], 1.0);
  EXPECT_DOUBLE_EQ(*map[1], 0.6);   // between sonar 0 and 1: the nearer
  EXPECT_DOUBLE_EQ(*map[2], 0.6);
  EXPECT_DOUBLE_EQ(*map[3], 0.6);
  EXPECT_FALSE(map[4]);
  EXPECT_DOUBLE_EQ(*map[31], 1.0);
  EXPECT_FALSE(map[30]);            // sonar 15 was out of range
  EXPECT_DOUBLE_EQ(*map[16], 2.0);
  EXPECT_DOUBLE_EQ(*map[15], 2.0);
  EXPECT_DOUBLE_EQ(*map[17], 2.0);
}

}  // namespace
}  // namespace minder::hw
