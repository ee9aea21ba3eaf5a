#include <minder/api/rate_limiter.hpp>

#include <algorithm>

namespace minder::api {

namespace {

double refilled(double tokens, RateLimiter::Clock::time_point from, RateLimiter::Clock::time_point to,
                const RateLimit& limit) {
  const double elapsed = std::chrono::duration<double>(to - from).count();
  return std::min(limit.burst, tokens + std::max(0.0, elapsed) * limit.per_s);
}

}  // namespace

std::optional<double> RateLimiter::admit(const std::string& client, const RateLimit& limit, Clock::time_point now) {
  if (limit.per_s <= 0) return std::nullopt;
  std::lock_guard lock(mutex_);
  auto it = buckets_.find(client);
  if (it == buckets_.end()) {
    if (buckets_.size() >= kMaxClients) forget_full_buckets(limit, now);
    // More busy clients than that (a flood from many addresses): the bound on memory wins over
    // their history, and everyone starts again from a full bucket.
    if (buckets_.size() >= kMaxClients) buckets_.clear();
    it = buckets_.emplace(client, Bucket{limit.burst, now}).first;
  }
  Bucket& b = it->second;
  b.tokens = refilled(b.tokens, b.updated, now, limit);
  b.updated = now;
  if (b.tokens >= 1.0) {
    b.tokens -= 1.0;
    return std::nullopt;
  }
  return (1.0 - b.tokens) / limit.per_s;
}

std::size_t RateLimiter::clients() const {
  std::lock_guard lock(mutex_);
  return buckets_.size();
}

void RateLimiter::forget_full_buckets(const RateLimit& limit, Clock::time_point now) {
  std::erase_if(buckets_, [&](const auto& kv) {
    return refilled(kv.second.tokens, kv.second.updated, now, limit) >= limit.burst;
  });
}

}  // namespace minder::api
