// The recognition pipeline stage. For each live track of FrameResult::tracks (filled by the
// tracking stage of the same frame) it crops and normalises the face, predicts with the
// model current at the start of the frame, feeds the track's IdentityVote and writes
// Track::identity (person, name, role, votes, share, latest distance). Occluded tracks keep
// their identity without voting; lost tracks and tracks that disappear lose their vote.
// A person the model names but the snapshot no longer lists (deleted, retraining pending)
// counts as a stranger vote.
//
// The model arrives through a shared ModelHolder (model_holder.hpp); a snapshot carries the
// people and roles with the recogniser, so a role change is seen from the next frame on.
// Not thread-safe, like every Stage: it runs on the perception strand.
#pragma once

#include <minder/core/recognize/model_holder.hpp>
#include <minder/core/recognize/vote.hpp>
#include <minder/core/stage.hpp>

#include <map>
#include <memory>

namespace minder::core::recognize {

struct RecognitionStageParams {
  VoteParams vote;
  float min_face_px = 20.f;  // tracks whose box is smaller than this on a side are not voted on
};

class RecognitionStage final : public Stage {
 public:
  RecognitionStage(std::shared_ptr<const ModelHolder> models, RecognitionStageParams params = {});

  [[nodiscard]] std::string_view name() const override { return "recognize"; }
  void process(const Frame& frame, FrameResult& result) override;

 private:
  struct Voting {
    IdentityVote vote;
    std::optional<double> distance;
  };

  std::shared_ptr<const ModelHolder> models_;
  RecognitionStageParams params_;
  std::map<int, Voting> tracks_;
};

}  // namespace minder::core::recognize
