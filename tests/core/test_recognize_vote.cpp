#include <minder/core/recognize/vote.hpp>

#include <gtest/gtest.h>

namespace {

using minder::core::recognize::IdentityVote;
using minder::core::recognize::VoteParams;
constexpr std::nullopt_t kStranger = std::nullopt;

TEST(IdentityVote, StartsAsStrangerAndNeedsMinVotesToDecide) {
  IdentityVote v(VoteParams{10, 3});
  EXPECT_FALSE(v.current());
  EXPECT_EQ(v.cast(), 0);
  v.add(7);
  v.add(7);
  EXPECT_FALSE(v.current());
  v.add(7);
  EXPECT_EQ(v.current(), 7);
  EXPECT_EQ(v.votes(), 3);
  EXPECT_DOUBLE_EQ(v.share(), 1.0);
}

TEST(IdentityVote, OneBadFrameNeverFlipsTheIdentity) {
  IdentityVote v(VoteParams{10, 3});
  for (int i = 0; i < 10; ++i) v.add(7);
  v.add(9);
  v.add(kStranger);
  EXPECT_EQ(v.current(), 7);
  EXPECT_EQ(v.votes(), 8);
  EXPECT_EQ(v.cast(), 10);
  EXPECT_DOUBLE_EQ(v.share(), 0.8);
}

TEST(IdentityVote, DissentCountsTheLatestResultsAgainstTheIdentity) {
  IdentityVote v(VoteParams{10, 3});
  for (int i = 0; i < 6; ++i) v.add(7);
  EXPECT_EQ(v.dissent(), 0);
  v.add(kStranger);
  v.add(9);
  EXPECT_EQ(v.current(), 7);  // the vote has not turned...
  EXPECT_EQ(v.dissent(), 2);  // ...but the face has stopped looking like 7
  v.add(7);
  EXPECT_EQ(v.dissent(), 0);
}

TEST(IdentityVote, StrangerVotesOutvoteANameOnlyByTheUnnameRatio) {
  IdentityVote v(VoteParams{10, 3});  // unname_ratio 2 by default
  for (int i = 0; i < 6; ++i) v.add(7);
  ASSERT_EQ(v.current(), 7);
  for (int i = 0; i < 6; ++i) v.add(kStranger);  // window: 4 x 7, 6 x stranger: not twice 7's votes
  EXPECT_EQ(v.current(), 7);
  v.add(kStranger);  // 3 x 7, 7 x stranger
  EXPECT_FALSE(v.current());
  EXPECT_EQ(v.votes(), 7);
}

TEST(IdentityVote, PlainMajorityUnnamesWithRatioOne) {
  IdentityVote v(VoteParams{.window = 10, .min_votes = 3, .unname_ratio = 1.0});
  for (int i = 0; i < 6; ++i) v.add(7);
  for (int i = 0; i < 5; ++i) v.add(kStranger);  // 5 x 7, 5 x stranger: a tie keeps 7
  EXPECT_EQ(v.current(), 7);
  v.add(kStranger);  // 4 x 7, 6 x stranger
  EXPECT_FALSE(v.current());
}

// A named face recognised on only about half of its frames (far, turned, half hidden: just beyond
// its threshold on the others) keeps its name; the same face replaced by a stranger's (a tracker
// swap) loses it within the window.
TEST(IdentityVote, ANameSeenNearItsThresholdIsKeptAndASwapStillUnnames) {
  IdentityVote v(VoteParams{10, 3});
  for (int i = 0; i < 10; ++i) v.add(7);
  const std::optional<std::int64_t> noisy[] = {kStranger, 7, kStranger, kStranger, 7, kStranger, 7, kStranger, kStranger, 7};
  for (int round = 0; round < 5; ++round)
    for (const auto& r : noisy) {
      v.add(r);
      ASSERT_EQ(v.current(), 7) << "round " << round;
    }
  int strangers = 0;
  while (v.current() && strangers < 10) v.add(kStranger), ++strangers;
  EXPECT_FALSE(v.current());
  EXPECT_LE(strangers, 7);
}

TEST(IdentityVote, AnotherNameReplacesANameOnAPlainMajority) {
  IdentityVote v(VoteParams{10, 3});
  for (int i = 0; i < 10; ++i) v.add(7);
  for (int i = 0; i < 5; ++i) v.add(9);  // 5 x 7, 5 x 9: a tie keeps 7
  EXPECT_EQ(v.current(), 7);
  v.add(9);
  EXPECT_EQ(v.current(), 9);
}

TEST(IdentityVote, WindowForgetsOldResults) {
  IdentityVote v(VoteParams{4, 2});
  for (int i = 0; i < 4; ++i) v.add(1);
  for (int i = 0; i < 3; ++i) v.add(2);
  EXPECT_EQ(v.current(), 2);
  EXPECT_EQ(v.cast(), 4);
  EXPECT_EQ(v.votes(), 3);
}

TEST(IdentityVote, RejectsBadParams) {
  EXPECT_THROW(IdentityVote(VoteParams{0, 1}), std::invalid_argument);
  EXPECT_THROW(IdentityVote(VoteParams{5, 6}), std::invalid_argument);
  EXPECT_THROW(IdentityVote(VoteParams{.window = 5, .min_votes = 3, .unname_ratio = 0.5}), std::invalid_argument);
}

}  // namespace
