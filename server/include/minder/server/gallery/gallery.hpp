// The persistent face gallery: people, their enrolment samples and the trained model, in one
// SQLite database under the data directory.
//
// Durability: WAL journal with synchronous=FULL, so a call that returned has been fsynced to
// the WAL and survives kill -9 and power loss alike (kill -9 alone would only need the
// write(); FULL also covers the machine going down, at one fsync per commit, which enrolment
// rates easily afford). Every mutating call is one transaction: it stores everything or
// nothing. Foreign keys cascade: deleting a person deletes their samples.
//
// Invariants: person names are unique; at most one person has the role master (a partial
// unique index; set_master() moves the role in one transaction).
//
// Thread-safety: one connection guarded by a mutex; every public member may be called from
// any thread, calls are serialised. Readers in other processes see committed state only.
//
// Errors: GalleryError with a kind the REST layer maps to a status (not_found 404,
// conflict 409, invalid 400/422, storage 500).
#pragma once

#include <minder/core/recognize/retrainer.hpp>
#include <minder/core/types.hpp>

#include <opencv2/core.hpp>

#include <cstdint>
#include <filesystem>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

struct sqlite3;

namespace minder::server::gallery {

struct GalleryError : std::runtime_error {
  enum class Kind { not_found, conflict, invalid, storage };
  GalleryError(Kind k, const std::string& what) : std::runtime_error(what), kind(k) {}
  Kind kind;
};

struct PersonRecord {
  std::int64_t id = 0;
  std::string name;
  core::Role role = core::Role::known;  // master or known
  std::string created;                  // ISO 8601 UTC
  int samples = 0;
};

struct SampleRecord {
  std::int64_t id = 0;
  std::int64_t person_id = 0;
  std::string content_type;  // of the original image
  std::string source;        // "upload", "track:<id>", ...
  std::string created;       // ISO 8601 UTC
};

struct NewSample {
  std::string image;         // the original bytes as received
  std::string content_type;
  cv::Mat crop;              // normalised face, 8UC1 (stored losslessly as PNG)
  std::string source = "upload";
};

struct SampleImage {
  std::string bytes;
  std::string content_type;
};

class Gallery {
 public:
  // Opens (creating if needed, with parent directories) the database at `path`.
  // Throws GalleryError(storage) when it cannot.
  explicit Gallery(const std::filesystem::path& path);
  ~Gallery();
  Gallery(const Gallery&) = delete;
  Gallery& operator=(const Gallery&) = delete;

  // role must be master or known; a name must be non-empty and unused.
  PersonRecord create_person(const std::string& name, core::Role role);
  [[nodiscard]] std::vector<PersonRecord> list_people();
  [[nodiscard]] PersonRecord get_person(std::int64_t id);
  PersonRecord patch_person(std::int64_t id, const std::optional<std::string>& name,
                            const std::optional<core::Role>& role);
  void delete_person(std::int64_t id);

  // One enrolment: all samples stored in one transaction, or none.
  std::vector<SampleRecord> add_samples(std::int64_t person_id, const std::vector<NewSample>& samples);
  SampleRecord add_sample(std::int64_t person_id, const NewSample& sample);
  [[nodiscard]] std::vector<SampleRecord> list_samples(std::int64_t person_id);
  void delete_sample(std::int64_t person_id, std::int64_t sample_id);
  [[nodiscard]] SampleImage sample_image(std::int64_t person_id, std::int64_t sample_id);

  // Makes `person_id` the master (the previous one becomes known); empty = no master.
  void set_master(std::optional<std::int64_t> person_id);
  [[nodiscard]] std::optional<PersonRecord> master();

  // The trained model blob (Recognizer::serialize), one at a time.
  void store_model(std::string_view blob);
  [[nodiscard]] std::optional<std::string> load_model();

  // Every crop with its person id as label, and every person: the retraining input.
  [[nodiscard]] core::recognize::TrainingJob training_job();

 private:
  PersonRecord get_person_locked(std::int64_t id);
  void exec(const char* sql);

  std::mutex mu_;
  sqlite3* db_ = nullptr;
};

}  // namespace minder::server::gallery
