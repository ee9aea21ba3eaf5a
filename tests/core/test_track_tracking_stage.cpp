// The tracking stage's detection schedule and working resolution, driven by a scripted detector
// that sees what the stage hands it: full frames and region lists, at which image size.
#include <minder/core/track/tracking_stage.hpp>

#include <opencv2/imgproc.hpp>

#include <optional>

#include <gtest/gtest.h>


using namespace minder::core;

namespace {

// Stationary faces at fixed boxes of a frame `size` pixels wide: the detector reports every
// face whose box lies inside what it is asked to scan, in the pixels of the image it is given.
class ScriptedDetector final : public FaceDetector {
 public:
  struct Log {
    std::vector<cv::Size> sizes;            // image size of every call
    std::vector<int> full_calls;            // frame index of full-frame scans
    std::vector<std::vector<cv::Rect>> regions;  // per region call
    std::vector<std::pair<int, std::vector<ScanSlice>>> slices;  // frame index and slices of each slice call
  };
  // `sweep_bands` > 0: plan_sweep cuts the frame into that many horizontal bands.
  ScriptedDetector(std::vector<cv::Rect2f> faces, int width, Log& log, int sweep_bands = 0)
      : faces_(std::move(faces)), width_(width), log_(log), sweep_bands_(sweep_bands) {}

  std::string_view name() const override { return "scripted"; }
  std::vector<Detection> detect(const cv::Mat& image) override {
    log_.sizes.push_back(image.size());
    log_.full_calls.push_back(static_cast<int>(log_.sizes.size()) - 1);
    return in(image, {cv::Rect(0, 0, image.cols, image.rows)});
  }
  std::vector<Detection> detect(const cv::Mat& image, const std::vector<cv::Rect>& regions) override {
    log_.sizes.push_back(image.size());
    log_.regions.push_back(regions);
    return in(image, regions);
  }
  // A whole-frame slice counts as a full scan; other slices are logged as slices and regions.
  std::vector<Detection> detect(const cv::Mat& image, const std::vector<ScanSlice>& slices) override {
    if (slices.size() == 1 && slices[0].roi == cv::Rect(0, 0, image.cols, image.rows) && slices[0].min_size == 0 &&
        slices[0].max_size == 0)
      return detect(image);
    log_.sizes.push_back(image.size());
    log_.slices.emplace_back(static_cast<int>(log_.sizes.size()) - 1, slices);
    std::vector<cv::Rect> regions;
    for (const auto& s : slices) regions.push_back(s.roi);
    log_.regions.push_back(regions);
    return in(image, regions);
  }
  std::vector<ScanSlice> plan_sweep(cv::Size size, int pieces) const override {
    if (sweep_bands_ == 0) return FaceDetector::plan_sweep(size, pieces);
    std::vector<ScanSlice> out;
    for (int i = 0; i < sweep_bands_; ++i)
      out.push_back({cv::Rect(0, i * size.height / sweep_bands_, size.width, size.height / sweep_bands_)});
    return out;
  }

 private:
  std::vector<Detection> in(const cv::Mat& image, const std::vector<cv::Rect>& regions) const {
    const float s = static_cast<float>(image.cols) / static_cast<float>(width_);
    std::vector<Detection> out;
    for (const auto& f : faces_) {
      const cv::Rect2f b(f.x * s, f.y * s, f.width * s, f.height * s);
      for (const auto& r : regions)
        if (cv::Rect2f(r).contains(b.tl()) && cv::Rect2f(r).contains(b.br() - cv::Point2f(1, 1))) {
          out.push_back({b, 0.9f});
          break;
        }
    }
    return out;
  }
  std::vector<cv::Rect2f> faces_;
  int width_;
  Log& log_;
  int sweep_bands_;
};

cv::Mat render(cv::Size size, const std::vector<cv::Rect2f>& faces) {
  cv::Mat img(size, CV_8UC1, cv::Scalar(90));
  cv::RNG rng(7);
  cv::Mat noise(size, CV_8UC1);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 12);
  img += noise;
  for (const auto& f : faces) {
    const cv::Point c(cvRound(f.x + f.width / 2), cvRound(f.y + f.height / 2));
    cv::circle(img, c, cvRound(f.width / 2), cv::Scalar(200), cv::FILLED);
    cv::circle(img, c, cvRound(f.width / 6), cv::Scalar(40), 3);
  }
  return img;
}

}  // namespace

