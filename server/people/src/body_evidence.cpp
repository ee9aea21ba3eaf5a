#include <minder/server/people/body_evidence.hpp>

#include <algorithm>

namespace minder::server {

namespace people = core::people;

void BodyEvidence::learn(const people::BinnedImage& image, const std::vector<NamedFace>& faces) {
  for (const auto& f : faces)
    models_.try_emplace(f.person_id, params_.learning)
        .first->second.learn(people::describe(image, people::torso_box(f.box, params_.geometry), params_.appearance));
}

bool BodyEvidence::knows(std::int64_t person_id) const {
  const auto it = models_.find(person_id);
  return it != models_.end() && it->second.ready();
}

std::vector<BodyClaim> BodyEvidence::claims(const people::BinnedImage& image, const people::CameraView& camera,
                                            const std::vector<NamedFace>& faces) const {
  std::vector<const people::BodyAppearance*> known;
  std::vector<std::int64_t> ids;
  for (const auto& [id, model] : models_)
    if (model.ready()) known.push_back(&model.appearance()), ids.push_back(id);
  std::vector<BodyClaim> out;
  for (std::size_t k = 0; k < known.size(); ++k) {
    if (std::any_of(faces.begin(), faces.end(), [&](const NamedFace& f) { return f.person_id == ids[k]; })) continue;
    for (const auto& s : people::find_bodies(image, *known[k], camera, params_.search, params_.appearance, params_.geometry))
      if (people::identify(people::describe(image, s.box, params_.appearance), known, params_.identify) == k) {
        out.push_back({ids[k], s.bearing_deg, s.similarity});
        break;
      }
  }
  return out;
}

}  // namespace minder::server
