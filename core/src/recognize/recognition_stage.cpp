#include <minder/core/recognize/recognition_stage.hpp>

#include <minder/core/parallel.hpp>
#include <minder/core/recognize/eye_finder.hpp>
#include <minder/core/track/face_box.hpp>

#include <algorithm>
#include <set>
#include <vector>
#include <stdexcept>

namespace minder::core::recognize {

RecognitionStage::RecognitionStage(std::shared_ptr<const ModelHolder> models, RecognitionStageParams params,
                                   std::shared_ptr<attention::LandmarkDetector> landmarks)
    : models_(std::move(models)),
      params_(params),
      landmarks_(std::move(landmarks)),
      align_schedule_(std::max(0, params.align_budget), std::max(1, params.align_interval)) {
  if (!models_) throw std::invalid_argument("recognition stage needs a model holder");
  if (params_.align_interval < 1) throw std::invalid_argument("recognition stage: align_interval must be >= 1");
  if (params_.align_budget < 0) throw std::invalid_argument("recognition stage: align_budget must be >= 0");
  IdentityVote check(params_.vote);  // rejects a bad vote configuration at construction
}

// Fitting landmarks costs a few milliseconds per face, recognition runs on every frame: the
// eyes are refitted now and then and carried along with the box in between, which follows the
// face closely enough over a few frames.
std::optional<EyeCentres> RecognitionStage::eyes_for(const Frame& frame, const Track& track, Voting& state,
                                                     bool fit) {
  const cv::Rect2f face = core::track::face_region(track);
  if (fit) {
    const auto eyes = find_eyes(frame.image, face, *landmarks_);
    state.eyes_in_box = eyes ? std::optional(eyes_in_box(*eyes, face)) : std::nullopt;
    state.fitted = true;
  }
  if (!state.eyes_in_box) return std::nullopt;
  return eyes_from_box(*state.eyes_in_box, face);
}

void RecognitionStage::process(const Frame& frame, FrameResult& result) {
  const auto model = models_->load();  // one snapshot for the whole frame
  std::set<int> alive;
  std::vector<Track*> live;
  std::vector<Voting*> states;  // states[i] is live[i]'s
  for (Track& track : result.tracks) {
    if (track.state == TrackState::lost) continue;
    alive.insert(track.id);
    live.push_back(&track);
    states.push_back(
        &tracks_.try_emplace(track.id, Voting{IdentityVote(params_.vote), std::nullopt, std::nullopt, false})
             .first->second);
  }
  const auto visible = [&](const Track& track) {
    const cv::Rect2f face = core::track::face_region(track);
    return track.state != TrackState::occluded && !frame.image.empty() && face.width >= params_.min_face_px &&
           face.height >= params_.min_face_px;
  };
  // Each face's crop, normalisation and match read the shared frame and the immutable model and
  // write only their own slot (and their track's eye state), so faces run in parallel; the votes
  // are then cast in track order, the same for any number of threads.
  const bool aligning = model->recognizer && model->recognizer->normalize().align_eyes && landmarks_;
  // fit[i]: live[i]'s eyes are fitted on this frame; waiting[i]: it has never been fitted and is
  // not now, so it is not voted on.
  std::vector<char> fit(live.size(), 0), waiting(live.size(), 0);
  if (aligning) {
    std::vector<int> ids;
    for (const Track* t : live)
      if (visible(*t)) ids.push_back(t->id);
    const std::vector<int> chosen = align_schedule_.select(ids);
    for (std::size_t i = 0; i < live.size(); ++i) {
      fit[i] = std::find(chosen.begin(), chosen.end(), live[i]->id) != chosen.end();
      waiting[i] = !fit[i] && !states[i]->fitted;
    }
  }
  std::vector<std::optional<Match>> matches(live.size());
  if (model->recognizer)
    parallel_for_each_index(live.size(), [&](std::size_t i) {
      if (!visible(*live[i]) || waiting[i]) return;
      const NormalizeParams& np = model->recognizer->normalize();
      const auto eyes = aligning ? eyes_for(frame, *live[i], *states[i], fit[i] != 0) : std::nullopt;
      // The face ellipse's box, not the looser reported box: the crops the models were trained
      // and enrolled on are face boxes (detector boxes, track_sampler's face regions).
      matches[i] = model->recognizer->predict(normalize_face(frame.image, core::track::face_region(*live[i]), eyes, np));
    });
  for (std::size_t i = 0; i < live.size(); ++i) {
    Track& track = *live[i];
    Voting& state = *states[i];
    if (visible(track) && !waiting[i]) {
      std::optional<std::int64_t> who;
      state.latest = matches[i];
      if (const auto& m = matches[i])
        if (m->label && model->people.count(*m->label)) who = *m->label;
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
    id.dissent = state.vote.dissent();
    if (const auto& m = state.latest) {
      id.distance = m->distance;
      id.threshold = m->threshold;
      if (m->next_distance) id.margin = *m->next_distance - m->distance;
      id.verdict = m->label ? MatchVerdict::named : m->nearer_background() ? MatchVerdict::nearer_stranger
                                                                           : MatchVerdict::beyond_threshold;
    }
    track.identity = std::move(id);
  }
  std::erase_if(tracks_, [&](const auto& kv) { return !alive.count(kv.first); });
}

}  // namespace minder::core::recognize
