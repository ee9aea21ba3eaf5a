#include <gtest/gtest.h>

#include <minder/hardware/codec/visca.hpp>

namespace minder::hw {
namespace {

TEST(ViscaCodec, AbsolutePositionMatchesTheDocumentVector) {
  // Camera 1, max speed, pan +440 (01B8), tilt −150 (FF6A).
  const Bytes expected{0x81, 0x01, 0x06, 0x02, 0x18, 0x14, 0x00, 0x01, 0x0B, 0x08, 0x0F, 0x0F, 0x06, 0x0A, 0xFF};
  EXPECT_EQ(visca::absolute_position(1, 0x18, 0x14, 440, -150), expected);
}

TEST(ViscaCodec, CommandPackets) {
  EXPECT_EQ(visca::address_set(), (Bytes{0x88, 0x30, 0x01, 0xFF}));
  EXPECT_EQ(visca::if_clear_broadcast(), (Bytes{0x88, 0x01, 0x00, 0x01, 0xFF}));
  EXPECT_EQ(visca::cancel(1, 2), (Bytes{0x81, 0x22, 0xFF}));
  EXPECT_EQ(visca::home(1), (Bytes{0x81, 0x01, 0x06, 0x04, 0xFF}));
  EXPECT_EQ(visca::pan_tilt_drive(1, 0x05, 0x07, visca::PanDir::left, visca::TiltDir::up),
            (Bytes{0x81, 0x01, 0x06, 0x01, 0x05, 0x07, 0x01, 0x01, 0xFF}));
  EXPECT_EQ(visca::pan_tilt_drive(2, 1, 1, visca::PanDir::stop, visca::TiltDir::stop),
            (Bytes{0x82, 0x01, 0x06, 0x01, 0x01, 0x01, 0x03, 0x03, 0xFF}));
  EXPECT_EQ(visca::zoom_direct(1, 0x03FF), (Bytes{0x81, 0x01, 0x04, 0x47, 0x00, 0x03, 0x0F, 0x0F, 0xFF}));
  EXPECT_EQ(visca::zoom_stop(1), (Bytes{0x81, 0x01, 0x04, 0x07, 0x00, 0xFF}));
  EXPECT_EQ(visca::pan_tilt_pos_inquiry(1), (Bytes{0x81, 0x09, 0x06, 0x12, 0xFF}));
  EXPECT_EQ(visca::zoom_pos_inquiry(1), (Bytes{0x81, 0x09, 0x04, 0x47, 0xFF}));
  EXPECT_EQ(visca::reply_header(1), 0x90);
  EXPECT_EQ(visca::reply_header(3), 0xB0);
}

TEST(ViscaCodec, NibblesRoundTripSignedValues) {
  Bytes b;
  visca::put_nibbles(b, static_cast<std::uint16_t>(-150));
  EXPECT_EQ(b, (Bytes{0x0F, 0x0F, 0x06, 0x0A}));
  EXPECT_EQ(static_cast<std::int16_t>(*visca::get_nibbles(b)), -150);
  const Bytes bad{0x0F, 0x1F, 0x00, 0x00};
  EXPECT_FALSE(visca::get_nibbles(bad));
  EXPECT_FALSE(visca::get_nibbles(ByteView(b).first(3)));
}

TEST(ViscaCodec, ClassifiesEveryReplyType) {
  const auto ack = visca::parse_reply(Bytes{0x90, 0x41, 0xFF});
  ASSERT_TRUE(ack);
  EXPECT_EQ(ack->kind, visca::ReplyKind::ack);
  EXPECT_EQ(ack->socket, 1U);
  EXPECT_EQ(ack->sender, 1U);

  const auto done = visca::parse_reply(Bytes{0x90, 0x52, 0xFF});
  ASSERT_TRUE(done);
  EXPECT_EQ(done->kind, visca::ReplyKind::completion);
  EXPECT_EQ(done->socket, 2U);

  const auto pos = visca::parse_reply(Bytes{0x90, 0x50, 0x00, 0x01, 0x0B, 0x08, 0x0F, 0x0F, 0x06, 0x0A, 0xFF});
  ASSERT_TRUE(pos);
  EXPECT_EQ(pos->socket, 0U);
  EXPECT_EQ(pos->data.size(), 8U);

  const auto syntax = visca::parse_reply(Bytes{0x90, 0x60, 0x02, 0xFF});
  ASSERT_TRUE(syntax);
  EXPECT_EQ(syntax->kind, visca::ReplyKind::error);
  EXPECT_EQ(syntax->error, 0x02);
  EXPECT_STREQ(visca::error_name(syntax->error), "syntax error");

  const auto cancelled = visca::parse_reply(Bytes{0x90, 0x61, 0x04, 0xFF});
  ASSERT_TRUE(cancelled);
  EXPECT_EQ(cancelled->socket, 1U);
  EXPECT_EQ(cancelled->error, 0x04);

  const auto addr = visca::parse_reply(Bytes{0x88, 0x30, 0x02, 0xFF});
  ASSERT_TRUE(addr);
  EXPECT_EQ(addr->kind, visca::ReplyKind::address_set);
  EXPECT_EQ(addr->data, Bytes{0x02});

  const auto clear = visca::parse_reply(Bytes{0x88, 0x01, 0x00, 0x01, 0xFF});
  ASSERT_TRUE(clear);
  EXPECT_EQ(clear->kind, visca::ReplyKind::if_clear);

  const auto net = visca::parse_reply(Bytes{0x90, 0x38, 0xFF});
  ASSERT_TRUE(net);
  EXPECT_EQ(net->kind, visca::ReplyKind::network_change);

  EXPECT_FALSE(visca::parse_reply(Bytes{0x81, 0x41, 0xFF}));   // a command header, not a reply
  EXPECT_FALSE(visca::parse_reply(Bytes{0x90, 0x41, 0x00, 0xFF}));
  EXPECT_FALSE(visca::parse_reply(Bytes{0x90, 0x70, 0xFF}));
  EXPECT_FALSE(visca::parse_reply(Bytes{0x90, 0xFF}));
}

TEST(ViscaCodec, FramerSplitsResynchronisesAndCountsGarbage) {
  visca::Framer f;
  // Noise, then an ACK split across two reads, then a completion.
  auto a = f.feed(Bytes{0x01, 0x02, 0x90});
  EXPECT_TRUE(a.empty());
  auto b = f.feed(Bytes{0x41, 0xFF, 0x90, 0x51, 0xFF});
  ASSERT_EQ(b.size(), 2U);
  EXPECT_EQ(b[0], (Bytes{0x90, 0x41, 0xFF}));
  EXPECT_EQ(b[1], (Bytes{0x90, 0x51, 0xFF}));
  EXPECT_EQ(f.discarded(), 2U);

  // An oversized packet (no terminator within 16 bytes) is thrown away; the next one survives.
  Bytes big{0x90};
  for (int i = 0; i < 20; ++i) big.push_back(0x01);
  big.insert(big.end(), {0xFF, 0x90, 0x42, 0xFF});
  auto c = f.feed(big);
  ASSERT_EQ(c.size(), 1U);
  EXPECT_EQ(c[0], (Bytes{0x90, 0x42, 0xFF}));
  EXPECT_GE(f.discarded(), 2U + 21U);

  // Too short (header + terminator only).
  EXPECT_TRUE(f.feed(Bytes{0x90, 0xFF}).empty());
}

}  // namespace
}  // namespace minder::hw
