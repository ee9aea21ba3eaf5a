// Online grouping of faces nobody enrolled into anonymous people ("stranger 7").
//
// Each group keeps the centroid of its members' descriptors (face_descriptor.hpp). A new face
// joins the group whose centroid is nearest, when that is within `max_distance`, and moves the
// centroid (the running mean of its members, scaled back to unit length); otherwise it starts a
// group of its own. Ties go to the lowest id, so the same faces in the same order always give
// the same groups. Ids are the caller's (the gallery's row ids): match() says where a face
// belongs, absorb() or add() records it.
//
// `max_distance` trades fragmentation (one person split over several groups: too tight) against
// impurity (two people in one group: too loose); docs/strangers.md shows both against it.
//
// Not thread-safe: plain state, owned by one thread.
#pragma once

#include <minder/core/recognize/face_descriptor.hpp>

#include <cstdint>
#include <map>
#include <optional>

namespace minder::core::recognize {

struct StrangerGroupParams {
  double max_distance = 0.7;  // to a centroid, in descriptor_distance units (0..2)

  bool operator==(const StrangerGroupParams&) const = default;
};

struct StrangerGroup {
  Descriptor centroid;  // unit length (or zero for a group of textureless crops)
  int members = 0;      // faces merged into the centroid
};

struct GroupMatch {
  std::int64_t id = 0;
  double distance = 0.0;
};

class StrangerGroups {
 public:
  explicit StrangerGroups(StrangerGroupParams params = {}, std::map<std::int64_t, StrangerGroup> groups = {});

  // The nearest group within max_distance, if any.
  [[nodiscard]] std::optional<GroupMatch> match(const Descriptor& face) const;
  // Merges `face` into group `id` and returns the updated group; throws std::out_of_range for an
  // unknown id.
  const StrangerGroup& absorb(std::int64_t id, const Descriptor& face);
  // Starts group `id` with `face` as its only member (replacing any group of that id).
  const StrangerGroup& add(std::int64_t id, const Descriptor& face);
  void remove(std::int64_t id) { groups_.erase(id); }

  [[nodiscard]] const std::map<std::int64_t, StrangerGroup>& groups() const { return groups_; }
  [[nodiscard]] const StrangerGroupParams& params() const { return params_; }

 private:
  StrangerGroupParams params_;
  std::map<std::int64_t, StrangerGroup> groups_;
};

// The running mean of `group` with `face` added, scaled to unit length.
[[nodiscard]] StrangerGroup merged(const StrangerGroup& group, const Descriptor& face);

}  // namespace minder::core::recognize
