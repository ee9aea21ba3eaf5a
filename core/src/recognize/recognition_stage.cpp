#include <minder/core/recognize/recognition_stage.hpp>

#include <minder/core/recognize/normalize.hpp>

#include <set>
#include <stdexcept>

namespace minder::core::recognize {

RecognitionStage::RecognitionStage(std::shared_ptr<const ModelHolder> models, RecognitionStageParams params)
    : models_(std::move(models)), params_(params) {
  if (!models_) throw std::invalid_argument("recognition stage needs a model holder");
  IdentityVote check(params_.vote);  // rejects a bad vote configuration at construction
}

void RecognitionStage::process(const Frame& frame, FrameResult& result) {
  const auto model = models_->load();  // one snapshot for the whole frame
  std::set<int> alive;
  for (Track& track : result.tracks) {
    if (track.state == TrackState::lost) continue;
    alive.insert(track.id);
    const auto it = tracks_.try_emplace(track.id, Voting{IdentityVote(params_.vote), std::nullopt}).first;
    Voting& state = it->second;
    const bool visible = track.state != TrackState::occluded && !frame.image.empty() &&
                         track.box.width >= params_.min_face_px && track.box.height >= params_.min_face_px;
    if (visible) {
      std::optional<std::int64_t> who;
      state.distance.reset();
      if (model->recognizer) {
        const cv::Mat face = normalize_face(frame.image, track.box, std::nullopt, model->recognizer->normalize());
        const Match m = model->recognizer->predict(face);
        state.distance = m.distance;
        if (m.label && model->people.count(*m.label)) who = *m.label;
      }
      state.vote.add(who);
    }
    Identity id;
    id.person_id = state.vote.current();
    if (id.person_id) {
      const auto p = model->people.find(*id.person_id);
      if (p == model->people.end()) {
        id.person_id.reset();
      } else {
        id.name = p->second.name;
        id.role = p->second.role;
      }
    }
    id.votes = state.vote.votes();
    id.window = state.vote.cast();
    id.share = state.vote.share();
    id.distance = state.distance;
    track.identity = std::move(id);
  }
  std::erase_if(tracks_, [&](const auto& kv) { return !alive.count(kv.first); });
}

}  // namespace minder::core::recognize
