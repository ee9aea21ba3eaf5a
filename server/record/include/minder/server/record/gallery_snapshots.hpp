// The gallery in a recording (format version 2): what a replay needs to recognise the people the
// live run recognised. Each snapshot is the recognition model the live pipeline used — the trained
// recogniser (Recognizer::serialize) and the people it may name — with the seq of the first frame
// recognised with it (FrameOutcome::new_model), so a replay switches models at the same frame.
//
//   gallery.jsonl             {"from_seq", "model": "gallery/NNNNNN.yml" | null, "people":[{"id","name","role"}…]}
//   gallery/NNNNNN.yml        a serialised recogniser; a snapshot that only renamed people or changed
//                             their roles names the previous snapshot's file
//
// `model` null: nobody to recognise (everyone is a stranger). The first snapshot is the model of
// the first recorded frame; from_seq increases from line to line.
//
// Not thread-safe: one writer per recording, from one thread at a time.
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <minder/core/recognize/model_holder.hpp>

namespace minder::server {

struct GallerySnapshot {
  std::uint64_t from_seq = 0;
  std::optional<std::filesystem::path> model_file;  // nullopt: no recogniser
  nlohmann::json people = nlohmann::json::array();
};

class GallerySnapshotWriter {
 public:
  // Creates `dir`/gallery/ and `dir`/gallery.jsonl; throws std::runtime_error naming what it cannot create.
  explicit GallerySnapshotWriter(const std::filesystem::path& dir);
  // Appends `model` as the gallery from frame `from_seq` on (flushed). Throws std::runtime_error on a write error.
  void write(std::uint64_t from_seq, const core::recognize::RecognitionModel& model);

 private:
  std::filesystem::path dir_;
  std::ofstream index_;
  std::uint64_t count_ = 0;
  std::shared_ptr<const core::recognize::Recognizer> last_recognizer_;
  std::string last_file_;
};

// The snapshots of `index` (in `dir`). Checks every line and that every model file exists; throws
// hw::RecordingError naming the file and byte offset. `torn_tail`: see for_each_json_line.
[[nodiscard]] std::vector<GallerySnapshot> read_gallery_snapshots(const std::filesystem::path& dir,
                                                                  const std::filesystem::path& index, bool torn_tail);
// The recognition model a snapshot holds; throws hw::RecordingError naming the model file when it
// does not deserialise.
[[nodiscard]] std::shared_ptr<const core::recognize::RecognitionModel> load_gallery_model(const GallerySnapshot& snapshot);

}  // namespace minder::server
