// Strangers the robot keeps seeing, grouped into anonymous people in the gallery
// (recognition.strangers; off unless enabled).
//
// Perception strand (on_frame): a live track whose vote window is full without naming anyone
// (the recogniser said stranger, or there is no recogniser) is one sighting. Every
// TrackSampler::kStride-th frame its face is checked and cropped as an enrolment sample would be
// (Enrolment::crop_from_frame); with `crops_per_sighting` good crops the sighting is queued and
// that track is done. A track that turns out to be someone drops its crops.
//
// Worker thread: each sighting's crops are described (face_descriptor.hpp) and averaged, then
// grouped (stranger_groups.hpp): the nearest stranger within max_distance gets the sighting
// (times_seen + 1, last_seen, centroid, thumbnails), otherwise a new stranger is created. The
// crops are the thumbnails, the newest `thumbnails_per_stranger` kept. Retention: strangers not
// seen for `retention_days` are deleted when the book starts and then every kPurgeInterval, on
// the same thread. The queue holds kMaxQueued sightings; more are dropped, with a warning.
//
// Impostors: while enabled, the thumbnails of the kMaxImpostorStrangers most recently seen
// strangers are the enrolment's kept seen strangers (Enrolment::set_seen_strangers, SeenSource::
// kept), so every retraining learns them as background people and the robot refuses them more
// firmly. They are re-read from the gallery on the worker thread after every stored sighting,
// purge and start-up, and the model retrains (Retrainer: off the I/O and frame threads, the
// latest request wins). forget() drops a stranger's faces at once, before it returns, and
// retrains (it runs where the gallery was changed, the gallery work queue); set_params() switching
// the book off empties the set at once and leaves the retraining to the worker, as it may run on
// an I/O thread.
//
// Thread-safety: on_frame() from the perception strand only; every other member from any thread.
// The destructor stops the worker after the sighting it is storing.
#pragma once

#include <minder/core/recognize/face_descriptor.hpp>
#include <minder/core/recognize/stranger_groups.hpp>
#include <minder/core/types.hpp>
#include <minder/server/enrolment.hpp>
#include <minder/server/strangers/stranger_params.hpp>

#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <map>
#include <mutex>
#include <thread>
#include <vector>

namespace minder::server {

class StrangerBook {
 public:
  using Clock = std::function<std::chrono::system_clock::time_point()>;
  static constexpr std::size_t kMaxQueued = 16;
  static constexpr std::chrono::minutes kPurgeInterval{60};
  // Bounds the impostor set: with thumbnails_per_stranger crops each, a few hundred faces
  // beside the cohort, which keeps a retraining well under a second.
  static constexpr int kMaxImpostorStrangers = 50;

  StrangerBook(Enrolment& enrolment, StrangerParams params, Clock clock = std::chrono::system_clock::now);
  ~StrangerBook();
  StrangerBook(const StrangerBook&) = delete;
  StrangerBook& operator=(const StrangerBook&) = delete;

  void on_frame(const core::Frame& frame, const core::FrameResult& result);

  // One sighting of normalised crops with their thumbnails (what on_frame queues); for tests and
  // tools that feed faces without a camera. Returns false when the queue is full.
  bool submit(std::vector<gallery::NewSample> crops);
  void set_params(const StrangerParams& params);
  [[nodiscard]] StrangerParams params() const;
  // The gallery deleted or enrolled these strangers: they take no more sightings and leave the
  // impostor set (the model retrains without them).
  void forget(const std::vector<std::int64_t>& ids);
  // Deletes the strangers past the retention period now; their ids.
  std::vector<std::int64_t> purge_expired();
  // Blocks until the queue is empty and no sighting is being stored (tests, shutdown).
  void wait_idle();

 private:
  struct Watch {
    int frames = 0;
    bool done = false;
    std::vector<gallery::NewSample> crops;
  };

  void run(const std::stop_token& stop);
  void store(const std::vector<gallery::NewSample>& crops);
  // Re-reads the impostor faces from the gallery and hands them to the enrolment (worker thread).
  void refresh_impostors();
  // Hands impostors_ (nothing while disabled) to the enrolment; true when the model must retrain.
  bool push_impostors_locked();

  Enrolment& enrolment_;
  Clock clock_;
  const std::unique_ptr<const core::recognize::FaceDescriber> describer_;
  mutable std::mutex mu_;
  StrangerParams params_;                    // guarded by mu_
  core::recognize::StrangerGroups groups_;   // guarded by mu_
  std::deque<std::vector<gallery::NewSample>> queue_;  // guarded by mu_
  std::vector<core::recognize::LabelledFace> impostors_;  // guarded by mu_; labels are stranger ids
  bool impostors_pushed_ = false;            // guarded by mu_; the enrolment holds some of them
  bool retrain_due_ = false;                 // guarded by mu_; set_params changed the set: the worker retrains
  bool busy_ = true;                         // guarded by mu_; true until the start-up load is done
  std::condition_variable_any cv_;
  std::map<int, Watch> watches_;  // perception strand only
  std::jthread worker_;           // last: starts after, and stops before, the members it uses
};

}  // namespace minder::server
