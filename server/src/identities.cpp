#include "identities.hpp"

#include <minder/server/log.hpp>
#include <minder/server/replay/replay_inputs.hpp>
#include <minder/server/sim/sim_household.hpp>
#include <minder/server/sim/sim_rig.hpp>

namespace minder::server {

Identities::Identities(const Config& config, PipelineServices& services, const std::filesystem::path& data_dir,
                       const Recording* replay) {
  EnrolmentParams ep = enrolment_params(config, services);
  ep.retrain_nice = kWorkNice;
  if (replay) {
    replayed_ = std::make_unique<ReplayIdentities>(*replay);
    MINDER_LOG(info, "replay") << "recognising with the recording's " << replayed_->gallery.size()
                               << " gallery snapshot(s); enrolments go to a throw-away gallery in " << replayed_->scratch.path().string();
  }
  const auto database = replayed_ ? replayed_->enrolment_database() : data_dir / "gallery.sqlite";
  enrolment_ = std::make_unique<Enrolment>(database, trained_, ep,
                                           [this](const core::recognize::TrainingOutcome& outcome) { on_trained(outcome); });
  sampler_ = std::make_unique<TrackSampler>(*enrolment_);
  strangers_ = std::make_unique<StrangerBook>(*enrolment_, config.recognition.strangers);
}

Identities::~Identities() = default;

std::vector<FrameProcessor::Observer> Identities::observers() {
  return {[this](const core::Frame& f, const core::FrameResult& r) { sampler_->on_frame(f, r); },
          [this](const core::Frame& f, const core::FrameResult& r) { strangers_->on_frame(f, r); }};
}

ModelFeed Identities::model_feed(PipelineServices& services) const {
  return ModelFeed{replayed_ ? replayed_->models : trained_, services.models};
}

void Identities::advance_to(std::uint64_t seq) {
  if (replayed_) replayed_->advance_to(seq);
}

void Identities::enrol_sim_household(std::shared_ptr<sim::SimRig> rig, std::function<void()> then) {
  (void)work_.try_post([this, rig = std::move(rig), then = std::move(then)] {
    try {
      const auto h = sim::enrol_household(rig->camera(), rig->robot().world(), rig->config().seed, *enrolment_,
                                           sim::friends_enrolled_in(rig->config().scenario));
      MINDER_LOG(info, "sim") << (h.enrolled ? "enrolled" : "kept") << " the household: " << h.people << " people, "
                              << h.samples << " samples";
    } catch (const std::exception& e) {
      MINDER_LOG(error, "sim") << "automatic enrolment failed: " << e.what();
    }
    then();
  });
}

void Identities::join() {
  work_.join();
  reads_.join();
}

void Identities::on_trained(const core::recognize::TrainingOutcome& o) {
  if (o.error) {
    MINDER_LOG(info, "recognition") << "no recogniser: " << *o.error;
    return;
  }
  MINDER_LOG(info, "recognition") << "retrained on " << o.model->people.size() << " people in " << o.train_ms << " ms";
  try {
    enrolment_->gallery().store_model(o.model->recognizer->serialize());
  } catch (const std::exception& e) {
    MINDER_LOG(warn, "recognition") << "model not saved: " << e.what();
  }
}

}  // namespace minder::server
