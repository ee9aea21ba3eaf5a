// The recognition pipeline stage. For each live track of FrameResult::tracks (filled by the
// tracking stage of the same frame) it crops and normalises the face, predicts with the
// model current at the start of the frame, feeds the track's IdentityVote and writes
// Track::identity (person, name, role, votes, share, and why the latest match decided as it did:
// distance, threshold, margin to the next person, verdict). Occluded tracks keep
// their identity without voting; lost tracks and tracks that disappear lose their vote.
// A person the model names but the snapshot no longer lists (deleted, retraining pending)
// counts as a stranger vote.
//
// Eye alignment: when the current model was trained on eye-aligned crops
// (NormalizeParams::align_eyes) and the stage has a landmark detector, a track's eyes are fitted
// (find_eyes) when it is new and then every `align_interval` frames; in between they move with the
// track's box (kept as fractions of it). A track whose fit fails is cropped from its box. At most
// `align_budget` tracks are fitted on one frame (0 = no limit), new tracks first, then the
// longest waiting (track::RefreshScheduler), so the fits' cost per frame is bounded however many
// faces are in view; a new track waiting for its first fit is not voted on (a crop from its box
// would be matched against eye-aligned training crops).
//
// The model arrives through a shared ModelHolder (model_holder.hpp); a snapshot carries the
// people and roles with the recogniser, so a role change is seen from the next frame on.
// The faces of one frame are normalised and matched in parallel on OpenCV's pool
// (parallel_for_each_index); votes are cast in track order, so results do not depend on the
// thread count. Not thread-safe, like every Stage: it runs on the perception strand.
#pragma once

#include <minder/core/attention/landmark_detector.hpp>
#include <minder/core/recognize/model_holder.hpp>
#include <minder/core/recognize/normalize.hpp>
#include <minder/core/recognize/recognizer.hpp>
#include <minder/core/recognize/vote.hpp>
#include <minder/core/stage.hpp>
#include <minder/core/track/refresh_scheduler.hpp>

#include <map>
#include <memory>

namespace minder::core::recognize {

struct RecognitionStageParams {
  VoteParams vote;
  float min_face_px = 20.f;  // tracks whose box is smaller than this on a side are not voted on
  int align_interval = 5;    // frames between two landmark fits of one track (>= 1)
  int align_budget = 0;      // tracks fitted per frame (>= 0; 0 = every track that is due)

  bool operator==(const RecognitionStageParams&) const = default;
};

class RecognitionStage final : public Stage {
 public:
  // `landmarks` may be null (no alignment); it must allow concurrent fits if others share it.
  RecognitionStage(std::shared_ptr<const ModelHolder> models, RecognitionStageParams params = {},
                   std::shared_ptr<attention::LandmarkDetector> landmarks = nullptr);

  [[nodiscard]] std::string_view name() const override { return "recognize"; }
  void process(const Frame& frame, FrameResult& result) override;

 private:
  struct Voting {
    IdentityVote vote;
    std::optional<Match> latest;            // the latest match of this track's face
    std::optional<EyeCentres> eyes_in_box;  // the last fit's eyes as fractions of the box
    bool fitted = false;                    // a fit was tried (it may have failed)
  };

  // The eyes for this frame's crop: fitted now when `fit`, else carried with the box.
  [[nodiscard]] std::optional<EyeCentres> eyes_for(const Frame& frame, const Track& track, Voting& state, bool fit);

  std::shared_ptr<const ModelHolder> models_;
  RecognitionStageParams params_;
  std::shared_ptr<attention::LandmarkDetector> landmarks_;
  std::map<int, Voting> tracks_;
  track::RefreshScheduler align_schedule_;  // which visible tracks get an eye fit this frame
};

}  // namespace minder::core::recognize
