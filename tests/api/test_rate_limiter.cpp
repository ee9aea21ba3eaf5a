// The per-client token bucket behind 429: bursts, refill, the wait it reports, independent
// clients, the bound on remembered clients. The clock is passed in, so nothing sleeps.
#include <minder/api/rate_limiter.hpp>

#include <gtest/gtest.h>

namespace {

using minder::api::RateLimit;
using minder::api::RateLimiter;
using namespace std::chrono_literals;

TEST(RateLimiter, AdmitsABurstThenRefusesWithTheWaitForTheNextToken) {
  RateLimiter limiter;
  const RateLimit limit{2.0, 3.0};
  const auto t0 = RateLimiter::Clock::time_point{} + 1h;
  for (int i = 0; i < 3; ++i) EXPECT_FALSE(limiter.admit("10.0.0.1", limit, t0)) << i;
  const auto wait = limiter.admit("10.0.0.1", limit, t0);
  ASSERT_TRUE(wait);
  EXPECT_DOUBLE_EQ(*wait, 0.5);  // one token at 2 per second
  // A quarter second later half a token is back: still refused, a quarter second to go.
  const auto later = limiter.admit("10.0.0.1", limit, t0 + 250ms);
  ASSERT_TRUE(later);
  EXPECT_NEAR(*later, 0.25, 1e-9);
  EXPECT_FALSE(limiter.admit("10.0.0.1", limit, t0 + 500ms));
  EXPECT_TRUE(limiter.admit("10.0.0.1", limit, t0 + 500ms));
}

TEST(RateLimiter, RefillsNoFurtherThanTheBurst) {
  RateLimiter limiter;
  const RateLimit limit{10.0, 2.0};
  const auto t0 = RateLimiter::Clock::time_point{} + 1h;
  EXPECT_FALSE(limiter.admit("a", limit, t0));
  // An hour of quiet buys two requests, not 36000.
  const auto t1 = t0 + 1h;
  EXPECT_FALSE(limiter.admit("a", limit, t1));
  EXPECT_FALSE(limiter.admit("a", limit, t1));
  EXPECT_TRUE(limiter.admit("a", limit, t1));
}

TEST(RateLimiter, ClientsHaveTheirOwnBuckets) {
  RateLimiter limiter;
  const RateLimit limit{1.0, 1.0};
  const auto t0 = RateLimiter::Clock::time_point{} + 1h;
  EXPECT_FALSE(limiter.admit("a", limit, t0));
  EXPECT_TRUE(limiter.admit("a", limit, t0));
  EXPECT_FALSE(limiter.admit("b", limit, t0));
}

TEST(RateLimiter, ZeroRateMeansNoLimit) {
  RateLimiter limiter;
  const auto t0 = RateLimiter::Clock::time_point{} + 1h;
  for (int i = 0; i < 1000; ++i) ASSERT_FALSE(limiter.admit("a", RateLimit{0.0, 1.0}, t0));
  EXPECT_EQ(limiter.clients(), 0u);
}

TEST(RateLimiter, RemembersABoundedNumberOfClients) {
  RateLimiter limiter;
  const RateLimit limit{1.0, 5.0};
  const auto t0 = RateLimiter::Clock::time_point{} + 1h;
  for (std::size_t i = 0; i < RateLimiter::kMaxClients; ++i) (void)limiter.admit(std::to_string(i) + "c", limit, t0);
  EXPECT_EQ(limiter.clients(), RateLimiter::kMaxClients);
  // Ten seconds on, every bucket is full again: a new client's arrival forgets them.
  (void)limiter.admit("new", limit, t0 + 10s);
  EXPECT_EQ(limiter.clients(), 1u);
  // Busy clients are not forgotten by the first pass, but the bound still holds.
  RateLimiter busy;
  for (std::size_t i = 0; i < RateLimiter::kMaxClients + 10; ++i) (void)busy.admit(std::to_string(i) + "c", limit, t0);
  EXPECT_LE(busy.clients(), RateLimiter::kMaxClients);
}

}  // namespace
