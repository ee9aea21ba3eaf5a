// The per-client request rate limit (api.rate_limit_per_s, api.rate_limit_burst): one token
// bucket per client address, holding at most `burst` tokens and refilled at `per_s` tokens a
// second. A request takes a token; a request that finds the bucket empty is refused and told how
// long until the next token (the 429's Retry-After).
//
// Memory is bounded: beyond kMaxClients addresses, buckets that have refilled completely (their
// clients went quiet) are forgotten, which loses nothing since a full bucket is the initial state;
// if every one of them is busy, all are forgotten.
//
// Thread-safety: admit() is thread-safe (one mutex, a few arithmetic operations). The clock is
// passed in, so tests need no sleeping.
#pragma once

#include <chrono>
#include <cstddef>
#include <mutex>
#include <optional>
#include <string>
#include <unordered_map>

namespace minder::api {

struct RateLimit {
  double per_s = 0;   // tokens added per second; 0 = no limit
  double burst = 1;   // bucket size: requests a quiet client may send at once

  bool operator==(const RateLimit&) const = default;
};

class RateLimiter {
 public:
  using Clock = std::chrono::steady_clock;
  static constexpr std::size_t kMaxClients = 4096;

  // nullopt: admitted (a token was taken). Otherwise the seconds until a token is available.
  [[nodiscard]] std::optional<double> admit(const std::string& client, const RateLimit& limit, Clock::time_point now);
  [[nodiscard]] std::size_t clients() const;

 private:
  struct Bucket {
    double tokens = 0;
    Clock::time_point updated;
  };
  void forget_full_buckets(const RateLimit& limit, Clock::time_point now);

  mutable std::mutex mutex_;
  std::unordered_map<std::string, Bucket> buckets_;
};

}  // namespace minder::api
