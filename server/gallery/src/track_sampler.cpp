#include <minder/server/track_sampler.hpp>

#include <minder/core/track/face_box.hpp>

#include <opencv2/imgcodecs.hpp>

namespace minder::server {

gallery::NewSample sample_from_frame(const cv::Mat& image, const cv::Rect2f& region, cv::Mat crop, std::string source) {
  gallery::NewSample s;
  std::vector<uchar> png;
  const cv::Rect r = cv::Rect(region) & cv::Rect(0, 0, image.cols, image.rows);
  cv::imencode(".png", image(r), png);
  s.image.assign(png.begin(), png.end());
  s.content_type = "image/png";
  s.crop = std::move(crop);
  s.source = std::move(source);
  return s;
}

void TrackSampler::request(int track_id, int count, Done done) {
  std::lock_guard lock(mutex_);
  incoming_.push_back({track_id, count, std::move(done), std::nullopt, 0, 0, {}});
}

void TrackSampler::on_frame(const core::Frame& frame, const core::FrameResult& result) {
  {
    std::lock_guard lock(mutex_);
    for (auto& p : incoming_) pending_.push_back(std::move(p));
    incoming_.clear();
  }
  for (auto it = pending_.begin(); it != pending_.end();) {
    Pending& p = *it;
    if (!p.started_t) p.started_t = p.last_seen_t = result.t;
    const core::Track* track = nullptr;
    for (const auto& t : result.tracks)
      if (t.id == p.track_id && t.state != core::TrackState::lost) track = &t;
    if (track) {
      p.last_seen_t = result.t;
      // Every other frame, so the samples are not near-copies of one another.
      if (p.frames_seen++ % kStride == 0) {
        // The face ellipse's box, the face itself like a photo's detector box (Track::box is looser).
        const cv::Rect2f region = core::track::face_region(*track);
        auto crop = enrolment_.crop_from_frame(frame.image, region);
        if (auto* face = std::get_if<cv::Mat>(&crop))
          p.samples.push_back(sample_from_frame(frame.image, region, *face, "track:" + std::to_string(p.track_id)));
      }
    }
    std::optional<Outcome> finished;
    if (static_cast<int>(p.samples.size()) >= p.count) {
      finished = Outcome{std::move(p.samples), std::nullopt};
    } else if (result.t - p.last_seen_t > kLostAfterS) {
      finished = Outcome{{}, Rejection{"track_lost", "track " + std::to_string(p.track_id) + " is not in view"}};
    } else if (result.t - *p.started_t > kTimeoutS) {
      finished = Outcome{{}, Rejection{"timeout", "only " + std::to_string(p.samples.size()) + " of " +
                                                      std::to_string(p.count) + " good crops in " +
                                                      std::to_string(static_cast<int>(kTimeoutS)) + " s"}};
    }
    if (finished) {
      Done done = std::move(p.done);
      it = pending_.erase(it);
      done(std::move(*finished));
    } else {
      ++it;
    }
  }
}

}  // namespace minder::server
