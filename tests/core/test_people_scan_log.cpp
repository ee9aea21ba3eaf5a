// Reading a folder of annotated scans: geometry, no-echo values, labels and poses joined to their
// scans by time, and clear errors for malformed input.
#include <minder/eval/people/scan_log.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace {

namespace fs = std::filesystem;
namespace people = minder::core::people;

class PeopleScanLog : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("people_scan_log_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    write("scan_meta.json", R"({"angle_min": -0.1, "angle_increment": 0.1, "range_min": 0.02, "range_max": 5.6, "count": 3})");
    write("scans.csv", "t,ranges\n100.000000,1.000;inf;0.000\n100.100000,nan;2.500;9.000\n");
    write("people_gt.csv", "t,person_id,x,y\n100.100000,2,2.4000,0.1000\n");
  }
  void TearDown() override { fs::remove_all(dir_); }
  void write(const std::string& name, const std::string& text) { std::ofstream(dir_ / name) << text; }
  fs::path dir_;
};

TEST_F(PeopleScanLog, ReadsScansLabelsAndPoses) {
  write("laser_pose.csv", "t,x,y,yaw\n100.000000,1.0,2.0,0.5\n100.100000,1.5,2.0,0.5\n");
  const auto log = people::load_scan_log(dir_);
  ASSERT_EQ(log.scans.size(), 2u);
  const auto& a = log.scans[0].scan;
  EXPECT_DOUBLE_EQ(a.t_s, 100.0);
  EXPECT_DOUBLE_EQ(a.bearing_rad(2), 0.1);
  ASSERT_TRUE(a.ranges_m[0]);
  EXPECT_FLOAT_EQ(*a.ranges_m[0], 1.0f);
  EXPECT_FALSE(a.ranges_m[1]);  // inf
  EXPECT_FALSE(a.ranges_m[2]);  // 0 = masked
  const auto& b = log.scans[1];
  EXPECT_FALSE(b.scan.ranges_m[0]);  // nan
  EXPECT_FALSE(b.scan.ranges_m[2]);  // beyond range_max
  EXPECT_TRUE(log.scans[0].people.empty());
  ASSERT_EQ(b.people.size(), 1u);
  EXPECT_EQ(b.people[0].id, 2);
  ASSERT_TRUE(b.sensor);
  EXPECT_DOUBLE_EQ(b.sensor->x, 1.5);
}

TEST_F(PeopleScanLog, WithoutPoseFileScansHaveNoPose) {
  const auto log = people::load_scan_log(dir_);
  for (const auto& s : log.scans) EXPECT_FALSE(s.sensor);
}

TEST_F(PeopleScanLog, MalformedInputNamesFileAndLine) {
  write("scans.csv", "t,ranges\n100.000000,1.000;inf\n");
  try {
    (void)people::load_scan_log(dir_);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("scans.csv:2"), std::string::npos) << e.what();
  }
}

TEST_F(PeopleScanLog, LabelAtNoScanTimeIsAnError) {
  write("people_gt.csv", "t,person_id,x,y\n100.050000,2,2.4,0.1\n");
  EXPECT_THROW((void)people::load_scan_log(dir_), std::runtime_error);
}

TEST_F(PeopleScanLog, MissingFolderIsAnError) {
  EXPECT_THROW((void)people::load_scan_log(dir_ / "absent"), std::runtime_error);
}

}  // namespace
