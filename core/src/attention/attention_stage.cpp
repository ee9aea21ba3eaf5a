#include <minder/core/attention/attention_stage.hpp>

#include <minder/core/attention/dwell.hpp>
#include <minder/core/parallel.hpp>
#include <minder/core/track/face_box.hpp>
#include <minder/core/track/refresh_scheduler.hpp>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <map>
#include <stdexcept>

namespace minder::core::attention {
namespace {

struct Smoothed {
  PoseAngles angles;
  cv::Point3d nose_mm;
  double confidence = 0.0;  // of the latest fit
  Landmarks landmarks{};    // of the latest fit
};

class AttentionStage final : public Stage {
 public:
  AttentionStage(const AttentionStageParams& params, std::shared_ptr<LandmarkDetector> landmarks,
                 std::shared_ptr<ObjectRegistry> objects)
      : params_(params),
        landmarks_(std::move(landmarks)),
        objects_(std::move(objects)),
        schedule_(params.fit_budget, params.fit_interval) {
    if (!landmarks_ || !objects_) throw std::invalid_argument("attention stage needs a landmark detector and a registry");
    if (!(params_.smoothing > 0.0 && params_.smoothing <= 1.0))
      throw std::invalid_argument("attention smoothing must be in (0, 1]");
  }

  std::string_view name() const override { return "attention"; }

  void process(const Frame& frame, FrameResult& result) override {
    if (frame.image.empty()) return;
    cv::Mat grey;
    if (frame.image.channels() == 1) grey = frame.image;
    else cv::cvtColor(frame.image, grey, cv::COLOR_BGR2GRAY);

    if (params_.detect_objects && frames_++ % static_cast<std::uint64_t>(std::max(params_.detect_every, 1)) == 0)
      objects_->set_detected(detect_objects(grey, params_.objects), grey.size());
    const std::vector<TargetCandidate> candidates = target_candidates(objects_->snapshot().objects, params_.vfoa);
    const CameraIntrinsics k = params_.intrinsics.value_or(default_intrinsics(grey.size()));

    std::vector<int> alive;
    std::vector<const Track*> live;
    for (const Track& track : result.tracks) {
      if (track.state == TrackState::lost) continue;
      alive.push_back(track.id);
      live.push_back(&track);
    }
    const std::vector<int> due = schedule_.select(alive);
    std::vector<const Track*> fitted;
    for (const Track* t : live)
      if (std::find(due.begin(), due.end(), t->id) != due.end()) fitted.push_back(t);
    std::vector<std::optional<HeadPose>> poses(fitted.size());
    std::vector<std::optional<Landmarks>> points(fitted.size());
    const auto fit = [&](std::size_t i) {
      // The face ellipse's box: the fitters expect a face detector's box, not the looser Track::box.
      points[i] = landmarks_->fit(grey, track::face_region(*fitted[i]));
      if (points[i]) poses[i] = estimate_head_pose(*points[i], k);
    };
    if (landmarks_->concurrent_fit()) parallel_for_each_index(fitted.size(), fit);
    else for (std::size_t i = 0; i < fitted.size(); ++i) fit(i);
    std::vector<int> failed;  // fitted on this frame without a pose: no entry, as without a schedule
    for (std::size_t i = 0; i < fitted.size(); ++i) {
      if (poses[i]) smooth(fitted[i]->id, *poses[i], *points[i]);
      else failed.push_back(fitted[i]->id);
    }

    for (const Track* track : live) {
      const auto it = smoothed_.find(track->id);
      if (it == smoothed_.end() || std::find(failed.begin(), failed.end(), track->id) != failed.end()) continue;
      const Smoothed& s = it->second;
      TrackAttention out;
      out.track_id = track->id;
      out.yaw_deg = s.angles.yaw_deg;
      out.pitch_deg = s.angles.pitch_deg;
      out.roll_deg = s.angles.roll_deg;
      out.pose_class = classify_yaw(s.angles.yaw_deg, params_.pose_bounds);
      out.confidence = s.confidence;
      out.target = map_target({{s.nose_mm.x / 1000.0, s.nose_mm.z / 1000.0}, s.angles.yaw_deg}, candidates, params_.vfoa);
      out.dwell_ms = dwell_.update(track->id, out.target, frame.t, result.attention_events);
      if (params_.keep_landmarks) out.landmarks.assign(s.landmarks.begin(), s.landmarks.end());
      result.attention.push_back(std::move(out));
    }
    dwell_.retain(alive, frame.t, result.attention_events);
    for (auto it = smoothed_.begin(); it != smoothed_.end();)
      it = std::find(alive.begin(), alive.end(), it->first) == alive.end() ? smoothed_.erase(it) : std::next(it);
  }

 private:
  void smooth(int id, const HeadPose& pose, const Landmarks& points) {
    const cv::Vec3d nose = rotation_from_angles(pose.angles) * cv::Vec3d(face_model()[kNoseTip].x,
                                                                           face_model()[kNoseTip].y,
                                                                           face_model()[kNoseTip].z) +
                           pose.position_mm;
    const Smoothed fresh{pose.angles, cv::Point3d(nose[0], nose[1], nose[2]), pose.confidence, points};
    auto [it, inserted] = smoothed_.try_emplace(id, fresh);
    if (inserted) return;
    const double w = params_.smoothing;
    Smoothed& s = it->second;
    s.confidence = fresh.confidence;
    s.landmarks = fresh.landmarks;
    s.angles.yaw_deg += w * (fresh.angles.yaw_deg - s.angles.yaw_deg);
    s.angles.pitch_deg += w * (fresh.angles.pitch_deg - s.angles.pitch_deg);
    s.angles.roll_deg += w * (fresh.angles.roll_deg - s.angles.roll_deg);
    s.nose_mm += w * (fresh.nose_mm - s.nose_mm);
  }

  AttentionStageParams params_;
  std::shared_ptr<LandmarkDetector> landmarks_;
  std::shared_ptr<ObjectRegistry> objects_;
  std::map<int, Smoothed> smoothed_;
  DwellTracker dwell_;
  track::RefreshScheduler schedule_;
  std::uint64_t frames_ = 0;
};

}  // namespace

std::unique_ptr<Stage> make_attention_stage(const AttentionStageParams& params, std::shared_ptr<LandmarkDetector> landmarks,
                                            std::shared_ptr<ObjectRegistry> objects) {
  return std::make_unique<AttentionStage>(params, std::move(landmarks), std::move(objects));
}

}  // namespace minder::core::attention
