// Who may do what: the roles bearer tokens grant and the rule that decides whether a role may use
// a route of a given access level.
//
// Tokens are held only as SHA-256 digests and compared digest to digest in constant time, so
// neither a token's text nor its length can be learnt from timing, and a memory dump of the
// rules holds no token. A token is named in logs only by its fingerprint (the first 8 hex
// digits of its SHA-256), never by its text.
//
// Pure values and functions; thread-safe.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace minder::api {

// open: never needs a token; read: looking (GETs, the stream); write: changing anything.
enum class Access { open, read, write };

// What a request's bearer token is: none sent, the read-only viewer token, the write token, or a
// token that is neither.
enum class Role { none, read, write, invalid };
[[nodiscard]] const char* to_string(Role r);

// The caller of one request: its role and, when it sent a token, that token's fingerprint.
struct Caller {
  Role role = Role::none;
  std::optional<std::string> fingerprint;
};

using Digest = std::array<unsigned char, 32>;
[[nodiscard]] Digest sha256(std::string_view data);
// The first 8 hex digits of the token's SHA-256: enough to tell tokens apart in an audit log,
// far too little to recover or guess the token from.
[[nodiscard]] std::string token_fingerprint(std::string_view token);
// A token as a config holds it: its text, or its hash "sha256:" followed by the 64 lower-case hex
// digits of its SHA-256 (what a persisted token is stored as, so the file never holds the token).
// hashed_token() gives the hashed form of either (a hashed one unchanged); configured_digest()
// the digest to compare a bearer token's against. is_hashed_token() tells the forms apart: a
// value that starts with "sha256:" but is not followed by exactly 64 hex digits is neither
// (malformed_hashed_token() says so, for the config checks).
inline constexpr std::string_view kHashedTokenPrefix = "sha256:";
[[nodiscard]] bool is_hashed_token(std::string_view configured);
[[nodiscard]] bool malformed_hashed_token(std::string_view configured);
[[nodiscard]] std::string hashed_token(std::string_view configured);
[[nodiscard]] Digest configured_digest(std::string_view configured);
// Equality whose running time depends on the lengths only, never on where the inputs differ.
[[nodiscard]] bool constant_time_equal(std::string_view a, std::string_view b);

class AccessRules {
 public:
  // The tokens in their configured form (plain or hashed, see configured_digest()).
  // `network`: the server listens beyond loopback, so reads need a token as well as writes.
  AccessRules(std::optional<std::string_view> write_token = std::nullopt,
              std::optional<std::string_view> read_token = std::nullopt, bool network = false);

  [[nodiscard]] Caller identify(const std::optional<std::string>& bearer) const;
  // Reads need a token beyond loopback or once a read token is configured; writes need the
  // write token beyond loopback or once one is configured. The read token never writes.
  [[nodiscard]] bool permits(Access access, Role role) const;

 private:
  std::optional<Digest> write_;
  std::optional<Digest> read_;
  bool network_ = false;
};

}  // namespace minder::api
