#include <minder/server/gallery/gallery.hpp>

#include "gallery_detail.hpp"

#include <opencv2/imgcodecs.hpp>

#include <sqlite3.h>

#include <iterator>
#include <limits>

namespace minder::server::gallery {

namespace {

using detail::Kind;
using detail::Statement;
using detail::Transaction;

constexpr const char* kSchema = R"sql(
CREATE TABLE IF NOT EXISTS people (
  id      INTEGER PRIMARY KEY,
  name    TEXT NOT NULL UNIQUE CHECK (length(name) > 0),
  role    TEXT NOT NULL CHECK (role IN ('master', 'known')),
  created TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')));
CREATE UNIQUE INDEX IF NOT EXISTS one_master ON people(role) WHERE role = 'master';
CREATE TABLE IF NOT EXISTS samples (
  id           INTEGER PRIMARY KEY,
  person_id    INTEGER NOT NULL REFERENCES people(id) ON DELETE CASCADE,
  image        BLOB NOT NULL,
  content_type TEXT NOT NULL,
  crop         BLOB NOT NULL,
  source       TEXT NOT NULL,
  created      TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')));
CREATE INDEX IF NOT EXISTS samples_person ON samples(person_id);
CREATE TABLE IF NOT EXISTS model (
  id      INTEGER PRIMARY KEY CHECK (id = 1),
  blob    BLOB NOT NULL,
  created TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')));
)sql";

// Schema versions are PRAGMA user_version: 0 is kSchema alone (every gallery made before
// versions were counted); kMigrations[i] takes a gallery from version i to i + 1.
constexpr const char* kMigrations[] = {
    // 1: anonymous people (strangers) and their thumbnails. AUTOINCREMENT: a deleted stranger's
    // number is never given to another. `centroid` is the group's descriptor as native floats.
    R"sql(
CREATE TABLE strangers (
  id         INTEGER PRIMARY KEY AUTOINCREMENT,
  first_seen TEXT NOT NULL,
  last_seen  TEXT NOT NULL,
  times_seen INTEGER NOT NULL CHECK (times_seen > 0),
  centroid   BLOB NOT NULL,
  members    INTEGER NOT NULL CHECK (members > 0));
CREATE INDEX strangers_last_seen ON strangers(last_seen);
CREATE TABLE stranger_samples (
  id           INTEGER PRIMARY KEY,
  stranger_id  INTEGER NOT NULL REFERENCES strangers(id) ON DELETE CASCADE,
  image        BLOB NOT NULL,
  content_type TEXT NOT NULL,
  crop         BLOB NOT NULL,
  created      TEXT NOT NULL);
CREATE INDEX stranger_samples_stranger ON stranger_samples(stranger_id);
)sql",
};
constexpr int kSchemaVersion = static_cast<int>(std::size(kMigrations));

std::string_view role_text(core::Role r) { return r == core::Role::master ? "master" : "known"; }
core::Role role_of(std::string_view s) { return s == "master" ? core::Role::master : core::Role::known; }

constexpr const char* kPersonColumns =
    "SELECT p.id, p.name, p.role, p.created, (SELECT count(*) FROM samples s WHERE s.person_id = p.id) "
    "FROM people p";

PersonRecord read_person(const Statement& s) {
  return {s.integer(0), s.text(1), role_of(s.text(2)), s.text(3), static_cast<int>(s.integer(4))};
}

SampleRecord read_sample(const Statement& s) {
  return {s.integer(0), s.integer(1), s.text(2), s.text(3), s.text(4)};
}

void check_name(const std::string& name) {
  if (name.empty()) throw GalleryError(Kind::invalid, "a person needs a non-empty name");
}

void check_role(core::Role role) {
  if (role == core::Role::stranger) throw GalleryError(Kind::invalid, "role must be master or known");
}

GalleryError master_taken() {
  return GalleryError(Kind::conflict, "there is already a master (use PUT /api/v1/master to change it)");
}

}  // namespace

cv::Mat detail::decoded_crop(const std::string& png) {
  return cv::imdecode(cv::Mat(1, static_cast<int>(png.size()), CV_8U, const_cast<char*>(png.data())), cv::IMREAD_GRAYSCALE);
}

std::vector<std::string> detail::encoded_crops(const std::vector<NewSample>& samples) {
  std::vector<std::string> crops;
  for (const auto& sample : samples) {
    if (sample.image.empty()) throw GalleryError(Kind::invalid, "sample image is empty");
    if (sample.content_type.empty()) throw GalleryError(Kind::invalid, "sample needs a content type");
    if (sample.crop.empty() || sample.crop.type() != CV_8UC1)
      throw GalleryError(Kind::invalid, "sample crop must be a non-empty 8-bit grey image");
    std::vector<unsigned char> png;
    cv::imencode(".png", sample.crop, png);
    crops.emplace_back(png.begin(), png.end());
  }
  return crops;
}

SampleImage detail::image_row(sqlite3* db, const char* sql, std::int64_t a, std::int64_t b, const std::string& missing) {
  Statement s(db, sql);
  s.bind(1, a).bind(2, b);
  if (!s.step()) throw GalleryError(Kind::not_found, missing);
  return {s.text(0), s.text(1)};
}

Gallery::Gallery(const std::filesystem::path& path) {
  std::error_code ec;
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), ec);
  if (sqlite3_open_v2(path.c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_FULLMUTEX,
                      nullptr) != SQLITE_OK) {
    const std::string why = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    throw GalleryError(Kind::storage, "cannot open gallery " + path.string() + ": " + why);
  }
  try {
    sqlite3_busy_timeout(db_, 5000);
    exec("PRAGMA journal_mode = WAL");
    exec("PRAGMA synchronous = FULL");
    exec("PRAGMA foreign_keys = ON");
    migrate();
  } catch (...) {
    sqlite3_close(db_);
    throw;
  }
}

