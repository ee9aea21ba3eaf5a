// RefreshScheduler: which tracks get the expensive per-track step on a frame — the budget per
// frame, new tracks first, the longest waiting next, the minimum interval, and forgetting.
#include <minder/core/track/refresh_scheduler.hpp>

#include <gtest/gtest.h>

#include <map>
#include <stdexcept>

using minder::core::track::RefreshScheduler;

TEST(RefreshScheduler, WithoutLimitsEveryTrackEveryFrame) {
  RefreshScheduler s(0, 1);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(s.select({4, 2, 9}), (std::vector<int>{4, 2, 9}));
}

TEST(RefreshScheduler, BudgetServesTracksRoundRobinLongestWaitingFirst) {
  RefreshScheduler s(2, 1);
  EXPECT_EQ(s.select({1, 2, 3, 4, 5}), (std::vector<int>{1, 2}));
  EXPECT_EQ(s.select({1, 2, 3, 4, 5}), (std::vector<int>{3, 4}));
  // 5 never refreshed, then 1 waited longest (frame 0) ahead of 2 (also frame 0, higher id).
  EXPECT_EQ(s.select({1, 2, 3, 4, 5}), (std::vector<int>{1, 5}));
  EXPECT_EQ(s.select({1, 2, 3, 4, 5}), (std::vector<int>{2, 3}));
}

TEST(RefreshScheduler, ANewTrackJumpsTheQueue) {
  RefreshScheduler s(1, 1);
  EXPECT_EQ(s.select({1, 2}), (std::vector<int>{1}));
  EXPECT_EQ(s.select({1, 2, 7}), (std::vector<int>{2}));  // 2 and 7 both never refreshed: lower id
  EXPECT_EQ(s.select({1, 2, 7}), (std::vector<int>{7}));
  EXPECT_EQ(s.select({1, 2, 7, 8}), (std::vector<int>{8}));
}

TEST(RefreshScheduler, MinimumIntervalHoldsEvenWithBudgetToSpare) {
  RefreshScheduler s(0, 3);
  std::vector<int> refreshed_at;
  for (int k = 0; k < 9; ++k)
    if (!s.select({5}).empty()) refreshed_at.push_back(k);
  EXPECT_EQ(refreshed_at, (std::vector<int>{0, 3, 6}));
}

TEST(RefreshScheduler, EveryTrackIsServedWithinCeilOfTracksOverBudget) {
  RefreshScheduler s(3, 1);
  const std::vector<int> ids{1, 2, 3, 4, 5, 6, 7, 8};
  std::map<int, int> last;
  for (int k = 0; k < 40; ++k) {
    const auto chosen = s.select(ids);
    EXPECT_EQ(chosen.size(), 3u);
    for (const int id : chosen) {
      if (last.count(id)) {
        EXPECT_LE(k - last[id], 3) << "track " << id << " at frame " << k;
      }
      last[id] = k;
    }
  }
  EXPECT_EQ(last.size(), ids.size());
}

TEST(RefreshScheduler, ForgetsTracksThatLeave) {
  RefreshScheduler s(1, 1);
  EXPECT_EQ(s.select({1, 2}), (std::vector<int>{1}));
  EXPECT_EQ(s.select({2}), (std::vector<int>{2}));
  // 1 was absent: it comes back as never refreshed and goes first.
  EXPECT_EQ(s.select({1, 2}), (std::vector<int>{1}));
}

TEST(RefreshScheduler, RejectsBadParameters) {
  EXPECT_THROW(RefreshScheduler(-1, 1), std::invalid_argument);
  EXPECT_THROW(RefreshScheduler(1, 0), std::invalid_argument);
}