TEST(TrackingStage, WorkingWidthDetectsOnASmallCopyAndReportsFramePixels) {
  const std::vector<cv::Rect2f> faces{{200, 120, 80, 80}};
  ScriptedDetector::Log log;
  track::TrackingStageParams p;
  p.working_width = 320;
  track::TrackingStage stage(std::make_unique<ScriptedDetector>(faces, 640, log), p);
  const cv::Mat image = render({640, 480}, faces);
  FrameResult last;
  for (int k = 0; k < 5; ++k) {
    FrameResult r;
    stage.process({static_cast<std::uint64_t>(k), k / 30.0, image}, r);
    if (k == 0) {
      ASSERT_EQ(r.detections.size(), 1u);
      EXPECT_EQ(r.detections[0].box, faces[0]);  // the small copy's box, scaled back
    }
    last = r;
  }
  for (const auto& s : log.sizes) EXPECT_EQ(s, cv::Size(320, 240));
  ASSERT_EQ(last.tracks.size(), 1u);
  EXPECT_EQ(last.tracks[0].state, TrackState::confirmed);
  // In frame pixels, in the reported box convention; the ellipse is the face ellipse.
  const cv::Rect2f box = track::face_box_of(faces[0], p.tracker.face_box);
  const cv::Rect2f face = track::face_box_of(faces[0], track::kJawEllipse);
  EXPECT_NEAR(last.tracks[0].box.x, box.x, 6.f);
  EXPECT_NEAR(last.tracks[0].box.width, box.width, 6.f);
  EXPECT_NEAR(last.tracks[0].ellipse.center.x, face.x + face.width / 2, 6.f);
  EXPECT_NEAR(last.tracks[0].ellipse.axes.width, face.width, 6.f);
}

TEST(TrackingStage, WithoutWorkingWidthTheDetectorSeesTheFrame) {
  const std::vector<cv::Rect2f> faces{{200, 120, 80, 80}};
  ScriptedDetector::Log log;
  track::TrackingStage stage(std::make_unique<ScriptedDetector>(faces, 640, log), track::TrackingStageParams{});
  FrameResult r;
  stage.process({0, 0.0, render({640, 480}, faces)}, r);
  ASSERT_EQ(log.sizes.size(), 1u);
  EXPECT_EQ(log.sizes[0], cv::Size(640, 480));
}

TEST(TrackingStage, RegionBudgetSearchesTheTracksInTurn) {
  const std::vector<cv::Rect2f> faces{{20, 20, 60, 60}, {240, 20, 60, 60}, {130, 150, 60, 60}};
  ScriptedDetector::Log log;
  track::TrackingStageParams p;
  p.full_detect_interval = 1000;
  p.region_detect_max_tracks = 1;
  track::TrackingStage stage(std::make_unique<ScriptedDetector>(faces, 320, log), p);
  const cv::Mat image = render({320, 240}, faces);
  for (int k = 0; k < 7; ++k) {
    FrameResult r;
    stage.process({static_cast<std::uint64_t>(k), k / 30.0, image}, r);
  }
  EXPECT_EQ(log.full_calls, (std::vector<int>{0}));
  ASSERT_EQ(log.regions.size(), 6u);
  // The face each window was put around (the one whose centre it contains, the windows being
  // far smaller than the distance between faces).
  std::vector<int> face_of;
  for (std::size_t i = 0; i < log.regions.size(); ++i) {
    ASSERT_EQ(log.regions[i].size(), 1u) << "call " << i;
    int which = -1;
    for (std::size_t f = 0; f < faces.size(); ++f)
      if (cv::Rect2f(log.regions[i][0]).contains((faces[f].tl() + faces[f].br()) * 0.5f)) which = static_cast<int>(f);
    face_of.push_back(which);
  }
  // Each face's window in turn, so no face waits more than three frames for a detection.
  EXPECT_EQ(face_of, (std::vector<int>{0, 1, 2, 0, 1, 2}));
}

