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
  // The gallery deleted or enrolled these strangers: they take no more sightings.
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

  Enrolment& enrolment_;
  Clock clock_;
  const std::unique_ptr<const core::recognize::FaceDescriber> describer_;
  mutable std::mutex mu_;
  StrangerParams params_;                    // guarded by mu_
  core::recognize::StrangerGroups groups_;   // guarded by mu_
  std::deque<std::vector<gallery::NewSample>> queue_;  // guarded by mu_
  bool busy_ = true;                         // guarded by mu_; true until the start-up load is done
  std::condition_variable_any cv_;
  std::map<int, Watch> watches_;  // perception strand only
  std::jthread worker_;           // last: starts after, and stops before, the members it uses
};

}  // namespace minder::server
