#include <minder/api/access.hpp>

#include <openssl/evp.h>

#include <stdexcept>

namespace minder::api {

const char* to_string(Role r) {
  switch (r) {
    case Role::none: return "none";
    case Role::read: return "read";
    case Role::write: return "write";
    case Role::invalid: return "invalid";
  }
  return "invalid";
}

Digest sha256(std::string_view data) {
  Digest d{};
  unsigned int size = 0;
  if (EVP_Digest(data.data(), data.size(), d.data(), &size, EVP_sha256(), nullptr) != 1 || size != d.size())
    throw std::runtime_error("SHA-256 failed");
  return d;
}

namespace {

constexpr char kHex[] = "0123456789abcdef";

std::string hex(const Digest& d, std::size_t bytes) {
  std::string out;
  for (std::size_t i = 0; i < bytes; ++i) {
    out.push_back(kHex[d[i] >> 4]);
    out.push_back(kHex[d[i] & 0xF]);
  }
  return out;
}

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

}  // namespace

std::string token_fingerprint(std::string_view token) { return hex(sha256(token), 4); }

bool is_hashed_token(std::string_view configured) {
  if (!configured.starts_with(kHashedTokenPrefix)) return false;
  const auto digits = configured.substr(kHashedTokenPrefix.size());
  if (digits.size() != 2 * Digest{}.size()) return false;
  for (char c : digits)
    if (hex_value(c) < 0) return false;
  return true;
}

bool malformed_hashed_token(std::string_view configured) {
  return configured.starts_with(kHashedTokenPrefix) && !is_hashed_token(configured);
}

std::string hashed_token(std::string_view configured) {
  if (is_hashed_token(configured)) return std::string(configured);
  return std::string(kHashedTokenPrefix) + hex(sha256(configured), Digest{}.size());
}

Digest configured_digest(std::string_view configured) {
  if (!is_hashed_token(configured)) return sha256(configured);
  const auto digits = configured.substr(kHashedTokenPrefix.size());
  Digest d{};
  for (std::size_t i = 0; i < d.size(); ++i)
    d[i] = static_cast<unsigned char>(hex_value(digits[2 * i]) << 4 | hex_value(digits[2 * i + 1]));
  return d;
}

bool constant_time_equal(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  // Every byte is looked at, whatever the first difference; volatile keeps the compiler from
  // turning the loop into an early exit.
  volatile unsigned char diff = 0;
  for (std::size_t i = 0; i < a.size(); ++i) diff = diff | static_cast<unsigned char>(a[i] ^ b[i]);
  return diff == 0;
}

AccessRules::AccessRules(std::optional<std::string_view> write_token, std::optional<std::string_view> read_token,
                         bool network)
    : network_(network) {
  if (write_token) write_ = configured_digest(*write_token);
  if (read_token) read_ = configured_digest(*read_token);
}

Caller AccessRules::identify(const std::optional<std::string>& bearer) const {
  if (!bearer) return {};
  const Digest given = sha256(*bearer);
  auto same = [&given](const std::optional<Digest>& d) {
    return d && constant_time_equal({reinterpret_cast<const char*>(given.data()), given.size()},
                                    {reinterpret_cast<const char*>(d->data()), d->size()});
  };
  // Both are compared, so the time does not tell which token matched.
  const bool write = same(write_);
  const bool read = same(read_);
  return {write ? Role::write : read ? Role::read : Role::invalid, token_fingerprint(*bearer)};
}

bool AccessRules::permits(Access access, Role role) const {
  switch (access) {
    case Access::open: return true;
    case Access::read: return role == Role::write || role == Role::read || (!network_ && !read_);
    case Access::write: return role == Role::write || (!network_ && !write_ && !read_);
  }
  return false;
}

}  // namespace minder::api
