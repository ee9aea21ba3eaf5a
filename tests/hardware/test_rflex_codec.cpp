#include <gtest/gtest.h>

#include <minder/hardware/codec/rflex.hpp>

namespace minder::hw {
namespace {

TEST(RflexCodec, SonarRunPacketBytes) {
  // 1B 02, port 4, id 4, opcode 0, len 13, echo 30000 (00 00 75 30), 0, 0, val 2, XOR, 1B 03.
  const Bytes expected{0x1B, 0x02, 0x04, 0x04, 0x00, 0x0D, 0x00, 0x00, 0x75, 0x30, 0x00, 0x00, 0x00,
                       0x00, 0x00, 0x00, 0x00, 0x00, 0x02, 0x04 ^ 0x04 ^ 0x0D ^ 0x75 ^ 0x30 ^ 0x02, 0x1B, 0x03};
  EXPECT_EQ(rflex::encode(rflex::sonar_run(true)), expected);
}

TEST(RflexCodec, StuffsEscapeBytesAndRoundTrips) {
  rflex::Packet p{rflex::kPortSonar, 0, rflex::kSonarReport, {0x1B, 0x01, 0x1B}};
  const Bytes wire = rflex::encode(p);
  // Each 1B of the body travels as 1B 00.
  EXPECT_EQ(wire[6], 0x1B);
  EXPECT_EQ(wire[7], 0x00);
  rflex::Framer f;
  const auto out = f.feed(wire);
  ASSERT_EQ(out.size(), 1U);
  EXPECT_EQ(out[0].data, p.data);
  EXPECT_EQ(out[0].opcode, rflex::kSonarReport);
}

TEST(RflexCodec, SonarReportRoundTrip) {
  rflex::SonarReport r;
  r.retval = 1;
  r.timestamp = 0x01020304;
  r.readings = {{0, 1476}, {5, 0x1B1B}, {15, 65535}};
  const auto back = rflex::parse_sonar_report(rflex::sonar_report(r));
  ASSERT_TRUE(back);
  EXPECT_EQ(back->timestamp, 0x01020304U);
  ASSERT_EQ(back->readings.size(), 3U);
  EXPECT_EQ(back->readings[1].sonar, 5);
  EXPECT_EQ(back->readings[1].range, 0x1B1B);
  rflex::Packet truncated = rflex::sonar_report(r);
  truncated.data.pop_back();
  EXPECT_FALSE(rflex::parse_sonar_report(truncated));
}

TEST(RflexCodec, FramerDropsGarbageBadCrcAndTruncatedPackets) {
  rflex::Framer f;
  const Bytes good = rflex::encode(rflex::sonar_run(false));
  Bytes bad = good;
  bad[bad.size() - 3] ^= 0x01;  // CRC
  Bytes wire{0x00, 0x42, 0x1B, 0x03};  // noise and a stray end
  const Bytes filler{0x1B, 0x01};
  for (const auto& part : {bad, Bytes(good.begin(), good.begin() + 8), filler, good})
    for (const auto b : part) wire.push_back(b);  // a cut-short packet, filler, then a whole one
  const auto out = f.feed(wire);
  ASSERT_EQ(out.size(), 1U);
  EXPECT_EQ(out[0].port, rflex::kPortSonar);
  EXPECT_GT(f.discarded(), 4U);
}

}  // namespace
}  // namespace minder::hw
