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

TEST(IdentityVote, StrangerVotesCountAndCanOutvote) {
  IdentityVote v(VoteParams{10, 3});
  for (int i = 0; i < 6; ++i) v.add(7);
  ASSERT_EQ(v.current(), 7);
  for (int i = 0; i < 5; ++i) v.add(kStranger);  // window: 5 x 7, 5 x stranger: a tie keeps 7
  EXPECT_EQ(v.current(), 7);
  v.add(kStranger);  // 4 x 7, 6 x stranger
  EXPECT_FALSE(v.current());
  EXPECT_EQ(v.votes(), 6);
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
}

}  // namespace
