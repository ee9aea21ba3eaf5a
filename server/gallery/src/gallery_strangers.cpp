// Gallery's stranger members (gallery.hpp); the tables are schema version 1 (gallery.cpp).
#include <minder/server/gallery/gallery.hpp>

#include "gallery_detail.hpp"

#include <algorithm>
#include <cstring>
#include <limits>
#include <ctime>
#include <iomanip>
#include <sstream>

namespace minder::server::gallery {

namespace {

using detail::Kind;
using detail::Statement;
using detail::Transaction;

std::string centroid_blob(const core::recognize::Descriptor& d) {
  std::string out(d.size() * sizeof(float), '\0');
  std::memcpy(out.data(), d.data(), out.size());
  return out;
}

core::recognize::Descriptor centroid_of(const std::string& blob) {
  core::recognize::Descriptor d(blob.size() / sizeof(float));
  std::memcpy(d.data(), blob.data(), d.size() * sizeof(float));
  return d;
}

GalleryError no_stranger(std::int64_t id) {
  return GalleryError(Kind::not_found, "no stranger with id " + std::to_string(id));
}

void check_sighting(const StrangerSighting& s) {
  if (s.group.centroid.empty() || s.group.members < 1)
    throw GalleryError(Kind::invalid, "a stranger sighting needs a group with members");
}

}  // namespace

std::string detail::iso_utc(std::chrono::system_clock::time_point t) {
  const auto secs = std::chrono::floor<std::chrono::seconds>(t);
  const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(t - secs).count();
  const std::time_t tt = std::chrono::system_clock::to_time_t(secs);
  std::tm tm{};
  gmtime_r(&tt, &tm);
  std::ostringstream os;
  os << std::put_time(&tm, "%Y-%m-%dT%H:%M:%S") << '.' << std::setw(3) << std::setfill('0') << ms << 'Z';
  return os.str();
}

StrangerRecord Gallery::get_stranger_locked(std::int64_t id) {
  Statement s(db_, "SELECT id, first_seen, last_seen, times_seen FROM strangers WHERE id = ?");
  s.bind(1, id);
  if (!s.step()) throw no_stranger(id);
  StrangerRecord r{s.integer(0), s.text(1), s.text(2), static_cast<int>(s.integer(3)), {}};
  Statement t(db_, "SELECT id FROM stranger_samples WHERE stranger_id = ? ORDER BY id");
  t.bind(1, id);
  while (t.step()) r.thumbnails.push_back(t.integer(0));
  return r;
}

void Gallery::add_thumbnails_locked(std::int64_t id, const std::vector<NewSample>& thumbnails,
                                    const std::vector<std::string>& crops, int max_thumbnails) {
  const std::string created = detail::iso_utc(std::chrono::system_clock::now());
  for (std::size_t i = 0; i < thumbnails.size(); ++i) {
    Statement s(db_, "INSERT INTO stranger_samples(stranger_id, image, content_type, crop, created) VALUES (?, ?, ?, ?, ?)");
    s.bind(1, id).bind_blob(2, thumbnails[i].image).bind(3, thumbnails[i].content_type).bind_blob(4, crops[i]).bind(5, created);
    s.step();
  }
  Statement trim(db_,
                 "DELETE FROM stranger_samples WHERE stranger_id = ?1 AND id NOT IN "
                 "(SELECT id FROM stranger_samples WHERE stranger_id = ?1 ORDER BY id DESC LIMIT ?2)");
  trim.bind(1, id).bind(2, static_cast<std::int64_t>(std::max(max_thumbnails, 0)));
  trim.step();
}

std::map<std::int64_t, core::recognize::StrangerGroup> Gallery::stranger_groups() {
  std::lock_guard lk(mu_);
  Statement s(db_, "SELECT id, centroid, members FROM strangers ORDER BY id");
  std::map<std::int64_t, core::recognize::StrangerGroup> out;
  while (s.step()) out[s.integer(0)] = {centroid_of(s.text(1)), static_cast<int>(s.integer(2))};
  return out;
}

Gallery::CreatedStranger Gallery::create_stranger(const StrangerSighting& sighting, int max_strangers,
                                                  int max_thumbnails) {
  check_sighting(sighting);
  if (max_strangers < 1) throw GalleryError(Kind::invalid, "max_strangers must be at least 1");
  const auto crops = detail::encoded_crops(sighting.thumbnails);
  const std::string seen = detail::iso_utc(sighting.seen);
  std::lock_guard lk(mu_);
  Transaction tx(db_);
  Statement s(db_, "INSERT INTO strangers(first_seen, last_seen, times_seen, centroid, members) VALUES (?, ?, 1, ?, ?)");
  s.bind(1, seen).bind(2, seen).bind_blob(3, centroid_blob(sighting.group.centroid)).bind(4, std::int64_t{sighting.group.members});
  s.step();
  const std::int64_t id = sqlite3_last_insert_rowid(db_);
  add_thumbnails_locked(id, sighting.thumbnails, crops, max_thumbnails);
  CreatedStranger out;
  {
    // The least recently seen beyond the limit; the new one is the most recent of all.
    Statement old(db_, "SELECT id FROM strangers WHERE id != ?1 ORDER BY last_seen DESC, id DESC LIMIT -1 OFFSET ?2");
    old.bind(1, id).bind(2, static_cast<std::int64_t>(max_strangers - 1));
    while (old.step()) out.evicted.push_back(old.integer(0));
  }
  for (const std::int64_t gone : out.evicted) {
    Statement d(db_, "DELETE FROM strangers WHERE id = ?");
    d.bind(1, gone);
    d.step();
  }
  out.stranger = get_stranger_locked(id);
  tx.commit();
  return out;
}

StrangerRecord Gallery::add_sighting(std::int64_t id, const StrangerSighting& sighting, int max_thumbnails) {
  check_sighting(sighting);
  const auto crops = detail::encoded_crops(sighting.thumbnails);
  const std::string seen = detail::iso_utc(sighting.seen);
  std::lock_guard lk(mu_);
  Transaction tx(db_);
  Statement s(db_,
              "UPDATE strangers SET last_seen = max(last_seen, ?), times_seen = times_seen + 1, centroid = ?, members = ? "
              "WHERE id = ?");
  s.bind(1, seen).bind_blob(2, centroid_blob(sighting.group.centroid)).bind(3, std::int64_t{sighting.group.members}).bind(4, id);
  s.step();
  if (sqlite3_changes(db_) == 0) throw no_stranger(id);
  add_thumbnails_locked(id, sighting.thumbnails, crops, max_thumbnails);
  const StrangerRecord r = get_stranger_locked(id);
  tx.commit();
  return r;
}

std::vector<StrangerRecord> Gallery::list_strangers() {
  std::lock_guard lk(mu_);
  Transaction tx(db_);
  std::vector<std::int64_t> ids;
  {
    Statement s(db_, "SELECT id FROM strangers ORDER BY last_seen DESC, id DESC");
    while (s.step()) ids.push_back(s.integer(0));
  }
  std::vector<StrangerRecord> out;
  for (const std::int64_t id : ids) out.push_back(get_stranger_locked(id));
  tx.commit();
  return out;
}

std::vector<core::recognize::LabelledFace> Gallery::stranger_faces(int max_strangers) {
  std::lock_guard lk(mu_);
  Statement s(db_,
              "SELECT x.stranger_id, x.crop FROM stranger_samples x JOIN "
              "(SELECT id, last_seen FROM strangers ORDER BY last_seen DESC, id DESC LIMIT ?) k ON x.stranger_id = k.id "
              "ORDER BY k.last_seen DESC, k.id DESC, x.id");
  s.bind(1, static_cast<std::int64_t>(std::max(max_strangers, 0)));
  std::vector<core::recognize::LabelledFace> out;
  while (s.step()) {
    const std::int64_t id = s.integer(0);
    if (id > std::numeric_limits<int>::max()) throw GalleryError(Kind::storage, "stranger id too large for a recogniser label");
    cv::Mat crop = detail::decoded_crop(s.text(1));
    if (!crop.empty()) out.push_back({crop, static_cast<int>(id)});
  }
  return out;
}

StrangerRecord Gallery::get_stranger(std::int64_t id) {
  std::lock_guard lk(mu_);
  return get_stranger_locked(id);
}

SampleImage Gallery::stranger_thumbnail(std::int64_t id, std::int64_t thumbnail_id) {
  std::lock_guard lk(mu_);
  get_stranger_locked(id);
  return detail::image_row(db_, "SELECT image, content_type FROM stranger_samples WHERE id = ? AND stranger_id = ?",
                           thumbnail_id, id, "stranger " + std::to_string(id) + " has no thumbnail " + std::to_string(thumbnail_id));
}

void Gallery::delete_stranger(std::int64_t id) {
  std::lock_guard lk(mu_);
  Statement s(db_, "DELETE FROM strangers WHERE id = ?");
  s.bind(1, id);
  s.step();
  if (sqlite3_changes(db_) == 0) throw no_stranger(id);
}

std::vector<std::int64_t> Gallery::purge_strangers(std::optional<std::chrono::system_clock::time_point> cutoff) {
  std::lock_guard lk(mu_);
  Transaction tx(db_);
  std::vector<std::int64_t> ids;
  {
    Statement s(db_, cutoff ? "SELECT id FROM strangers WHERE last_seen < ? ORDER BY id" : "SELECT id FROM strangers ORDER BY id");
    if (cutoff) s.bind(1, detail::iso_utc(*cutoff));
    while (s.step()) ids.push_back(s.integer(0));
  }
  for (const std::int64_t id : ids) {
    Statement d(db_, "DELETE FROM strangers WHERE id = ?");
    d.bind(1, id);
    d.step();
  }
  tx.commit();
  return ids;
}

PersonRecord Gallery::move_thumbnails_locked(std::int64_t id, std::int64_t person_id) {
  Statement move(db_,
                 "INSERT INTO samples(person_id, image, content_type, crop, source) "
                 "SELECT ?1, image, content_type, crop, 'stranger:' || ?2 FROM stranger_samples WHERE stranger_id = ?2 ORDER BY id");
  move.bind(1, person_id).bind(2, id);
  move.step();
  Statement d(db_, "DELETE FROM strangers WHERE id = ?");
  d.bind(1, id);
  d.step();
  return get_person_locked(person_id);
}

PersonRecord Gallery::enrol_stranger(std::int64_t id, const std::string& name, core::Role role) {
  std::lock_guard lk(mu_);
  Transaction tx(db_);
  if (get_stranger_locked(id).thumbnails.empty())
    throw GalleryError(Kind::invalid, "stranger " + std::to_string(id) + " has no thumbnail to enrol from");
  const PersonRecord p = move_thumbnails_locked(id, create_person_locked(name, role).id);
  tx.commit();
  return p;
}

PersonRecord Gallery::enrol_stranger_as(std::int64_t id, std::int64_t person_id) {
  std::lock_guard lk(mu_);
  Transaction tx(db_);
  if (get_stranger_locked(id).thumbnails.empty())
    throw GalleryError(Kind::invalid, "stranger " + std::to_string(id) + " has no thumbnail to enrol from");
  get_person_locked(person_id);
  const PersonRecord p = move_thumbnails_locked(id, person_id);
  tx.commit();
  return p;
}

}  // namespace minder::server::gallery
