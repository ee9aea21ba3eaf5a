#include <minder/core/recognize/stranger_groups.hpp>

#include <cmath>
#include <stdexcept>

namespace minder::core::recognize {

StrangerGroups::StrangerGroups(StrangerGroupParams params, std::map<std::int64_t, StrangerGroup> groups)
    : params_(params), groups_(std::move(groups)) {
  if (!(params_.max_distance > 0)) throw std::invalid_argument("stranger groups: max_distance must be > 0");
}

std::optional<GroupMatch> StrangerGroups::match(const Descriptor& face) const {
  std::optional<GroupMatch> best;
  for (const auto& [id, g] : groups_) {
    if (g.centroid.size() != face.size()) continue;  // described another way (crop size changed)
    const double d = descriptor_distance(g.centroid, face);
    if (d <= params_.max_distance && (!best || d < best->distance)) best = GroupMatch{id, d};
  }
  return best;
}

const StrangerGroup& StrangerGroups::absorb(std::int64_t id, const Descriptor& face) {
  StrangerGroup& g = groups_.at(id);
  g = merged(g, face);
  return g;
}

const StrangerGroup& StrangerGroups::add(std::int64_t id, const Descriptor& face) {
  return groups_[id] = StrangerGroup{face, 1};
}

StrangerGroup merged(const StrangerGroup& group, const Descriptor& face) {
  if (group.centroid.size() != face.size()) throw std::invalid_argument("stranger groups: descriptor length differs");
  StrangerGroup out{group.centroid, group.members + 1};
  const double w = 1.0 / out.members;
  double norm = 0;
  for (std::size_t i = 0; i < face.size(); ++i) {
    out.centroid[i] = static_cast<float>(out.centroid[i] + w * (face[i] - out.centroid[i]));
    norm += static_cast<double>(out.centroid[i]) * out.centroid[i];
  }
  if (norm > 0)
    for (float& x : out.centroid) x = static_cast<float>(x / std::sqrt(norm));
  return out;
}

}  // namespace minder::core::recognize
