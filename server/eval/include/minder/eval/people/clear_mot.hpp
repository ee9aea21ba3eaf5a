// CLEAR-MOT for planar people tracks, per scan, as the leg-tracker benchmarks score it: last
// scan's matches are kept while they stay within the gate, the remaining people and tracks are
// matched by a global assignment on Euclidean distance (a match counts only below the gate), an
// unmatched track is a false positive, an unmatched person a miss, and a match whose track or
// person was last matched to another is an identity switch. Value type; not thread-safe.
#pragma once

#include <Eigen/Core>

#include <map>
#include <vector>

namespace minder::core::people {

struct Labelled {
  int id = 0;
  Eigen::Vector2d position{0.0, 0.0};
};

struct ClearMotResult {
  long long objects = 0;        // ground-truth person-scans (= matches + id_switches + misses)
  long long matches = 0;        // correct assignments: matched, and to the same partner as before
  long long id_switches = 0;
  long long misses = 0;
  long long false_positives = 0;
  double distance_sum_m = 0.0;  // over every match, id switches included
  long long distance_count = 0;

  [[nodiscard]] double mota() const;  // 1 - (id_switches + misses + false_positives) / objects
  [[nodiscard]] double motp_m() const;  // mean distance of the matches
};

class ClearMotScore {
 public:
  explicit ClearMotScore(double gate_m = 0.75) : gate_m_(gate_m) {}
  // One scan: the labelled people and the reported tracks, in one frame.
  void add(const std::vector<Labelled>& truth, const std::vector<Labelled>& tracks);
  [[nodiscard]] const ClearMotResult& result() const { return r_; }

 private:
  double gate_m_;
  ClearMotResult r_;
  std::map<int, int> previous_;  // track id -> person id it was last matched to
};

}  // namespace minder::core::people
