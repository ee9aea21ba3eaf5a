// The Host and Origin checks against DNS rebinding and cross-site requests: which names are
// this server's, with and without ports, IPv6 brackets, case and trailing dots, and which
// origins may call it.
#include <minder/api/host_check.hpp>

#include <gtest/gtest.h>

namespace {

using boost::asio::ip::make_address;
using minder::api::host_allowed;
using minder::api::origin_allowed;

const auto kLoopback = make_address("127.0.0.1");
const auto kLan = make_address("192.168.1.20");

TEST(HostCheck, HostNameStripsThePortBracketsCaseAndTrailingDot) {
  EXPECT_EQ(minder::api::host_name("localhost:8080"), "localhost");
  EXPECT_EQ(minder::api::host_name("[::1]:8080"), "::1");
  EXPECT_EQ(minder::api::host_name("[::1]"), "::1");
  EXPECT_EQ(minder::api::host_name("Robot.Local."), "robot.local");
  EXPECT_FALSE(minder::api::host_name(""));
  EXPECT_FALSE(minder::api::host_name(":8080"));
  EXPECT_FALSE(minder::api::host_name("a:b"));
  EXPECT_FALSE(minder::api::host_name("[::1"));
  EXPECT_FALSE(minder::api::host_name("::1"));  // an IPv6 literal needs brackets
  EXPECT_FALSE(minder::api::host_name("a:1:2"));
}

TEST(HostCheck, LoopbackNamesAndAddressesAreAlwaysAllowed) {
  for (const char* h : {"localhost", "localhost:8080", "LOCALHOST", "127.0.0.1", "127.0.0.1:8080", "127.9.8.7:1",
                        "[::1]", "[::1]:8080", "localhost."})
    EXPECT_TRUE(host_allowed(h, kLan, {})) << h;
}

TEST(HostCheck, TheConnectedAddressAndConfiguredNamesAreAllowedNothingElse) {
  EXPECT_TRUE(host_allowed("192.168.1.20:8080", kLan, {}));
  EXPECT_TRUE(host_allowed("192.168.1.20", make_address("::ffff:192.168.1.20"), {}));  // a dual-stack bind
  EXPECT_FALSE(host_allowed("192.168.1.21:8080", kLan, {}));
  EXPECT_TRUE(host_allowed("robot.local:8080", kLoopback, {"robot.local"}));
  EXPECT_TRUE(host_allowed("ROBOT.LOCAL", kLoopback, {"Robot.Local"}));
  for (const char* h : {"evil.example", "evil.example:8080", "localhost.evil.example", "127.0.0.1.evil.example", "",
                        "robot.local.evil.example", "0.0.0.0:8080"})
    EXPECT_FALSE(host_allowed(h, kLoopback, {"robot.local"})) << h;
}

TEST(HostCheck, OriginsOfThisServerOrListedForCorsAreAllowed) {
  EXPECT_TRUE(origin_allowed("http://127.0.0.1:8080", kLoopback, {}, {}));
  EXPECT_TRUE(origin_allowed("http://localhost:5173", kLoopback, {}, {}));
  EXPECT_TRUE(origin_allowed("https://robot.local", kLoopback, {"robot.local"}, {}));
  EXPECT_TRUE(origin_allowed("https://app.example.org", kLoopback, {}, {"https://app.example.org"}));
  for (const char* o : {"http://evil.example", "null", "file://", "ws://127.0.0.1:8080", "https://app.example.org.evil"})
    EXPECT_FALSE(origin_allowed(o, kLoopback, {}, {"https://app.example.org"})) << o;
}

}  // namespace
