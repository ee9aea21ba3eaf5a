#include <minder/server/record/gallery_snapshots.hpp>

#include <cstdio>
#include <stdexcept>

#include "json_lines.hpp"

#include <minder/hardware/record/link_log.hpp>
#include <minder/server/record/recording_format.hpp>
#include <minder/server/stream_messages.hpp>

namespace minder::server {
namespace fs = std::filesystem;
using core::recognize::RecognitionModel;
using nlohmann::json;

namespace {

json people_json(const RecognitionModel& model) {
  json out = json::array();
  for (const auto& [id, p] : model.people) out.push_back({{"id", id}, {"name", p.name}, {"role", to_string(p.role)}});
  return out;
}

// The roles a gallery person may have (checked when the snapshots are read).
bool is_gallery_role(const std::string& s) { return s == "master" || s == "known"; }

}  // namespace

GallerySnapshotWriter::GallerySnapshotWriter(const fs::path& dir) : dir_(dir) {
  std::error_code ec;
  fs::create_directories(dir_ / recording::kGalleryDir, ec);
  if (ec) throw std::runtime_error("record: cannot create " + (dir_ / recording::kGalleryDir).string() + ": " + ec.message());
  index_.open(dir_ / recording::kGalleryIndex, std::ios::binary | std::ios::trunc);
  if (!index_) throw std::runtime_error("record: cannot create " + (dir_ / recording::kGalleryIndex).string());
}

void GallerySnapshotWriter::write(std::uint64_t from_seq, const RecognitionModel& model) {
  if (model.recognizer && model.recognizer != last_recognizer_) {
    char name[32];
    std::snprintf(name, sizeof name, "%06llu.yml", static_cast<unsigned long long>(count_));
    const std::string file = std::string(recording::kGalleryDir) + "/" + name;
    const std::string blob = model.recognizer->serialize();
    std::ofstream out(dir_ / file, std::ios::binary | std::ios::trunc);
    if (!out || !out.write(blob.data(), static_cast<std::streamsize>(blob.size())) || !out.flush())
      throw std::runtime_error("record: cannot write " + (dir_ / file).string());
    last_file_ = file;
  }
  last_recognizer_ = model.recognizer;
  const json line = {{"from_seq", from_seq},
                     {"model", model.recognizer ? json(last_file_) : json(nullptr)},
                     {"people", people_json(model)}};
  index_ << line.dump() << '\n' << std::flush;
  if (!index_) throw std::runtime_error("record: cannot write " + (dir_ / recording::kGalleryIndex).string());
  ++count_;
}

std::vector<GallerySnapshot> read_gallery_snapshots(const fs::path& dir, const fs::path& index, bool torn_tail) {
  std::vector<GallerySnapshot> out;
  recording::for_each_json_line(index, torn_tail, "bad gallery line", [&](const json& line, std::uint64_t at) {
    GallerySnapshot s;
    s.from_seq = line.at("from_seq").get<std::uint64_t>();
    if (const json& m = line.at("model"); !m.is_null()) s.model_file = recording::inside(dir, index, at, m.get<std::string>());
    s.people = line.at("people");
    if (!s.people.is_array()) throw hw::RecordingError(index, at, "bad gallery line: \"people\" is not an array");
    for (const auto& p : s.people) {
      (void)p.at("id").get<std::int64_t>();
      (void)p.at("name").get<std::string>();
      if (!is_gallery_role(p.at("role").get<std::string>()))
        throw hw::RecordingError(index, at, "bad gallery line: role " + p["role"].dump() + " is neither master nor known");
    }
    if (!out.empty() && s.from_seq <= out.back().from_seq) throw hw::RecordingError(index, at, "gallery snapshots out of order");
    if (s.model_file && !fs::exists(*s.model_file))
      throw hw::RecordingError(index, at, "gallery model file " + s.model_file->string() + " is missing");
    out.push_back(std::move(s));
  });
  return out;
}

std::shared_ptr<const RecognitionModel> load_gallery_model(const GallerySnapshot& snapshot) {
  auto model = std::make_shared<RecognitionModel>();
  if (snapshot.model_file) {
    try {
      model->recognizer = core::recognize::Recognizer::deserialize(recording::read_all(*snapshot.model_file));
    } catch (const hw::RecordingError&) {
      throw;
    } catch (const std::exception& e) {
      throw hw::RecordingError(*snapshot.model_file, 0, std::string("not a recogniser: ") + e.what());
    }
  }
  for (const auto& p : snapshot.people) {
    const auto id = p["id"].get<std::int64_t>();
    model->people[id] = core::recognize::Person{id, p["name"].get<std::string>(),
                                                p["role"] == "master" ? core::Role::master : core::Role::known};
  }
  return model;
}

}  // namespace minder::server
