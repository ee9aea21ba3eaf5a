// Which tracks get an expensive per-track step (a region detection, a landmark fit) on this
// frame, so that the per-frame cost stays bounded however many faces are in view.
//
// select() is called once per frame with the ids of the tracks that could be refreshed. A track
// is eligible when it has never been refreshed or was refreshed at least `min_interval` frames
// ago; of the eligible tracks, the ones never refreshed come first, then the longest waiting
// (ties by id), and at most `budget` are chosen (0 = no limit). Ids absent from a call are
// forgotten (a new track with an old id would start fresh, but track ids are never reused).
// With n tracks every track is refreshed at least every max(min_interval, ceil(n / budget))
// frames. Deterministic; not thread-safe (one owner, the stage that uses it).
#pragma once

#include <cstdint>
#include <map>
#include <vector>

namespace minder::core::track {

class RefreshScheduler {
 public:
  // Throws std::invalid_argument when budget < 0 or min_interval < 1.
  RefreshScheduler(int budget, int min_interval);

  // Advances one frame and returns the chosen ids, in the order given.
  [[nodiscard]] std::vector<int> select(const std::vector<int>& ids);

 private:
  int budget_;
  int min_interval_;
  std::uint64_t frame_ = 0;
  std::map<int, std::uint64_t> last_;  // id -> frame of its last refresh
};

}  // namespace minder::core::track
