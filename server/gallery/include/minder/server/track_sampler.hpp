// Collecting enrolment crops from a live track over the next frames
// (POST /api/v1/people/{id}/samples/from-track).
//
// A request asks for `count` good crops of one track. On every processed frame the perception
// strand offers the frame; every `stride`-th frame in which the track is present, its box is
// checked and normalised by Enrolment::crop_from_frame (a rejected crop is skipped, not fatal).
// The request finishes — its callback runs, on the perception strand — when it has `count`
// crops, or fails when the track has been absent for `lost_after` seconds of frame time or the
// request is older than `timeout` seconds of frame time.
//
// Thread-safety: request() from any thread; on_frame() from the perception strand only.
#pragma once

#include <minder/core/types.hpp>
#include <minder/server/enrolment.hpp>

#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace minder::server {

// A sample from a live frame: `crop` (normalised) with the frame's `region` as its PNG image.
[[nodiscard]] gallery::NewSample sample_from_frame(const cv::Mat& image, const cv::Rect2f& region, cv::Mat crop,
                                                   std::string source);

class TrackSampler {
 public:
  struct Outcome {
    std::vector<gallery::NewSample> samples;  // `count` crops, when it succeeded
    std::optional<Rejection> error;           // why it did not
  };
  using Done = std::function<void(Outcome)>;

  explicit TrackSampler(const Enrolment& enrolment) : enrolment_(enrolment) {}

  void request(int track_id, int count, Done done);
  void on_frame(const core::Frame& frame, const core::FrameResult& result);

  static constexpr int kStride = 2;
  static constexpr double kLostAfterS = 2.0;
  static constexpr double kTimeoutS = 20.0;

 private:
  struct Pending {
    int track_id;
    int count;
    Done done;
    std::optional<double> started_t;
    double last_seen_t = 0;
    int frames_seen = 0;
    std::vector<gallery::NewSample> samples;
  };

  const Enrolment& enrolment_;
  std::mutex mutex_;
  std::vector<Pending> incoming_;  // guarded by mutex_
  std::vector<Pending> pending_;   // perception strand only
};

}  // namespace minder::server