namespace {

// Frames on which a region scan looked at the one track (`seeded` starts it without a detection).
std::vector<int> region_frames(const track::TrackingStageParams& p, const std::vector<cv::Rect2f>& reported,
                               const std::optional<cv::Rect2f>& seeded, int frames) {
  ScriptedDetector::Log log;
  track::TrackingStage stage(std::make_unique<ScriptedDetector>(reported, 320, log), p);
  const cv::Mat image = render({320, 240}, {{130, 90, 60, 60}});
  if (seeded) stage.seed({0, 0.0, image}, *seeded);
  std::vector<int> out;
  for (int k = 0; k < frames; ++k) {
    const std::size_t before = log.regions.size();
    FrameResult r;
    stage.process({static_cast<std::uint64_t>(k), k / 30.0, image}, r);
    if (log.regions.size() > before) out.push_back(k);
  }
  return out;
}

}  // namespace

TEST(TrackingStage, SettledTracksAreRegionScannedLessOften) {
  track::TrackingStageParams p;
  p.full_detect_interval = 1000;
  p.tracker.candidates.enabled = false;
  const std::vector<cv::Rect2f> face{{130, 90, 60, 60}};
  EXPECT_EQ(region_frames(p, face, std::nullopt, 8), (std::vector<int>{1, 2, 3, 4, 5, 6, 7}));
  p.region_detect_settled_interval = 3;
  // Detected by every scan: after its first region scan, one every third frame.
  EXPECT_EQ(region_frames(p, face, std::nullopt, 8), (std::vector<int>{1, 4, 7}));
}

TEST(TrackingStage, ATrackItsLastScanMissedIsScannedOnEveryFrame) {
  track::TrackingStageParams p;
  p.full_detect_interval = 1000;
  p.tracker.candidates.enabled = false;
  p.region_detect_settled_interval = 3;
  // The detector never reports the seeded face: the track is never settled.
  EXPECT_EQ(region_frames(p, {}, cv::Rect2f(130, 90, 60, 60), 6), (std::vector<int>{1, 2, 3, 4, 5}));
}

namespace {

// One face; a sweep's band slices report it shifted by `shift` pixels (a band edge cutting it),
// the tracks' windows at its place.
class BandCuttingDetector final : public FaceDetector {
 public:
  BandCuttingDetector(cv::Rect2f face, float shift) : face_(face), shift_(shift) {}
  std::string_view name() const override { return "band-cutting"; }
  std::vector<Detection> detect(const cv::Mat&) override { return {{face_, 0.9f}}; }
  std::vector<Detection> detect(const cv::Mat&, const std::vector<cv::Rect>&) override { return {{face_, 0.9f}}; }
  std::vector<Detection> detect(const cv::Mat& image, const std::vector<ScanSlice>& slices) override {
    const bool band = !slices.empty() && slices[0].roi.width == image.cols;
    return {{band ? face_ + cv::Point2f(shift_, 0.f) : face_, 0.9f}};
  }
  std::vector<ScanSlice> plan_sweep(cv::Size size, int) const override {
    return {{cv::Rect(0, 0, size.width, size.height / 2)}, {cv::Rect(0, size.height / 2, size.width, size.height / 2)}};
  }

 private:
  cv::Rect2f face_;
  float shift_;
};

}  // namespace

TEST(TrackingStage, AFaceASliceAndItsTracksWindowBothFindKeepsTheWindowsBox) {
  const cv::Rect2f face(130, 90, 60, 60);
  track::TrackingStageParams p;
  p.full_detect_interval = 2;
  p.full_detect_slices = 2;
  p.tracker.candidates.enabled = false;
  track::TrackingStage stage(std::make_unique<BandCuttingDetector>(face, 10.f), p);
  const cv::Mat image = render({320, 240}, {face});
  for (int k = 0; k < 3; ++k) {
    FrameResult r;
    stage.process({static_cast<std::uint64_t>(k), k / 30.0, image}, r);
    if (k == 0) continue;  // no track yet: the slice's face is all there is
    ASSERT_EQ(r.detections.size(), 1u) << "frame " << k;
    EXPECT_EQ(r.detections[0].box, face) << "frame " << k;
  }
}

TEST(TrackingStage, RejectsASettledIntervalBelowOne) {
  ScriptedDetector::Log log;
  track::TrackingStageParams p;
  p.region_detect_settled_interval = 0;
  EXPECT_THROW(track::TrackingStage(std::make_unique<ScriptedDetector>(std::vector<cv::Rect2f>{}, 320, log), p),
               std::invalid_argument);
}

