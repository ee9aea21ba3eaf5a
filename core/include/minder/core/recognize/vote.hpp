// Per-track identity vote (Fahn & Wang): the identity of a track is decided by the last `window`
// recognition results, a NULL result (stranger) being a vote too (weighted below). The decided
// identity changes only when another answer out-votes it within the window and has at least
// `min_votes` votes, so one bad frame never flips a track. A stranger result against a named
// identity is weaker evidence than a name: thresholds are set so that a stranger's face is
// rarely named, so the misses (a named face seen far, turned or half hidden, just beyond its
// threshold) are far more common than false names. A named identity therefore turns stranger
// only when the stranger results out-number its own votes `unname_ratio` times; a name
// replaces another name, or the stranger, on a plain majority.
// Not thread-safe: one per track, used on the perception strand.
#pragma once

#include <cstdint>
#include <deque>
#include <optional>

namespace minder::core::recognize {

struct VoteParams {
  int window = 10;    // results remembered
  int min_votes = 3;  // votes an answer needs before it can replace the current one
  // Stranger results needed per vote of a named identity to turn it stranger (1 = plain majority).
  double unname_ratio = 2.0;

  bool operator==(const VoteParams&) const = default;
};

class IdentityVote {
 public:
  explicit IdentityVote(VoteParams params = {});

  // One recognition result: a person id, or empty for a stranger.
  void add(std::optional<std::int64_t> person);

  // The decided identity: empty = stranger (also before any vote).
  [[nodiscard]] const std::optional<std::int64_t>& current() const { return current_; }
  [[nodiscard]] int votes() const { return count(current_); }  // behind current()
  [[nodiscard]] int cast() const { return static_cast<int>(results_.size()); }
  // The newest results in a row that differ from current(): how long the face in the box has
  // stopped looking like the decided identity (a swap at a crossing shows here before the vote
  // turns).
  [[nodiscard]] int dissent() const;
  [[nodiscard]] double share() const {
    return results_.empty() ? 0.0 : static_cast<double>(votes()) / static_cast<double>(cast());
  }

 private:
  [[nodiscard]] int count(const std::optional<std::int64_t>& who) const;

  VoteParams params_;
  std::deque<std::optional<std::int64_t>> results_;
  std::optional<std::int64_t> current_;
};

}  // namespace minder::core::recognize
