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
    std::vector<people::BodySighting> theirs;  // the sightings identify() gives to k, most similar first
    for (const auto& s : people::find_bodies(image, *known[k], camera, params_.search, params_.appearance, params_.geometry))
      if (people::identify(people::describe(image, s.box, params_.appearance), known, params_.identify) == k) theirs.push_back(s);
    if (!theirs.empty() && !rivalled(theirs)) out.push_back({ids[k], theirs.front().bearing_deg, theirs.front().similarity});
  }
  return out;
}

bool BodyEvidence::rivalled(const std::vector<people::BodySighting>& theirs) const {
  const auto& best = theirs.front();
  const auto apart = [&](const cv::Rect2f& b) { return b.x >= best.box.x + best.box.width || best.box.x >= b.x + b.width; };
  return std::any_of(theirs.begin() + 1, theirs.end(), [&](const people::BodySighting& s) {
    return apart(s.box) && s.similarity > best.similarity - params_.identify.margin;
  });
}

}  // namespace minder::server
