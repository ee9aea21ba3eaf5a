// The persistent face gallery: people, their enrolment samples and the trained model, in one
// SQLite database under the data directory.
//
// Durability: WAL journal with synchronous=FULL, so a call that returned has been fsynced to
// the WAL and survives kill -9 and power loss alike (kill -9 alone would only need the
// write(); FULL also covers the machine going down, at one fsync per commit, which enrolment
// rates easily afford). Every mutating call is one transaction: it stores everything or
// nothing. Foreign keys cascade: deleting a person deletes their samples.
//
// Strangers (recognition.strangers) are anonymous people the robot keeps seeing: a group of
// unrecognised faces (core/recognize/stranger_groups.hpp) with its centroid, when it was first
// and last seen, how many sightings it has and its newest thumbnails (a track's face crop,
// kept as a sample would be). enrol_stranger() turns one into a person: its thumbnails become
// the person's samples in the same transaction.
//
// Schema versions: PRAGMA user_version, migrated forward on open in one transaction; a gallery
// written by an older program opens unchanged apart from the added tables.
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
#include <minder/core/recognize/stranger_groups.hpp>
#include <minder/core/types.hpp>

#include <opencv2/core.hpp>

#include <chrono>
#include <cstdint>
#include <map>
#include <filesystem>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

struct sqlite3;

namespace minder::server::gallery {

// storage: the database failed; storage_full: the disk (or the file-size limit) is full;
// storage_unavailable: the data directory cannot be written (read-only, I/O errors, no access).
struct GalleryError : std::runtime_error {
  enum class Kind { not_found, conflict, invalid, storage, storage_full, storage_unavailable };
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

struct StrangerRecord {
  std::int64_t id = 0;
  std::string first_seen;  // ISO 8601 UTC
  std::string last_seen;
  int times_seen = 0;
  std::vector<std::int64_t> thumbnails;  // sample ids, oldest first
};

// One sighting: the stranger's group after the face was merged, when, and its thumbnails.
struct StrangerSighting {
  core::recognize::StrangerGroup group;
  std::chrono::system_clock::time_point seen;
  std::vector<NewSample> thumbnails;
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

  // ---- strangers (gallery_strangers.cpp) ----
  // Every stranger's group, by id: the grouping's state after a restart.
  [[nodiscard]] std::map<std::int64_t, core::recognize::StrangerGroup> stranger_groups();
  // A new stranger from its first sighting. When that makes more than `max_strangers`, the
  // least recently seen others are deleted in the same transaction; their ids are returned.
  struct CreatedStranger {
    StrangerRecord stranger;
    std::vector<std::int64_t> evicted;
  };
  CreatedStranger create_stranger(const StrangerSighting& sighting, int max_strangers, int max_thumbnails);
  // Another sighting of stranger `id`: group, last_seen and times_seen updated, thumbnails
  // added, keeping the newest `max_thumbnails`.
  StrangerRecord add_sighting(std::int64_t id, const StrangerSighting& sighting, int max_thumbnails);
  [[nodiscard]] std::vector<StrangerRecord> list_strangers();  // most recently seen first
  // The normalised crops of the `max_strangers` most recently seen strangers, labelled by
  // stranger id: the robot's own impostors (StrangerBook, Enrolment::set_seen_strangers).
  [[nodiscard]] std::vector<core::recognize::LabelledFace> stranger_faces(int max_strangers);
  [[nodiscard]] StrangerRecord get_stranger(std::int64_t id);
  [[nodiscard]] SampleImage stranger_thumbnail(std::int64_t id, std::int64_t thumbnail_id);
  void delete_stranger(std::int64_t id);
  // Deletes every stranger last seen before `cutoff` (all of them without one); their ids.
  std::vector<std::int64_t> purge_strangers(std::optional<std::chrono::system_clock::time_point> cutoff);
  // Creates the person (create_person's rules) with the stranger's thumbnails as samples and
  // deletes the stranger, in one transaction. invalid when the stranger has no thumbnail.
  PersonRecord enrol_stranger(std::int64_t id, const std::string& name, core::Role role);
  // The same into an existing person (one person split over several strangers).
  PersonRecord enrol_stranger_as(std::int64_t id, std::int64_t person_id);

 private:
  PersonRecord get_person_locked(std::int64_t id);
  PersonRecord create_person_locked(const std::string& name, core::Role role);
  StrangerRecord get_stranger_locked(std::int64_t id);
  PersonRecord move_thumbnails_locked(std::int64_t id, std::int64_t person_id);
  void add_thumbnails_locked(std::int64_t id, const std::vector<NewSample>& thumbnails,
                             const std::vector<std::string>& crops, int max_thumbnails);
  void migrate();
  void exec(const char* sql);

  std::mutex mu_;
  sqlite3* db_ = nullptr;
};

}  // namespace minder::server::gallery