Gallery::~Gallery() { sqlite3_close(db_); }

void Gallery::migrate() {
  Transaction tx(db_);
  int version = 0;
  {
    Statement s(db_, "PRAGMA user_version");
    if (s.step()) version = static_cast<int>(s.integer(0));
  }
  if (version > kSchemaVersion)
    throw GalleryError(Kind::storage, "gallery schema version " + std::to_string(version) +
                                          " is newer than this program knows (" + std::to_string(kSchemaVersion) + ")");
  exec(kSchema);  // version 0's tables, for a new file
  for (; version < kSchemaVersion; ++version) exec(kMigrations[version]);
  exec(("PRAGMA user_version = " + std::to_string(kSchemaVersion)).c_str());
  tx.commit();
}

void Gallery::exec(const char* sql) {
  char* err = nullptr;
  if (sqlite3_exec(db_, sql, nullptr, nullptr, &err) != SQLITE_OK) {
    const std::string why = err ? err : "unknown error";
    sqlite3_free(err);
    throw GalleryError(detail::storage_kind(db_), "gallery: " + why);
  }
}

PersonRecord Gallery::get_person_locked(std::int64_t id) {
  Statement s(db_, (std::string(kPersonColumns) + " WHERE p.id = ?").c_str());
  s.bind(1, id);
  if (!s.step()) throw GalleryError(Kind::not_found, "no person with id " + std::to_string(id));
  return read_person(s);
}

PersonRecord Gallery::create_person(const std::string& name, core::Role role) {
  std::lock_guard lk(mu_);
  Transaction tx(db_);
  const PersonRecord p = create_person_locked(name, role);
  tx.commit();
  return p;
}

PersonRecord Gallery::create_person_locked(const std::string& name, core::Role role) {
  check_name(name);
  check_role(role);
  if (role == core::Role::master) {
    Statement m(db_, "SELECT 1 FROM people WHERE role = 'master'");
    if (m.step()) throw master_taken();
  }
  {
    Statement dup(db_, "SELECT 1 FROM people WHERE name = ?");
    dup.bind(1, name);
    if (dup.step()) throw GalleryError(Kind::conflict, "a person named '" + name + "' already exists");
  }
  Statement s(db_, "INSERT INTO people(name, role) VALUES (?, ?)");
  s.bind(1, name).bind(2, role_text(role));
  s.step();
  return get_person_locked(sqlite3_last_insert_rowid(db_));
}

std::vector<PersonRecord> Gallery::list_people() {
  std::lock_guard lk(mu_);
  Statement s(db_, (std::string(kPersonColumns) + " ORDER BY p.id").c_str());
  std::vector<PersonRecord> out;
  while (s.step()) out.push_back(read_person(s));
  return out;
}

PersonRecord Gallery::get_person(std::int64_t id) {
  std::lock_guard lk(mu_);
  return get_person_locked(id);
}

PersonRecord Gallery::patch_person(std::int64_t id, const std::optional<std::string>& name,
                                   const std::optional<core::Role>& role) {
  if (name) check_name(*name);
  if (role) check_role(*role);
  std::lock_guard lk(mu_);
  Transaction tx(db_);
  const PersonRecord before = get_person_locked(id);
  if (name && *name != before.name) {
    Statement dup(db_, "SELECT 1 FROM people WHERE name = ?");
    dup.bind(1, *name);
    if (dup.step()) throw GalleryError(Kind::conflict, "a person named '" + *name + "' already exists");
    Statement s(db_, "UPDATE people SET name = ? WHERE id = ?");
    s.bind(1, *name).bind(2, id);
    s.step();
  }
  if (role && *role != before.role) {
    if (*role == core::Role::master) {
      Statement m(db_, "SELECT 1 FROM people WHERE role = 'master'");
      if (m.step()) throw master_taken();
    }
    Statement s(db_, "UPDATE people SET role = ? WHERE id = ?");
    s.bind(1, role_text(*role)).bind(2, id);
    s.step();
  }
  const PersonRecord after = get_person_locked(id);
  tx.commit();
  return after;
}

