// The simulated VISCA-over-IP camera as pure behaviour: datagrams in, datagrams out.
#include <gtest/gtest.h>

#include <minder/hardware/codec/visca.hpp>
#include <minder/hardware/sim/visca_ip_camera.hpp>

namespace minder::hw {
namespace {

namespace vip = visca_ip;
using vip::PayloadType;
using std::chrono::milliseconds;

struct Camera {
  sim::ViscaIpCamera camera{{PtzModel::evi_d30, 1}};
  sim::SimTime now{0};

  std::vector<vip::Message> send(PayloadType type, std::uint32_t seq, Bytes payload) {
    std::vector<Bytes> out;
    camera.receive(vip::encode({type, seq, std::move(payload)}), now, out);
    return decode_all(out);
  }
  std::vector<vip::Message> wait(milliseconds d) {
    now += d;
    std::vector<Bytes> out;
    camera.advance(now, out);
    return decode_all(out);
  }
  static std::vector<vip::Message> decode_all(const std::vector<Bytes>& out) {
    std::vector<vip::Message> m;
    for (const auto& d : out) m.push_back(*vip::decode(d));
    return m;
  }
};

vip::Message reply(std::uint32_t seq, Bytes visca) { return {PayloadType::visca_reply, seq, std::move(visca)}; }

TEST(ViscaIpCamera, ResetIsAcknowledgedUnderItsNumber) {
  Camera c;
  EXPECT_EQ(c.send(PayloadType::control_command, 0, {vip::kReset}),
            std::vector<vip::Message>{vip::reset_ack(0)});
  EXPECT_EQ(c.camera.counters().resets, 1U);
}

TEST(ViscaIpCamera, RepliesCarryTheNumberOfWhatTheyAnswer) {
  Camera c;
  (void)c.send(PayloadType::control_command, 0, {vip::kReset});
  EXPECT_EQ(c.send(PayloadType::visca_command, 1, visca::if_clear(1)), std::vector<vip::Message>{reply(1, {0x90, 0x50, 0xFF})});
  // A drive is acknowledged and completed at once; an absolute move completes when it arrives.
  EXPECT_EQ(c.send(PayloadType::visca_command, 2, visca::pan_tilt_drive(1, 1, 1, visca::PanDir::stop, visca::TiltDir::stop)),
            (std::vector<vip::Message>{reply(2, {0x90, 0x41, 0xFF}), reply(2, {0x90, 0x51, 0xFF})}));
  EXPECT_EQ(c.send(PayloadType::visca_command, 3, visca::absolute_position(1, 0x18, 0x14, 88, 0)),
            std::vector<vip::Message>{reply(3, {0x90, 0x41, 0xFF})});
  const auto answer = c.send(PayloadType::visca_inquiry, 4, visca::zoom_pos_inquiry(1));
  ASSERT_EQ(answer.size(), 1U);
  EXPECT_EQ(answer[0].sequence, 4U);
  EXPECT_EQ(c.wait(milliseconds(2000)), std::vector<vip::Message>{reply(3, {0x90, 0x51, 0xFF})});
}

TEST(ViscaIpCamera, ARepeatedNumberIsRefusedAndNotPerformedAgain) {
  Camera c;
  (void)c.send(PayloadType::control_command, 0, {vip::kReset});
  (void)c.send(PayloadType::visca_command, 5, visca::absolute_position(1, 0x18, 0x14, 88, 0));
  EXPECT_EQ(c.send(PayloadType::visca_command, 5, visca::absolute_position(1, 0x18, 0x14, 88, 0)),
            std::vector<vip::Message>{vip::control_error(5, vip::ControlError::sequence)});
  EXPECT_EQ(c.send(PayloadType::visca_inquiry, 4, visca::zoom_pos_inquiry(1)),
            std::vector<vip::Message>{vip::control_error(4, vip::ControlError::sequence)});
  EXPECT_EQ(c.camera.head().state().busy_sockets, 1U);  // one move, not two
  EXPECT_EQ(c.camera.counters().repeats_refused, 2U);
  // RESET forgets the numbers.
  (void)c.send(PayloadType::control_command, 0, {vip::kReset});
  EXPECT_EQ(c.send(PayloadType::visca_inquiry, 1, visca::zoom_pos_inquiry(1)).at(0).type, PayloadType::visca_reply);
}

TEST(ViscaIpCamera, BroadcastsGetNoReplyAndForeignTypesAreRefused) {
  Camera c;
  EXPECT_TRUE(c.send(PayloadType::visca_command, 1, visca::address_set()).empty());
  EXPECT_TRUE(c.send(PayloadType::visca_command, 2, visca::if_clear_broadcast()).empty());
  EXPECT_EQ(c.send(PayloadType::visca_reply, 3, {0x90, 0x41, 0xFF}),
            std::vector<vip::Message>{vip::control_error(3, vip::ControlError::message)});
  std::vector<Bytes> out;
  c.camera.receive(Bytes{0x01, 0x00, 0x00}, c.now, out);
  EXPECT_TRUE(out.empty());
  EXPECT_EQ(c.camera.counters().malformed, 1U);
}

}  // namespace
}  // namespace minder::hw
