#include <minder/core/recognize/retrainer.hpp>

#include <minder/core/thread_priority.hpp>

#include <chrono>
#include <set>

namespace minder::core::recognize {

Retrainer::Retrainer(std::shared_ptr<ModelHolder> holder, RecognizerParams params, Callback on_trained, int worker_nice)
    : holder_(std::move(holder)),
      params_(std::move(params)),
      on_trained_(std::move(on_trained)),
      worker_([this, worker_nice](std::stop_token stop) { run(stop, worker_nice); }) {}

Retrainer::~Retrainer() {
  worker_.request_stop();
  cv_.notify_all();
}

void Retrainer::submit(TrainingJob job) {
  {
    std::lock_guard lk(mu_);
    pending_ = std::move(job);
  }
  cv_.notify_all();
}

void Retrainer::wait_idle() {
  std::unique_lock lk(mu_);
  cv_.wait(lk, [this] { return !pending_ && !busy_; });
}

void Retrainer::run(const std::stop_token& stop, int nice) {
  (void)lower_this_thread_priority(nice);  // best effort: at the old priority it still trains
  for (;;) {
    TrainingJob job;
    {
      std::unique_lock lk(mu_);
      if (!cv_.wait(lk, stop, [this] { return pending_.has_value(); })) return;
      job = std::move(*pending_);
      pending_.reset();
      busy_ = true;
    }
    TrainingOutcome out;
    auto model = std::make_shared<RecognitionModel>();
    model->people = std::move(job.people);
    std::set<int> classes;
    for (const auto& f : job.faces) classes.insert(f.label);
    const auto t0 = std::chrono::steady_clock::now();
    if (classes.empty()) {
      out.error = "nobody has samples";
    } else if (classes.size() < 2 && job.background.empty()) {
      out.error = "recognising a single person needs a background cohort (recognition.cohort)";
    } else {
      try {
        model->recognizer = Recognizer::train(params_, job.faces, job.background);
      } catch (const std::exception& e) {
        out.error = e.what();
      }
    }
    out.train_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    out.model = model;
    holder_->store(model);
    if (on_trained_) on_trained_(out);
    {
      std::lock_guard lk(mu_);
      busy_ = false;
    }
    cv_.notify_all();
  }
}

}  // namespace minder::core::recognize
