#include <minder/server/replay/recorded_gallery.hpp>

#include <map>

namespace minder::server {

RecordedGallery::RecordedGallery(const std::vector<GallerySnapshot>& snapshots) {
  // Consecutive snapshots that name the same file share one deserialised recogniser.
  std::map<std::filesystem::path, std::shared_ptr<const core::recognize::Recognizer>> recognizers;
  for (const auto& s : snapshots) {
    const auto known = s.model_file ? recognizers.find(*s.model_file) : recognizers.end();
    if (known == recognizers.end()) {
      auto model = load_gallery_model(s);
      if (s.model_file) recognizers.emplace(*s.model_file, model->recognizer);
      models_.push_back({s.from_seq, std::move(model)});
      continue;
    }
    GallerySnapshot people_only = s;
    people_only.model_file.reset();
    auto model = std::make_shared<core::recognize::RecognitionModel>(*load_gallery_model(people_only));
    model->recognizer = known->second;
    models_.push_back({s.from_seq, std::move(model)});
  }
}

void RecordedGallery::advance_to(std::uint64_t seq, core::recognize::ModelHolder& models) {
  std::size_t last = next_;
  while (last < models_.size() && models_[last].from_seq <= seq) ++last;
  if (last == next_) return;
  models.store(models_[last - 1].model);
  next_ = last;
}

}  // namespace minder::server