TEST(TrackingStage, RejectsANegativeWorkingWidth) {
  ScriptedDetector::Log log;
  track::TrackingStageParams p;
  p.working_width = -1;
  EXPECT_THROW(track::TrackingStage(std::make_unique<ScriptedDetector>(std::vector<cv::Rect2f>{}, 320, log), p),
               std::invalid_argument);
}

TEST(TrackingStage, SlicedFullScanSpreadsOverConsecutiveFrames) {
  // One face in the top band, one in the bottom band of a 3-band sweep.
  const std::vector<cv::Rect2f> faces{{40, 10, 60, 60}, {200, 170, 60, 60}};
  ScriptedDetector::Log log;
  track::TrackingStageParams p;
  p.full_detect_interval = 10;
  p.full_detect_slices = 3;
  track::TrackingStage stage(std::make_unique<ScriptedDetector>(faces, 320, log, 3), p);
  const cv::Mat image = render({320, 240}, faces);
  FrameResult last;
  for (int k = 0; k < 14; ++k) {
    FrameResult r;
    stage.process({static_cast<std::uint64_t>(k), k / 30.0, image}, r);
    if (k == 0) {
      EXPECT_EQ(r.detections.size(), 1u) << "the first band holds one face";
    }
    last = r;
  }
  EXPECT_TRUE(log.full_calls.empty()) << "no frame scans the whole frame at once";
  // Sweep slices are single-slice calls (frames 0-2 and 10-12), the bands in order; every other
  // call is a region scan around the tracks, on every frame once a track lives, sweep frames
  // included: a slice never holds back the tracks' own scans.
  std::vector<int> sweep_calls;
  std::vector<int> band_tops;
  for (const auto& [call, slices] : log.slices)
    if (slices.size() == 1 && slices[0].roi.width == 320) {
      sweep_calls.push_back(call);
      band_tops.push_back(slices[0].roi.y);
    }
  EXPECT_EQ(band_tops, (std::vector<int>{0, 80, 160, 0, 80, 160}));
  ASSERT_EQ(sweep_calls.size(), 6u);
  EXPECT_EQ(sweep_calls[0], 0) << "frame 0: the first slice, no track yet, nothing else";
  EXPECT_EQ(sweep_calls[4] - sweep_calls[3], 2) << "a region scan beside the second sweep's first slice";
  EXPECT_EQ(sweep_calls[5] - sweep_calls[4], 2) << "and beside its second";
  EXPECT_EQ(static_cast<int>(log.slices.size()), 6 + 13) << "the six slices and a region scan on each of frames 1-13 "
                                                          "(frame 0's face is tracked from then on)";
  ASSERT_EQ(last.tracks.size(), 2u) << "both bands' faces were found and tracked";
  for (const auto& t : last.tracks) EXPECT_EQ(t.state, TrackState::confirmed);
}

TEST(TrackingStage, SweepsFollowEachOtherWhileNoTrackLives) {
  ScriptedDetector::Log log;
  track::TrackingStageParams p;
  p.full_detect_interval = 100;
  p.full_detect_slices = 2;
  track::TrackingStage stage(std::make_unique<ScriptedDetector>(std::vector<cv::Rect2f>{}, 320, log, 2), p);
  const cv::Mat image = render({320, 240}, {});
  for (int k = 0; k < 5; ++k) {
    FrameResult r;
    stage.process({static_cast<std::uint64_t>(k), k / 30.0, image}, r);
  }
  ASSERT_EQ(log.slices.size(), 5u) << "an empty scene is swept on every frame";
  std::vector<int> tops;
  for (const auto& [frame, slices] : log.slices) tops.push_back(slices.at(0).roi.y);
  EXPECT_EQ(tops, (std::vector<int>{0, 120, 0, 120, 0}));
}

