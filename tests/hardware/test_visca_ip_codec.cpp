// The VISCA-over-IP header codec, against byte vectors laid out as Sony's framing describes.
#include <gtest/gtest.h>

#include <minder/hardware/codec/visca_ip.hpp>

namespace minder::hw {
namespace {

namespace vip = visca_ip;

TEST(ViscaIpCodec, EncodesTheEightByteHeaderBigEndian) {
  // Pan-tilt drive left/up, sequence 0x01020304.
  const vip::Message m{vip::PayloadType::visca_command, 0x01020304, {0x81, 0x01, 0x06, 0x01, 0x05, 0x07, 0x01, 0x01, 0xFF}};
  const Bytes expected{0x01, 0x00, 0x00, 0x09, 0x01, 0x02, 0x03, 0x04,
                       0x81, 0x01, 0x06, 0x01, 0x05, 0x07, 0x01, 0x01, 0xFF};
  EXPECT_EQ(vip::encode(m), expected);
  EXPECT_EQ(vip::decode(expected), m);
}

TEST(ViscaIpCodec, EveryPayloadTypeRoundTrips) {
  const std::pair<vip::PayloadType, std::uint16_t> types[] = {
      {vip::PayloadType::visca_command, 0x0100}, {vip::PayloadType::visca_inquiry, 0x0110},
      {vip::PayloadType::visca_reply, 0x0111},   {vip::PayloadType::device_setting, 0x0120},
      {vip::PayloadType::control_command, 0x0200}, {vip::PayloadType::control_reply, 0x0201}};
  for (const auto& [type, wire] : types) {
    const auto bytes = vip::encode({type, 0xFFFFFFFF, {0x01}});
    EXPECT_EQ(bytes[0], wire >> 8);
    EXPECT_EQ(bytes[1], wire & 0xFF);
    EXPECT_EQ(bytes[3], 1);
    EXPECT_EQ((Bytes(bytes.begin() + 4, bytes.begin() + 8)), (Bytes{0xFF, 0xFF, 0xFF, 0xFF}));
    const auto back = vip::decode(bytes);
    ASSERT_TRUE(back) << vip::to_string(type);
    EXPECT_EQ(back->type, type);
    EXPECT_EQ(back->sequence, 0xFFFFFFFFu);
  }
}

TEST(ViscaIpCodec, ControlMessages) {
  EXPECT_EQ(vip::encode(vip::reset(0)), (Bytes{0x02, 0x00, 0x00, 0x01, 0x00, 0x00, 0x00, 0x00, 0x01}));
  EXPECT_EQ(vip::encode(vip::reset_ack(7)), (Bytes{0x02, 0x01, 0x00, 0x01, 0x00, 0x00, 0x00, 0x07, 0x01}));
  const auto error = vip::control_error(9, vip::ControlError::sequence);
  EXPECT_EQ(vip::encode(error), (Bytes{0x02, 0x00, 0x00, 0x02, 0x00, 0x00, 0x00, 0x09, 0x0F, 0x01}));
  EXPECT_EQ(vip::control_error_of(error), vip::ControlError::sequence);
  EXPECT_EQ(vip::control_error_of(vip::control_error(1, vip::ControlError::message)), vip::ControlError::message);
  EXPECT_FALSE(vip::control_error_of(vip::reset(0)));
  EXPECT_FALSE(vip::control_error_of({vip::PayloadType::control_command, 1, {0x0F, 0x03}}));
  EXPECT_FALSE(vip::control_error_of({vip::PayloadType::visca_reply, 1, {0x0F, 0x01}}));
}

TEST(ViscaIpCodec, MalformedDatagramsDoNotDecode) {
  const Bytes ok{0x01, 0x11, 0x00, 0x03, 0x00, 0x00, 0x00, 0x05, 0x90, 0x41, 0xFF};
  ASSERT_TRUE(vip::decode(ok));
  EXPECT_FALSE(vip::decode(ByteView(ok).first(7)));                   // shorter than the header
  EXPECT_FALSE(vip::decode(ByteView(ok).first(10)));                  // length says 3, carries 2
  Bytes longer = ok;
  longer.push_back(0xFF);
  EXPECT_FALSE(vip::decode(longer));                                  // carries more than the length
  Bytes unknown = ok;
  unknown[1] = 0x12;
  EXPECT_FALSE(vip::decode(unknown));                                 // 0x0112 is no payload type
  const Bytes empty{0x01, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x01};
  EXPECT_FALSE(vip::decode(empty));                                   // payload length 0
  Bytes seventeen{0x01, 0x00, 0x00, 0x11, 0x00, 0x00, 0x00, 0x01};
  seventeen.resize(8 + 17, 0x00);
  EXPECT_FALSE(vip::decode(seventeen));                               // beyond 16 payload bytes
}

TEST(ViscaIpCodec, InquiriesAreTypedApartFromCommands) {
  EXPECT_EQ(vip::request_type(Bytes{0x81, 0x09, 0x06, 0x12, 0xFF}), vip::PayloadType::visca_inquiry);
  EXPECT_EQ(vip::request_type(Bytes{0x81, 0x01, 0x06, 0x04, 0xFF}), vip::PayloadType::visca_command);
  EXPECT_EQ(vip::request_type(Bytes{0x81, 0x21, 0xFF}), vip::PayloadType::visca_command);  // cancel
  EXPECT_EQ(vip::request_type(Bytes{0x81, 0x01, 0x00, 0x01, 0xFF}), vip::PayloadType::visca_command);
}

}  // namespace
}  // namespace minder::hw
