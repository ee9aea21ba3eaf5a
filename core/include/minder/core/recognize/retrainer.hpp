// Retraining off the frame path. submit() hands a training job to a worker thread and
// returns at once; when training succeeds the new RecognitionModel is stored in the
// ModelHolder in one atomic swap. Jobs are latest-wins: a job submitted while another is
// training replaces any job still waiting (the gallery changed again, only its newest state
// matters). A job without samples, with one person and no background cohort, or whose training
// fails, stores a model without recogniser (everyone is a stranger) and reports the reason.
//
// The worker runs at the nice value given (0: the creator's priority, unless that is lower), so
// that training yields the CPU to the frame path.
//
// Thread-safety: submit() and wait_idle() may be called from any thread. The callback runs on
// the worker thread. The destructor finishes the running job and drops waiting ones.
#pragma once

#include <minder/core/recognize/model_holder.hpp>

#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace minder::core::recognize {

struct TrainingJob {
  std::vector<LabelledFace> faces;        // labels are person ids
  std::map<std::int64_t, Person> people;  // everyone the model may name
  // Faces of people nobody enrolled, labelled by person (Recognizer::train): what makes one
  // enrolled person recognisable and sets the stranger thresholds.
  std::vector<LabelledFace> background;
};

struct TrainingOutcome {
  std::shared_ptr<const RecognitionModel> model;  // as stored in the holder
  std::optional<std::string> error;                // why there is no recogniser
  double train_ms = 0.0;
};

class Retrainer {
 public:
  using Callback = std::function<void(const TrainingOutcome&)>;

  Retrainer(std::shared_ptr<ModelHolder> holder, RecognizerParams params, Callback on_trained = {}, int worker_nice = 0);
  ~Retrainer();
  Retrainer(const Retrainer&) = delete;
  Retrainer& operator=(const Retrainer&) = delete;

  void submit(TrainingJob job);
  // Blocks until no job is waiting or running (tests, shutdown).
  void wait_idle();

 private:
  void run(const std::stop_token& stop, int nice);

  std::shared_ptr<ModelHolder> holder_;
  RecognizerParams params_;
  Callback on_trained_;
  std::mutex mu_;
  std::condition_variable_any cv_;
  std::optional<TrainingJob> pending_;
  bool busy_ = false;
  std::jthread worker_;  // last: starts after, and stops before, the members it uses
};

}  // namespace minder::core::recognize
