#include <minder/server/strangers/stranger_book.hpp>

#include <minder/server/log.hpp>
#include <minder/server/track_sampler.hpp>

#include <minder/core/track/face_box.hpp>

#include <algorithm>
#include <set>
#include <utility>

namespace minder::server {

namespace rec = core::recognize;

StrangerBook::StrangerBook(Enrolment& enrolment, StrangerParams params, Clock clock)
    : enrolment_(enrolment),
      clock_(std::move(clock)),
      describer_(rec::make_lbp_describer()),
      params_(params),
      groups_(params.grouping),
      worker_([this](const std::stop_token& stop) { run(stop); }) {}

StrangerBook::~StrangerBook() {
  worker_.request_stop();
  cv_.notify_all();
}

// ---- perception strand ------------------------------------------------------------------------

void StrangerBook::on_frame(const core::Frame& frame, const core::FrameResult& result) {
  const StrangerParams p = params();
  std::set<int> alive;
  for (const auto& track : result.tracks) {
    if (track.state == core::TrackState::lost) continue;
    alive.insert(track.id);
    if (!p.enabled) continue;
    Watch& w = watches_[track.id];
    if (w.done) continue;
    if (track.identity.person_id || track.identity.window < p.vote_window) {
      // Not (or no longer) a settled stranger: what was gathered may show someone else.
      w.crops.clear();
      continue;
    }
    if (track.state == core::TrackState::occluded || w.frames++ % TrackSampler::kStride != 0) continue;
    const cv::Rect2f region = core::track::face_region(track);
    auto crop = enrolment_.crop_from_frame(frame.image, region);
    if (auto* face = std::get_if<cv::Mat>(&crop))
      w.crops.push_back(sample_from_frame(frame.image, region, *face, "stranger-track:" + std::to_string(track.id)));
    if (static_cast<int>(w.crops.size()) >= p.crops_per_sighting) {
      submit(std::move(w.crops));
      w.crops.clear();
      w.done = true;
    }
  }
  std::erase_if(watches_, [&](const auto& kv) { return !alive.count(kv.first); });
}

// ---- any thread -------------------------------------------------------------------------------

bool StrangerBook::submit(std::vector<gallery::NewSample> crops) {
  if (crops.empty()) return true;
  {
    std::lock_guard lk(mu_);
    if (queue_.size() >= kMaxQueued) {
      MINDER_LOG(warn, "strangers") << "a sighting was dropped: " << kMaxQueued << " are waiting to be stored";
      return false;
    }
    queue_.push_back(std::move(crops));
  }
  cv_.notify_all();
  return true;
}

void StrangerBook::set_params(const StrangerParams& params) {
  {
    std::lock_guard lk(mu_);
    rec::StrangerGroups regrouped(params.grouping, groups_.groups());  // throws before anything changes
    groups_ = std::move(regrouped);
    const bool switched = params.enabled != params_.enabled;
    params_ = params;
    // The set changes here, in memory; the retraining reads the gallery, so the worker runs it.
    if (switched && push_impostors_locked()) retrain_due_ = true;
  }
  cv_.notify_all();
}

StrangerParams StrangerBook::params() const {
  std::lock_guard lk(mu_);
  return params_;
}

void StrangerBook::forget(const std::vector<std::int64_t>& ids) {
  bool retrain = false;
  {
    std::lock_guard lk(mu_);
    for (const auto id : ids) groups_.remove(id);
    const auto dropped = std::erase_if(impostors_, [&](const rec::LabelledFace& f) {
      return std::find(ids.begin(), ids.end(), f.label) != ids.end();
    });
    if (dropped > 0) retrain = push_impostors_locked();
  }
  if (retrain) enrolment_.retrain();
}

bool StrangerBook::push_impostors_locked() {
  auto faces = params_.enabled ? impostors_ : std::vector<rec::LabelledFace>{};
  if (faces.empty() && !impostors_pushed_) return false;  // the enrolment holds none already
  impostors_pushed_ = !faces.empty();
  enrolment_.set_seen_strangers(std::move(faces), Enrolment::SeenSource::kept);
  return true;
}

void StrangerBook::refresh_impostors() {
  auto faces = enrolment_.gallery().stranger_faces(kMaxImpostorStrangers);
  bool retrain = false;
  {
    std::lock_guard lk(mu_);
    // A stranger forgotten while the gallery was read stays forgotten.
    std::erase_if(faces, [this](const rec::LabelledFace& f) { return !groups_.groups().count(f.label); });
    impostors_ = std::move(faces);
    retrain = push_impostors_locked();
  }
  if (retrain) enrolment_.retrain();
}

std::vector<std::int64_t> StrangerBook::purge_expired() {
  const auto days = params().retention_days;
  auto ids = enrolment_.gallery().purge_strangers(clock_() - days_duration(days));
  forget(ids);
  if (!ids.empty()) MINDER_LOG(info, "strangers") << "retention: deleted " << ids.size() << " stranger(s) not seen for " << days << " days";
  return ids;
}

void StrangerBook::wait_idle() {
  std::unique_lock lk(mu_);
  cv_.wait(lk, [this] { return queue_.empty() && !busy_ && !retrain_due_; });
}

// ---- worker -----------------------------------------------------------------------------------

void StrangerBook::run(const std::stop_token& stop) {
  try {
    purge_expired();
    auto loaded = enrolment_.gallery().stranger_groups();
    {
      std::lock_guard lk(mu_);
      groups_ = rec::StrangerGroups(params_.grouping, std::move(loaded));
    }
    refresh_impostors();
  } catch (const std::exception& e) {
    MINDER_LOG(error, "strangers") << "cannot read the strangers: " << e.what();
  }
  auto next_purge = std::chrono::steady_clock::now() + kPurgeInterval;
  std::unique_lock lk(mu_);
  busy_ = false;  // the start-up purge and load are done
  cv_.notify_all();
  while (!stop.stop_requested()) {
    cv_.wait_until(lk, stop, next_purge, [this] { return !queue_.empty() || retrain_due_; });
    if (stop.stop_requested()) break;
    const bool purge_due = std::chrono::steady_clock::now() >= next_purge;
    const bool retrain = std::exchange(retrain_due_, false);
    std::vector<gallery::NewSample> crops;
    if (!queue_.empty()) {
      crops = std::move(queue_.front());
      queue_.pop_front();
    }
    busy_ = true;
    lk.unlock();
    try {
      if (purge_due) purge_expired();
      if (!crops.empty()) store(crops);
      if (purge_due || !crops.empty()) refresh_impostors();
      if (retrain) enrolment_.retrain();
    } catch (const std::exception& e) {
      MINDER_LOG(warn, "strangers") << "sighting not stored: " << e.what();
    }
    if (purge_due) next_purge = std::chrono::steady_clock::now() + kPurgeInterval;
    lk.lock();
    busy_ = false;
    cv_.notify_all();
  }
}

void StrangerBook::store(const std::vector<gallery::NewSample>& crops) {
  rec::StrangerGroup sighting{describer_->describe(crops.front().crop), 1};
  for (std::size_t i = 1; i < crops.size(); ++i) sighting = rec::merged(sighting, describer_->describe(crops[i].crop));
  std::optional<rec::GroupMatch> match;
  std::optional<rec::StrangerGroup> updated;
  StrangerParams p;
  {
    std::lock_guard lk(mu_);
    p = params_;
    match = groups_.match(sighting.centroid);
    // A sighting counts as one member, whatever number of crops it averaged.
    if (match) updated = rec::merged(groups_.groups().at(match->id), sighting.centroid);
  }
  auto& gallery = enrolment_.gallery();
  const auto seen = clock_();
  if (match) {
    try {
      gallery.add_sighting(match->id, {*updated, seen, crops}, p.thumbnails_per_stranger);
      std::lock_guard lk(mu_);
      if (groups_.groups().count(match->id)) groups_.absorb(match->id, sighting.centroid);
      return;
    } catch (const gallery::GalleryError& e) {
      if (e.kind != gallery::GalleryError::Kind::not_found) throw;
      forget({match->id});  // deleted meanwhile: this face starts a stranger of its own
    }
  }
  const auto created = gallery.create_stranger({rec::StrangerGroup{sighting.centroid, 1}, seen, crops}, p.max_strangers, p.thumbnails_per_stranger);
  std::lock_guard lk(mu_);
  groups_.add(created.stranger.id, sighting.centroid);
  for (const auto id : created.evicted) groups_.remove(id);
}

}  // namespace minder::server
