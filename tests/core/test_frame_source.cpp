#include <minder/core/source/frame_source.hpp>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;
using minder::core::open_frame_source;
using minder::core::parse_source_spec;
using minder::core::SourceSpec;

class TempDir {
 public:
  TempDir() {
    path_ = fs::temp_directory_path() / ("minder-src-" + std::to_string(::getpid()) + "-" +
                                         std::to_string(counter_++));
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  const fs::path& path() const { return path_; }

 private:
  static inline int counter_ = 0;
  fs::path path_;
};

// An image whose content encodes its number, so order can be checked after decoding.
void write_numbered(const fs::path& p, int n) {
  cv::Mat img(16, 16, CV_8UC3, cv::Scalar(n * 10, 0, 0));
  ASSERT_TRUE(cv::imwrite(p.string(), img));
}

TEST(SourceSpec, ParsesKindsTargetsAndOptions) {
  auto s = parse_source_spec("images:/data/seq/img%05d.png?fps=12.5&loop=true");
  EXPECT_EQ(s.kind, SourceSpec::Kind::images);
  EXPECT_EQ(s.target, "/data/seq/img%05d.png");
  ASSERT_TRUE(s.fps);
  EXPECT_DOUBLE_EQ(*s.fps, 12.5);
  EXPECT_TRUE(s.loop);
  EXPECT_EQ(parse_source_spec("camera:0").kind, SourceSpec::Kind::camera);
  EXPECT_EQ(parse_source_spec("video:/tmp/a.mp4").target, "/tmp/a.mp4");
  const auto syn = parse_source_spec("synthetic?width=320&height=240&seed=4");
  EXPECT_EQ(syn.width, 320);
  EXPECT_EQ(syn.seed, 4u);
}

TEST(SourceSpec, RejectsBadSpecsWithTheReason) {
  EXPECT_THROW((void)parse_source_spec("webcam:0"), std::invalid_argument);
  EXPECT_THROW((void)parse_source_spec("images:"), std::invalid_argument);
  EXPECT_THROW((void)parse_source_spec("images:/x?fps=fast"), std::invalid_argument);
  EXPECT_THROW((void)parse_source_spec("images:/x?colour=1"), std::invalid_argument);
  EXPECT_THROW((void)parse_source_spec("synthetic?width=5"), std::invalid_argument);
  try {
    (void)parse_source_spec("images:/x?loop=maybe");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("loop"), std::string::npos);
  }
}

TEST(ImageSequence, DirectoryIsReadInNameOrderAndEnds) {
  TempDir dir;
  // Written out of order, with a non-image file that must be ignored.
  for (int n : {2, 0, 1}) write_numbered(dir.path() / ("f" + std::to_string(n) + ".png"), n);
  std::ofstream(dir.path() / "notes.txt") << "not an image";
  auto src = open_frame_source(parse_source_spec("images:" + dir.path().string() + "?fps=10"));
  for (int n = 0; n < 3; ++n) {
    auto f = src->next();
    ASSERT_TRUE(f) << n;
    EXPECT_EQ(f->seq, static_cast<std::uint64_t>(n));
    EXPECT_DOUBLE_EQ(f->t, n / 10.0);
    EXPECT_EQ(f->image.at<cv::Vec3b>(0, 0)[0], n * 10);
  }
  EXPECT_FALSE(src->next());
}

TEST(ImageSequence, PatternIsReadInNumericOrderAndLoops) {
  TempDir dir;
  // img9 must come before img10 (numeric, not lexicographic, order).
  for (int n : {10, 9, 11}) write_numbered(dir.path() / ("img" + std::to_string(n) + ".png"), n);
  write_numbered(dir.path() / "other5.png", 5);
  auto src = open_frame_source(parse_source_spec("images:" + (dir.path() / "img%d.png").string() + "?loop=true"));
  std::vector<int> seen;
  for (int i = 0; i < 5; ++i) seen.push_back(src->next()->image.at<cv::Vec3b>(0, 0)[0] / 10);
  EXPECT_EQ(seen, (std::vector<int>{9, 10, 11, 9, 10}));
}

TEST(ImageSequence, EmptyOrMissingDirectoryFailsToOpen) {
  TempDir dir;
  EXPECT_THROW((void)open_frame_source(parse_source_spec("images:" + dir.path().string())), std::runtime_error);
  EXPECT_THROW((void)open_frame_source(parse_source_spec("images:/no/such/dir")), std::runtime_error);
}

TEST(SyntheticSource, IsDeterministicAndMoves) {
  auto a = open_frame_source(parse_source_spec("synthetic?width=160&height=120&seed=3"));
  auto b = open_frame_source(parse_source_spec("synthetic?width=160&height=120&seed=3"));
  const auto a0 = a->next(), b0 = b->next(), a1 = a->next();
  ASSERT_TRUE(a0 && b0 && a1);
  EXPECT_EQ(a0->image.size(), cv::Size(160, 120));
  EXPECT_EQ(cv::norm(a0->image, b0->image, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(a0->image, a1->image, cv::NORM_L1), 0.0);
}

}  // namespace
