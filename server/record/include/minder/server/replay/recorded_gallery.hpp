// RecordedGallery — a recording's gallery snapshots (record/gallery_snapshots.hpp) as the models a
// replay recognises with: each snapshot's model applies from its `from_seq` on, so the replayed
// pipeline switches models at the frame the live run did. Both replays use it: minder-eval
// replay (every frame, in order) and minderd --replay (latest-frame-wins, so frames may be
// skipped: a frame gets the model of the last snapshot at or before its seq).
//
// Every model is loaded when the gallery is made (a snapshot that only renamed people shares its
// predecessor's recogniser), so a model file that does not deserialise is a start-up error.
// Nothing is trained and no gallery database is read or written.
//
// Not thread-safe: advance_to() from one thread (the frame path's), with non-decreasing seqs.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <minder/core/recognize/model_holder.hpp>
#include <minder/server/record/gallery_snapshots.hpp>

namespace minder::server {

class RecordedGallery {
 public:
  // Throws hw::RecordingError naming a model file that does not deserialise.
  explicit RecordedGallery(const std::vector<GallerySnapshot>& snapshots);

  // Stores into `models` the model of the last snapshot whose from_seq is at most `seq`, when it
  // is not the one stored last; stores nothing before the first snapshot (a version 1 recording
  // has none: nobody is enrolled).
  void advance_to(std::uint64_t seq, core::recognize::ModelHolder& models);
  [[nodiscard]] std::size_t size() const { return models_.size(); }

 private:
  struct Entry {
    std::uint64_t from_seq;
    std::shared_ptr<const core::recognize::RecognitionModel> model;
  };
  std::vector<Entry> models_;
  std::size_t next_ = 0;  // the first snapshot not yet stored
};

}  // namespace minder::server
