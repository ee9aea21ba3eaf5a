// mqtt.url: the two schemes, default ports, IPv6 brackets, and what is refused.
#include <minder/mqtt/broker_url.hpp>

#include <gtest/gtest.h>

namespace {

using minder::mqtt::parse_broker_url;

TEST(BrokerUrl, SchemesAndDefaultPorts) {
  const auto plain = parse_broker_url("mqtt://broker.local");
  ASSERT_TRUE(plain);
  EXPECT_FALSE(plain->tls);
  EXPECT_EQ(plain->host, "broker.local");
  EXPECT_EQ(plain->port, 1883);
  const auto tls = parse_broker_url("mqtts://10.0.0.2");
  ASSERT_TRUE(tls);
  EXPECT_TRUE(tls->tls);
  EXPECT_EQ(tls->port, 8883);
  const auto port = parse_broker_url("mqtt://127.0.0.1:11883");
  ASSERT_TRUE(port);
  EXPECT_EQ(port->port, 11883);
  const auto v6 = parse_broker_url("mqtts://[::1]:8884");
  ASSERT_TRUE(v6);
  EXPECT_EQ(v6->host, "::1");
  EXPECT_EQ(v6->port, 8884);
}

TEST(BrokerUrl, RefusesOtherShapes) {
  for (const char* bad : {"", "tcp://host:1883", "mqtt://", "mqtt://host:", "mqtt://host:0", "mqtt://host:70000",
                          "mqtt://host:12ab", "mqtt://user@host", "mqtt://host/path", "mqtt://[::1", "mqtt://::1:1883",
                          "mqtt://[::1]x", "host:1883"})
    EXPECT_FALSE(parse_broker_url(bad)) << bad;
}

}  // namespace
