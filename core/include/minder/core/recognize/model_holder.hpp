// The current recognition model, swapped atomically when retraining finishes.
//
// A RecognitionModel is an immutable snapshot: the trained Recognizer (labels are person ids)
// and the people it may answer with, their names and roles. Readers take a shared_ptr copy
// with load() and keep using it for the whole frame even if a new model is stored meanwhile,
// so recognition never pauses and never sees a half-trained model. Role or name changes that
// need no retraining publish a new snapshot sharing the same Recognizer.
//
// Thread-safety: load() and store() may be called from any thread concurrently
// (common::SharedHolder).
#pragma once

#include <minder/common/shared_holder.hpp>
#include <minder/core/recognize/recognizer.hpp>
#include <minder/core/types.hpp>

#include <cstdint>
#include <map>
#include <memory>
#include <string>

namespace minder::core::recognize {

struct Person {
  std::int64_t id = 0;
  std::string name;
  Role role = Role::known;  // master or known
};

struct RecognitionModel {
  std::shared_ptr<const Recognizer> recognizer;  // null: nobody to recognise, all strangers
  std::map<std::int64_t, Person> people;         // by id = recogniser label
};

class ModelHolder {
 public:
  ModelHolder() : model_(std::make_shared<const RecognitionModel>()) {}

  [[nodiscard]] std::shared_ptr<const RecognitionModel> load() const { return model_.load(); }
  void store(std::shared_ptr<const RecognitionModel> m) {
    model_.store(m ? std::move(m) : std::make_shared<const RecognitionModel>());
  }

 private:
  common::SharedHolder<const RecognitionModel> model_;
};

}  // namespace minder::core::recognize