void Gallery::delete_person(std::int64_t id) {
  std::lock_guard lk(mu_);
  Transaction tx(db_);
  get_person_locked(id);
  Statement s(db_, "DELETE FROM people WHERE id = ?");
  s.bind(1, id);
  s.step();
  tx.commit();
}

std::vector<SampleRecord> Gallery::add_samples(std::int64_t person_id, const std::vector<NewSample>& samples) {
  if (samples.empty()) throw GalleryError(Kind::invalid, "no samples to add");
  // Encode before taking the lock: it is the slow part and needs no database.
  const std::vector<std::string> crops = detail::encoded_crops(samples);
  std::lock_guard lk(mu_);
  Transaction tx(db_);
  get_person_locked(person_id);
  std::vector<SampleRecord> out;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    Statement s(db_, "INSERT INTO samples(person_id, image, content_type, crop, source) VALUES (?, ?, ?, ?, ?)");
    s.bind(1, person_id).bind_blob(2, samples[i].image).bind(3, samples[i].content_type)
        .bind_blob(4, crops[i]).bind(5, samples[i].source);
    s.step();
    Statement r(db_, "SELECT id, person_id, content_type, source, created FROM samples WHERE id = ?");
    r.bind(1, sqlite3_last_insert_rowid(db_));
    r.step();
    out.push_back(read_sample(r));
  }
  tx.commit();
  return out;
}

SampleRecord Gallery::add_sample(std::int64_t person_id, const NewSample& sample) {
  return add_samples(person_id, {sample}).front();
}

std::vector<SampleRecord> Gallery::list_samples(std::int64_t person_id) {
  std::lock_guard lk(mu_);
  get_person_locked(person_id);
  Statement s(db_, "SELECT id, person_id, content_type, source, created FROM samples WHERE person_id = ? ORDER BY id");
  s.bind(1, person_id);
  std::vector<SampleRecord> out;
  while (s.step()) out.push_back(read_sample(s));
  return out;
}

void Gallery::delete_sample(std::int64_t person_id, std::int64_t sample_id) {
  std::lock_guard lk(mu_);
  Transaction tx(db_);
  get_person_locked(person_id);
  Statement s(db_, "DELETE FROM samples WHERE id = ? AND person_id = ?");
  s.bind(1, sample_id).bind(2, person_id);
  s.step();
  if (sqlite3_changes(db_) == 0)
    throw GalleryError(Kind::not_found, "person " + std::to_string(person_id) + " has no sample " +
                                            std::to_string(sample_id));
  tx.commit();
}

SampleImage Gallery::sample_image(std::int64_t person_id, std::int64_t sample_id) {
  std::lock_guard lk(mu_);
  get_person_locked(person_id);
  return detail::image_row(db_, "SELECT image, content_type FROM samples WHERE id = ? AND person_id = ?", sample_id, person_id,
                           "person " + std::to_string(person_id) + " has no sample " + std::to_string(sample_id));
}

void Gallery::set_master(std::optional<std::int64_t> person_id) {
  std::lock_guard lk(mu_);
  Transaction tx(db_);
  if (person_id) get_person_locked(*person_id);
  exec("UPDATE people SET role = 'known' WHERE role = 'master'");
  if (person_id) {
    Statement s(db_, "UPDATE people SET role = 'master' WHERE id = ?");
    s.bind(1, *person_id);
    s.step();
  }
  tx.commit();
}

std::optional<PersonRecord> Gallery::master() {
  std::lock_guard lk(mu_);
  Statement s(db_, (std::string(kPersonColumns) + " WHERE p.role = 'master'").c_str());
  if (!s.step()) return std::nullopt;
  return read_person(s);
}

void Gallery::store_model(std::string_view blob) {
  std::lock_guard lk(mu_);
  Statement s(db_, "INSERT OR REPLACE INTO model(id, blob) VALUES (1, ?)");
  s.bind_blob(1, blob);
  s.step();
}

std::optional<std::string> Gallery::load_model() {
  std::lock_guard lk(mu_);
  Statement s(db_, "SELECT blob FROM model WHERE id = 1");
  if (!s.step()) return std::nullopt;
  return s.text(0);
}

core::recognize::TrainingJob Gallery::training_job() {
  std::lock_guard lk(mu_);
  // One read transaction, so people and samples come from the same committed state.
  Transaction tx(db_);
  core::recognize::TrainingJob job;
  {
    Statement s(db_, "SELECT id, name, role FROM people");
    while (s.step()) {
      const std::int64_t id = s.integer(0);
      job.people[id] = {id, s.text(1), role_of(s.text(2))};
    }
  }
  Statement s(db_, "SELECT person_id, crop FROM samples ORDER BY id");
  while (s.step()) {
    const std::int64_t id = s.integer(0);
    if (id > std::numeric_limits<int>::max())
      throw GalleryError(Kind::storage, "person id too large for a recogniser label");
    cv::Mat crop = detail::decoded_crop(s.text(1));
    if (!crop.empty()) job.faces.push_back({crop, static_cast<int>(id)});
  }
  tx.commit();
  return job;
}

}  // namespace minder::server::gallery
