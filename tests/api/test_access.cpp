// Tokens and roles: SHA-256 against its published test vector, the fingerprint, the
// constant-time comparison, and the access rule for every access level × role × setting.
#include <minder/api/access.hpp>

#include <gtest/gtest.h>

#include <string>

namespace {

using minder::api::Access;
using minder::api::AccessRules;
using minder::api::Role;

std::string hex(const minder::api::Digest& d) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out;
  for (unsigned char c : d) out += {kHex[c >> 4], kHex[c & 0xF]};
  return out;
}

TEST(Access, Sha256MatchesTheFipsTestVector) {
  EXPECT_EQ(hex(minder::api::sha256("abc")), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(hex(minder::api::sha256("")), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
}

TEST(Access, FingerprintIsTheFirstEightHexDigitsOfTheDigest) {
  EXPECT_EQ(minder::api::token_fingerprint("abc"), "ba7816bf");
  EXPECT_NE(minder::api::token_fingerprint("write-token-1"), minder::api::token_fingerprint("write-token-2"));
  EXPECT_EQ(minder::api::token_fingerprint("write-token-1").find("write"), std::string::npos);
}

TEST(Access, ConstantTimeEqualTellsEveryDifference) {
  using minder::api::constant_time_equal;
  EXPECT_TRUE(constant_time_equal("", ""));
  EXPECT_TRUE(constant_time_equal("secret-token", "secret-token"));
  EXPECT_FALSE(constant_time_equal("secret-token", "Secret-token"));  // first byte
  EXPECT_FALSE(constant_time_equal("secret-token", "secret-tokeN"));  // last byte
  EXPECT_FALSE(constant_time_equal("secret-token", "secret-toke"));   // shorter
  EXPECT_FALSE(constant_time_equal("secret-token", "secret-token!"));  // longer
  EXPECT_FALSE(constant_time_equal(std::string("a\0b", 3), std::string("a\0c", 3)));  // past a NUL
}

TEST(Access, IdentifyGivesTheRoleAndTheFingerprintOfWhatWasSent) {
  const AccessRules rules("write-token-1", "read-token-1");
  EXPECT_EQ(rules.identify(std::nullopt).role, Role::none);
  EXPECT_FALSE(rules.identify(std::nullopt).fingerprint);
  EXPECT_EQ(rules.identify("write-token-1").role, Role::write);
  EXPECT_EQ(rules.identify("read-token-1").role, Role::read);
  EXPECT_EQ(rules.identify("read-token-").role, Role::invalid);
  EXPECT_EQ(rules.identify("write-token-1").fingerprint, minder::api::token_fingerprint("write-token-1"));
  EXPECT_EQ(rules.identify("guess").fingerprint, minder::api::token_fingerprint("guess"));
}

struct Case {
  const char* setting;
  AccessRules rules;
  // Whether none, read, write, invalid may use a read route, then a write route.
  bool read[4];
  bool write[4];
};

TEST(Access, PermitsFollowsTheRuleForEverySetting) {
  const Case cases[] = {
      {"loopback, no tokens: open", AccessRules(), {true, true, true, true}, {true, true, true, true}},
      {"loopback, write token: reads open", AccessRules("w-token-1"), {true, true, true, true}, {false, false, true, false}},
      {"loopback, both tokens", AccessRules("w-token-1", "r-token-1"), {false, true, true, false}, {false, false, true, false}},
      {"network, write token", AccessRules("w-token-1", std::nullopt, true), {false, true, true, false}, {false, false, true, false}},
      {"network, both tokens", AccessRules("w-token-1", "r-token-1", true), {false, true, true, false}, {false, false, true, false}},
  };
  const Role roles[] = {Role::none, Role::read, Role::write, Role::invalid};
  for (const auto& c : cases)
    for (int i = 0; i < 4; ++i) {
      EXPECT_TRUE(c.rules.permits(Access::open, roles[i])) << c.setting << " " << to_string(roles[i]);
      EXPECT_EQ(c.rules.permits(Access::read, roles[i]), c.read[i]) << c.setting << " read by " << to_string(roles[i]);
      EXPECT_EQ(c.rules.permits(Access::write, roles[i]), c.write[i]) << c.setting << " write by " << to_string(roles[i]);
    }
}

}  // namespace
