#include <gtest/gtest.h>

#include <minder/hardware/codec/servo.hpp>

namespace minder::hw {
namespace {

TEST(ServoCodec, PololuVectorsFromTheDocument) {
  EXPECT_EQ(servo::pololu_absolute(0, 1500.0), (Bytes{0x80, 0x01, 0x04, 0x00, 0x17, 0x38}));
  EXPECT_EQ(servo::pololu_set_parameters(0, true, false, 15), (Bytes{0x80, 0x01, 0x00, 0x00, 0x4F}));
  EXPECT_EQ(servo::pololu_set_speed(3, 0), (Bytes{0x80, 0x01, 0x01, 0x03, 0x00}));
  // Clamped to the 500..5500 half-microsecond range.
  EXPECT_EQ(servo::pololu_absolute(1, 10.0), (Bytes{0x80, 0x01, 0x04, 0x01, 0x03, 0x74}));
}

TEST(ServoCodec, MiniSscPositions) {
  EXPECT_EQ(servo::minissc_command(0, 1500.0), (Bytes{0xFF, 0x00, 127}));
  EXPECT_EQ(servo::minissc_position(2000.0), 254);
  EXPECT_EQ(servo::minissc_position(1000.0), 0);
  EXPECT_EQ(servo::minissc_position(9000.0), 254);  // never the 0xFF sync byte
  EXPECT_NEAR(servo::minissc_pulse(127 + 25), 1500.0 + 25 * servo::kMiniSscUsPerStep, 1e-9);
}

TEST(ServoCodec, WheelSpeedMappingHonoursNeutralRangeAndDirection) {
  const servo::WheelCalibration left{1480.0, 200.0, false};
  const servo::WheelCalibration right{1520.0, 300.0, true};
  EXPECT_DOUBLE_EQ(servo::pulse_for_speed(0.0, left), 1480.0);
  EXPECT_DOUBLE_EQ(servo::pulse_for_speed(0.5, left), 1580.0);
  EXPECT_DOUBLE_EQ(servo::pulse_for_speed(0.5, right), 1370.0);
  EXPECT_DOUBLE_EQ(servo::pulse_for_speed(7.0, left), 1680.0);  // clamped to ±1
  EXPECT_DOUBLE_EQ(servo::speed_for_pulse(1370.0, right), 0.5);
  EXPECT_DOUBLE_EQ(servo::speed_for_pulse(1480.0, left), 0.0);
}

TEST(ServoCodec, PololuDecoderUnderstandsCommandsAndDropsGarbage) {
  servo::Decoder d(servo::Protocol::pololu);
  const Bytes wire{0x11, 0x80, 0x01, 0x04, 0x02, 0x17, 0x38,  // stray byte, then ch2 → 1500 µs
                   0x80, 0x01, 0x00, 0x02, 0x0F,              // ch2 off
                   0x80, 0x01, 0x09, 0x02,                    // unknown command
                   0x80, 0x01, 0x04, 0x01, 0x90,              // data byte ≥ 0x80
                   0x80, 0x01, 0x05, 0x01, 0x17, 0x38};
  const auto events = d.feed(wire);
  ASSERT_EQ(events.size(), 3U);
  EXPECT_EQ(events[0].channel, 2U);
  EXPECT_DOUBLE_EQ(*events[0].pulse_us, 1500.0);
  EXPECT_FALSE(events[1].pulse_us);
  EXPECT_EQ(events[2].channel, 1U);
  EXPECT_GE(d.discarded(), 1U + 4U + 5U);
}

TEST(ServoCodec, MiniSscDecoderResynchronisesOnTheSyncByte) {
  servo::Decoder d(servo::Protocol::minissc);
  const auto events = d.feed(Bytes{0x05, 0xFF, 0x01, 0xFF, 0x01, 127, 0xFF, 0x09, 127 + 10});
  ASSERT_EQ(events.size(), 2U);
  EXPECT_EQ(events[0].channel, 1U);
  EXPECT_DOUBLE_EQ(*events[0].pulse_us, 1500.0);
  // Servo 9 = servo 1 at double range.
  EXPECT_EQ(events[1].channel, 1U);
  EXPECT_NEAR(*events[1].pulse_us, 1500.0 + 20 * servo::kMiniSscUsPerStep, 1e-9);
  EXPECT_EQ(d.discarded(), 3U);
}

}  // namespace
}  // namespace minder::hw
