#include <gtest/gtest.h>

#include <variant>

#include <minder/hardware/codec/lms200.hpp>

namespace minder::hw {
namespace {

Bytes payload_telegram(std::initializer_list<std::uint8_t> p, std::uint8_t addr = 0x00) {
  const Bytes b(p);
  return lms200::telegram(addr, b);
}

TEST(Lms200Codec, TelegramVectorsFromTheDocument) {
  EXPECT_EQ(lms200::request_scan(), (Bytes{0x02, 0x00, 0x02, 0x00, 0x30, 0x01, 0x31, 0x18}));
  EXPECT_EQ(lms200::set_mode(0x24), (Bytes{0x02, 0x00, 0x02, 0x00, 0x20, 0x24, 0x34, 0x08}));
  EXPECT_EQ(lms200::set_mode(0x25), (Bytes{0x02, 0x00, 0x02, 0x00, 0x20, 0x25, 0x35, 0x08}));
  EXPECT_EQ(lms200::set_mode(0x42), (Bytes{0x02, 0x00, 0x02, 0x00, 0x20, 0x42, 0x52, 0x08}));
  EXPECT_EQ(lms200::set_mode(0x41), (Bytes{0x02, 0x00, 0x02, 0x00, 0x20, 0x41, 0x51, 0x08}));
  EXPECT_EQ(lms200::set_mode(0x40), (Bytes{0x02, 0x00, 0x02, 0x00, 0x20, 0x40, 0x50, 0x08}));
  EXPECT_EQ(lms200::set_mode(0x48), (Bytes{0x02, 0x00, 0x02, 0x00, 0x20, 0x48, 0x58, 0x08}));
  EXPECT_EQ(payload_telegram({0x20, 0x00, 'S', 'I', 'C', 'K', '_', 'L', 'M', 'S'}),
            (Bytes{0x02, 0x00, 0x0A, 0x00, 0x20, 0x00, 0x53, 0x49, 0x43, 0x4B, 0x5F, 0x4C, 0x4D, 0x53, 0xBE, 0xC5}));
  EXPECT_EQ(payload_telegram({0x31}), (Bytes{0x02, 0x00, 0x01, 0x00, 0x31, 0x15, 0x12}));
  EXPECT_EQ(lms200::type_request(), (Bytes{0x02, 0x00, 0x01, 0x00, 0x3A, 0x1E, 0x12}));
  EXPECT_EQ(lms200::set_variant(180, 50), (Bytes{0x02, 0x00, 0x05, 0x00, 0x3B, 0xB4, 0x00, 0x32, 0x00, 0x3B, 0x1F}));
  EXPECT_EQ(payload_telegram({0xA0, 0x00, 0x10}, 0x80), (Bytes{0x02, 0x80, 0x03, 0x00, 0xA0, 0x00, 0x10, 0x16, 0x0A}));
}

TEST(Lms200Codec, FramerReportsAckThenTheReplyTelegram) {
  lms200::Framer f;
  const Bytes wire{0x06, 0x02, 0x80, 0x03, 0x00, 0xA0, 0x00, 0x10, 0x16, 0x0A};
  // Delivered in two pieces, split inside the telegram.
  auto a = f.feed(ByteView(wire).first(4));
  auto b = f.feed(ByteView(wire).subspan(4));
  ASSERT_EQ(a.size(), 1U);
  EXPECT_TRUE(std::holds_alternative<lms200::Ack>(a[0]));
  ASSERT_EQ(b.size(), 1U);
  const auto& t = std::get<lms200::Telegram>(b[0]);
  EXPECT_EQ(t.address, 0x80);
  EXPECT_EQ(t.payload, (Bytes{0xA0, 0x00, 0x10}));
  EXPECT_EQ(f.discarded(), 0U);
}

TEST(Lms200Codec, BadCrcAndGarbageAreDiscardedThenResynchronised) {
  lms200::Framer f;
  Bytes wire{0x55, 0x15};
  Bytes bad = payload_telegram({0x31}, 0x80);
  bad.back() ^= 0xFF;
  wire.insert(wire.end(), bad.begin(), bad.end());
  const Bytes good = payload_telegram({0xB1, 0x10}, 0x80);
  wire.insert(wire.end(), good.begin(), good.end());
  const auto events = f.feed(wire);
  ASSERT_EQ(events.size(), 2U);
  EXPECT_TRUE(std::holds_alternative<lms200::Nak>(events[0]));
  EXPECT_EQ(std::get<lms200::Telegram>(events[1]).payload, (Bytes{0xB1, 0x10}));
  EXPECT_GT(f.discarded(), 1U);
  // An oversized LEN is refused at once instead of waiting for 60 kB.
  EXPECT_TRUE(f.feed(Bytes{0x02, 0x80, 0xFF, 0xEF}).empty());
}

TEST(Lms200Codec, MeasurementRoundTripWithNoEchoCodes) {
  std::vector<std::uint16_t> mm(361, 2500);
  mm[0] = 0x1FFF;
  mm[180] = 1234;
  const Bytes p = lms200::encode_measurement(mm);
  EXPECT_EQ(p.size(), 726U);  // 1 + 2 + 722 + 1
  EXPECT_EQ(p[1], 0x69);      // 361 = 0x169, units bits 01 (mm) → 0x4169
  EXPECT_EQ(p[2], 0x41);
  const auto scan = lms200::decode_measurement(p);
  ASSERT_TRUE(scan);
  ASSERT_EQ(scan->ranges_m.size(), 361U);
  EXPECT_FALSE(scan->ranges_m[0]);
  EXPECT_FLOAT_EQ(*scan->ranges_m[180], 1.234F);
  EXPECT_FLOAT_EQ(*scan->ranges_m[1], 2.5F);
  Bytes truncated(p.begin(), p.end() - 3);
  EXPECT_FALSE(lms200::decode_measurement(truncated));
  // Units bits 00 = centimetres.
  const Bytes cm{0xB0, 0x01, 0x00, 0x96, 0x00, 0x10};
  EXPECT_FLOAT_EQ(*lms200::decode_measurement(cm)->ranges_m[0], 1.5F);
}

}  // namespace
}  // namespace minder::hw
