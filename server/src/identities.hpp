// Identities — minderd's gallery side: the enrolment (retraining after every change, each new
// model stored in the gallery), the track sampler and the stranger book that see every processed
// frame, and the two background queues the gallery's work and its reads run on. With --replay it
// recognises with the recording's gallery snapshots, and enrolments go to a throw-away gallery.
//
// The gallery's work (the people and stranger routes' changes and uploads, the simulated
// household's enrolment) runs on a thread of its own below the frame path's priority, and so off
// the perception pool; its reads (cheap SQLite queries) on another at normal priority, so a
// reader never waits behind uploads. Their bound answers bursts with 503.
//
// Thread-safety: as Enrolment, TrackSampler and StrangerBook each state; observers() run on the
// perception strand, advance_to() too.
#pragma once

#include <minder/core/pipeline.hpp>
#include <minder/server/background_queue.hpp>
#include <minder/server/config/config.hpp>
#include <minder/server/enrolment.hpp>
#include <minder/server/frame_processor.hpp>
#include <minder/server/pipeline_factory.hpp>
#include <minder/server/strangers/stranger_book.hpp>
#include <minder/server/track_sampler.hpp>

#include <filesystem>
#include <functional>
#include <memory>
#include <vector>

namespace minder::server {

struct Recording;
struct ReplayIdentities;

namespace sim {
class SimRig;
}

class Identities {
 public:
  // The gallery in `data_dir`, or with `replay` the recording's. Throws what Enrolment throws.
  Identities(const Config& config, PipelineServices& services, const std::filesystem::path& data_dir,
             const Recording* replay);
  ~Identities();
  Identities(const Identities&) = delete;
  Identities& operator=(const Identities&) = delete;

  [[nodiscard]] Enrolment& enrolment() { return *enrolment_; }
  [[nodiscard]] TrackSampler& sampler() { return *sampler_; }
  [[nodiscard]] StrangerBook& strangers() { return *strangers_; }
  [[nodiscard]] BackgroundQueue& work() { return work_; }
  [[nodiscard]] BackgroundQueue& reads() { return reads_; }

  // What the frame processor is given: the sampler and the stranger book see every frame, and the
  // models it recognises with (the retrainer's, or a replay's recorded snapshots) reach
  // `services.models` between frames.
  [[nodiscard]] std::vector<FrameProcessor::Observer> observers();
  [[nodiscard]] ModelFeed model_feed(PipelineServices& services) const;
  // A replay's recorded gallery as of frame `seq` (nothing live).
  void advance_to(std::uint64_t seq);

  // The simulated household (the master and friends) enrolled from rendered views, off the frame
  // path on the gallery's queue like any upload; `then` runs after it, enrolled or not. The queue
  // is empty at start-up, so the job is taken.
  void enrol_sim_household(std::shared_ptr<sim::SimRig> rig, std::function<void()> then);

  // Waits for the queues' jobs and stops their threads; before anything their jobs use goes.
  void join();

 private:
  void on_trained(const core::recognize::TrainingOutcome& outcome);

  // Where the retrainer stores; the processor hands each new model to services.models between
  // frames (a replay's processor reads the recording's models instead).
  std::shared_ptr<core::recognize::ModelHolder> trained_ = std::make_shared<core::recognize::ModelHolder>();
  std::unique_ptr<ReplayIdentities> replayed_;  // --replay only; its gallery directory outlives the enrolment
  std::unique_ptr<Enrolment> enrolment_;
  std::unique_ptr<TrackSampler> sampler_;
  std::unique_ptr<StrangerBook> strangers_;  // after the enrolment it writes to: destroyed first
  static constexpr std::size_t kQueueCapacity = 32;
  static constexpr int kWorkNice = 10;  // retraining runs at this nice value too
  // After everything their jobs use, so they are joined first.
  BackgroundQueue work_{kQueueCapacity, kWorkNice};
  BackgroundQueue reads_{kQueueCapacity, 0};
};

}  // namespace minder::server