TEST(TrackingStage, RegionScansAskForTheTracksSize) {
  const std::vector<cv::Rect2f> faces{{100, 80, 60, 60}};
  ScriptedDetector::Log log;
  track::TrackingStageParams p;
  p.full_detect_interval = 1000;
  p.region_size_ratio = 1.5;
  track::TrackingStage stage(std::make_unique<ScriptedDetector>(faces, 320, log), p);
  const cv::Mat image = render({320, 240}, faces);
  for (int k = 0; k < 3; ++k) {
    FrameResult r;
    stage.process({static_cast<std::uint64_t>(k), k / 30.0, image}, r);
  }
  EXPECT_EQ(log.full_calls, (std::vector<int>{0}));
  ASSERT_EQ(log.slices.size(), 2u);
  for (std::size_t i = 0; i < log.slices.size(); ++i) {
    ASSERT_EQ(log.slices[i].second.size(), 1u);
    EXPECT_NEAR(log.slices[i].second[0].min_size, 40, 1);  // 60 / 1.5
    EXPECT_NEAR(log.slices[i].second[0].max_size, 90, 1);  // 60 x 1.5
  }
  p.region_size_ratio = 0.5;
  EXPECT_THROW(track::TrackingStage(std::make_unique<ScriptedDetector>(faces, 320, log), p), std::invalid_argument);
}

TEST(TrackingStage, RegionDetectorScansOnlyWindowsTheDetectorFoundNothingInAndNeverBirths) {
  // The detector finds face A only; the permissive region detector would find A and B.
  const cv::Rect2f a{40, 80, 50, 50}, b{220, 80, 50, 50};
  ScriptedDetector::Log log, region_log;
  track::TrackingStageParams p;
  p.full_detect_interval = 1000;
  track::TrackingStage stage(std::make_unique<ScriptedDetector>(std::vector<cv::Rect2f>{a}, 320, log),
                             std::make_unique<ScriptedDetector>(std::vector<cv::Rect2f>{a, b}, 320, region_log), p);
  const cv::Mat image = render({320, 240}, {a, b});
  FrameResult r;
  for (int k = 0; k < 10; ++k) {
    r = {};
    stage.process({static_cast<std::uint64_t>(k), k / 30.0, image}, r);
  }
  EXPECT_TRUE(region_log.regions.empty()) << "A's window held a detection: no second scan";
  ASSERT_EQ(r.tracks.size(), 1u) << "B, seen only by the region detector, never starts a track";
  EXPECT_NEAR(r.tracks[0].box.x, track::face_box_of(a, p.tracker.face_box).x, 5.f);
}

TEST(TrackingStage, RegionDetectorKeepsATrackTheDetectorLosesDetected) {
  // Face A is found by the detector on its first two calls only (it births and confirms the
  // track), afterwards only by the region detector in A's window.
  const cv::Rect2f a{40, 80, 50, 50};
  ScriptedDetector::Log region_log;
  track::TrackingStageParams p;
  class FirstFramesOnly final : public FaceDetector {
   public:
    explicit FirstFramesOnly(cv::Rect2f face) : face_(face) {}
    std::string_view name() const override { return "first-frames"; }
    std::vector<Detection> detect(const cv::Mat&) override {
      return calls_++ < 2 ? std::vector<Detection>{{face_, 0.9f}} : std::vector<Detection>{};
    }
    std::vector<Detection> detect(const cv::Mat& image, const std::vector<cv::Rect>&) override { return detect(image); }

   private:
    cv::Rect2f face_;
    int calls_ = 0;
  };
  p.full_detect_interval = 1000;
  track::TrackingStage stage(std::make_unique<FirstFramesOnly>(a),
                             std::make_unique<ScriptedDetector>(std::vector<cv::Rect2f>{a}, 320, region_log), p);
  const cv::Mat image = render({320, 240}, {a});
  const double seconds = 2 * p.tracker.max_unseen_s;
  const int frames = static_cast<int>(seconds * 30);
  FrameResult r;
  for (int k = 0; k < frames; ++k) {
    r = {};
    stage.process({static_cast<std::uint64_t>(k), k / 30.0, image}, r);
  }
  EXPECT_EQ(region_log.regions.size(), static_cast<std::size_t>(frames - 2)) << "every frame after the detector lost A";
  const auto snap = stage.tracker().snapshot();
  ASSERT_EQ(snap.tracks.size(), 1u);
  EXPECT_EQ(snap.tracks[0].track.id, 1);
  EXPECT_DOUBLE_EQ(snap.tracks[0].last_detected_t, (frames - 1) / 30.0) << "the region detector's detections count";
}
