// The controller side of VISCA over IP as a pure state machine: datagrams in and out as bytes.
#include <gtest/gtest.h>

#include <minder/hardware/net/visca_ip_session.hpp>

namespace minder::hw {
namespace {

namespace vip = visca_ip;
using vip::PayloadType;

const Bytes kDrive{0x81, 0x01, 0x06, 0x01, 0x05, 0x05, 0x01, 0x03, 0xFF};
const Bytes kAbsolute{0x81, 0x01, 0x06, 0x02, 0x18, 0x14, 0x00, 0x01, 0x0B, 0x08, 0x00, 0x00, 0x00, 0x00, 0xFF};
const Bytes kPanTiltInquiry{0x81, 0x09, 0x06, 0x12, 0xFF};
const Bytes kAck1{0x90, 0x41, 0xFF}, kDone1{0x90, 0x51, 0xFF};
const Bytes kPosition{0x90, 0x50, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xFF};

Bytes reply(std::uint32_t seq, Bytes visca) { return vip::encode({PayloadType::visca_reply, seq, std::move(visca)}); }
Bytes datagram(PayloadType t, std::uint32_t seq, Bytes payload) { return vip::encode({t, seq, std::move(payload)}); }

// A session whose RESET has been acknowledged.
vip::ControllerSession ready_session(vip::SessionParams p = {}) {
  vip::ControllerSession s(p);
  (void)s.start();
  (void)s.receive(vip::encode(vip::reset_ack(0)));
  return s;
}

TEST(ViscaIpSession, ResetComesFirstAndPacketsWaitForItsAck) {
  vip::ControllerSession s;
  EXPECT_EQ(s.start(), vip::encode(vip::reset(0)));
  EXPECT_FALSE(s.ready());
  EXPECT_TRUE(s.in_flight());
  EXPECT_FALSE(s.submit(kDrive));  // waits for the RESET's ACK
  EXPECT_EQ(s.queued(), 1U);
  const auto step = s.receive(vip::encode(vip::reset_ack(0)));
  EXPECT_TRUE(s.ready());
  EXPECT_TRUE(step.deliver.empty());
  ASSERT_TRUE(step.send);
  EXPECT_EQ(*step.send, datagram(PayloadType::visca_command, 1, kDrive));  // numbering starts after RESET
}

TEST(ViscaIpSession, NumbersMessagesOneInFlightAtATime) {
  auto s = ready_session();
  EXPECT_EQ(s.submit(kPanTiltInquiry), datagram(PayloadType::visca_inquiry, 1, kPanTiltInquiry));
  EXPECT_FALSE(s.submit(kDrive));  // stop-and-wait
  const auto step = s.receive(reply(1, kPosition));
  EXPECT_EQ(step.deliver, std::vector<Bytes>{kPosition});
  EXPECT_EQ(step.send, datagram(PayloadType::visca_command, 2, kDrive));
}

TEST(ViscaIpSession, RetransmitsTheSameDatagramThenGivesUp) {
  auto s = ready_session({2, 16});
  const auto first = *s.submit(kDrive);
  EXPECT_EQ(s.on_timeout(), first);
  EXPECT_EQ(s.on_timeout(), first);
  EXPECT_FALSE(s.on_timeout());  // two resends allowed: the camera is unreachable
  EXPECT_EQ(s.counters().retransmits, 2U);
}

TEST(ViscaIpSession, ResetIsRetransmittedToo) {
  vip::ControllerSession s({1, 16});
  const auto reset = s.start();
  EXPECT_EQ(s.on_timeout(), reset);
  EXPECT_FALSE(s.on_timeout());
}

TEST(ViscaIpSession, DuplicateAndStaleRepliesAreIgnored) {
  auto s = ready_session();
  (void)s.submit(kDrive);
  EXPECT_EQ(s.receive(reply(1, kAck1)).deliver, std::vector<Bytes>{kAck1});
  EXPECT_EQ(s.receive(reply(1, kDone1)).deliver, std::vector<Bytes>{kDone1});  // its completion, once
  EXPECT_TRUE(s.receive(reply(1, kDone1)).deliver.empty());
  EXPECT_TRUE(s.receive(reply(1, kAck1)).deliver.empty());
  EXPECT_TRUE(s.receive(reply(77, kAck1)).deliver.empty());  // never sent
  EXPECT_EQ(s.counters().duplicates, 2U);
  EXPECT_EQ(s.counters().stale, 1U);
  // An inquiry has one answer: a second one is not passed on.
  (void)s.submit(kPanTiltInquiry);
  EXPECT_EQ(s.receive(reply(2, kPosition)).deliver.size(), 1U);
  EXPECT_TRUE(s.receive(reply(2, kPosition)).deliver.empty());
}

TEST(ViscaIpSession, ACompletionThatOvertakesItsAckIsHeldBack) {
  auto s = ready_session();
  (void)s.submit(kDrive);
  EXPECT_TRUE(s.receive(reply(1, kDone1)).deliver.empty());
  EXPECT_TRUE(s.in_flight());
  EXPECT_EQ(s.receive(reply(1, kAck1)).deliver, (std::vector<Bytes>{kAck1, kDone1}));
  EXPECT_TRUE(s.receive(reply(1, kDone1)).deliver.empty());
}

TEST(ViscaIpSession, ALateCompletionFindsItsCommandAfterLaterMessages) {
  auto s = ready_session();
  (void)s.submit(kAbsolute);
  (void)s.receive(reply(1, kAck1));
  for (std::uint32_t seq = 2; seq < 40; ++seq) {
    (void)s.submit(kPanTiltInquiry);
    ASSERT_EQ(s.receive(reply(seq, kPosition)).deliver.size(), 1U);
  }
  EXPECT_EQ(s.receive(reply(1, kDone1)).deliver, std::vector<Bytes>{kDone1});
}

TEST(ViscaIpSession, SequenceErrorAfterARetransmissionReasksAnInquiry) {
  auto s = ready_session();
  (void)s.submit(kPanTiltInquiry);
  (void)s.on_timeout();  // the answer was lost; the camera refuses the repeat
  const auto step = s.receive(vip::encode(vip::control_error(1, vip::ControlError::sequence)));
  EXPECT_EQ(step.send, datagram(PayloadType::visca_inquiry, 2, kPanTiltInquiry));
  EXPECT_EQ(s.counters().reissued, 1U);
  EXPECT_EQ(s.receive(reply(2, kPosition)).deliver, std::vector<Bytes>{kPosition});
}

TEST(ViscaIpSession, SequenceErrorAfterARetransmissionReissuesACommandAheadOfTheQueue) {
  auto s = ready_session();
  (void)s.submit(kAbsolute);
  EXPECT_FALSE(s.submit(kPanTiltInquiry));
  (void)s.on_timeout();  // its ACK was lost
  const auto step = s.receive(vip::encode(vip::control_error(1, vip::ControlError::sequence)));
  EXPECT_TRUE(step.deliver.empty());
  EXPECT_EQ(step.send, datagram(PayloadType::visca_command, 2, kAbsolute));
  EXPECT_EQ(s.receive(reply(2, {0x90, 0x61, 0x41, 0xFF})).send, datagram(PayloadType::visca_inquiry, 3, kPanTiltInquiry));
  EXPECT_EQ(s.receive(reply(1, kDone1)).deliver, std::vector<Bytes>{kDone1});  // the first one's completion
}

TEST(ViscaIpSession, AHeldCompletionIsDeliveredWhenItsCommandIsReissued) {
  auto s = ready_session();
  (void)s.submit(kDrive);
  EXPECT_TRUE(s.receive(reply(1, kDone1)).deliver.empty());  // the ACK ahead of it was lost
  (void)s.on_timeout();
  const auto step = s.receive(vip::encode(vip::control_error(1, vip::ControlError::sequence)));
  EXPECT_EQ(step.deliver, std::vector<Bytes>{kDone1});
  EXPECT_EQ(step.send, datagram(PayloadType::visca_command, 2, kDrive));
}

TEST(ViscaIpSession, SequenceErrorOnAFirstTransmissionResynchronisesWithReset) {
  auto s = ready_session();
  (void)s.submit(kDrive);
  const auto step = s.receive(vip::encode(vip::control_error(1, vip::ControlError::sequence)));
  EXPECT_EQ(step.send, vip::encode(vip::reset(0)));
  EXPECT_FALSE(s.ready());
  EXPECT_EQ(s.receive(vip::encode(vip::reset_ack(0))).send, datagram(PayloadType::visca_command, 1, kDrive));
  EXPECT_EQ(s.counters().resets, 2U);
}

TEST(ViscaIpSession, MessageErrorRefusesAndMovesOn) {
  auto s = ready_session();
  (void)s.submit(kDrive);
  EXPECT_FALSE(s.submit(kPanTiltInquiry));
  const auto step = s.receive(vip::encode(vip::control_error(1, vip::ControlError::message)));
  EXPECT_EQ(step.send, datagram(PayloadType::visca_inquiry, 2, kPanTiltInquiry));
  EXPECT_EQ(s.counters().refused, 1U);
}

TEST(ViscaIpSession, MalformedDatagramsAndForeignTypesAreCounted) {
  auto s = ready_session();
  (void)s.submit(kDrive);
  EXPECT_TRUE(s.receive(Bytes{0x01, 0x11, 0x00}).deliver.empty());
  EXPECT_TRUE(s.receive(reply(1, {0x90, 0x41})).deliver.empty());  // not a VISCA packet
  EXPECT_TRUE(s.receive(datagram(PayloadType::visca_command, 1, kDrive)).deliver.empty());
  EXPECT_EQ(s.counters().malformed, 3U);
  EXPECT_TRUE(s.in_flight());
  EXPECT_TRUE(s.receive(vip::encode(vip::reset_ack(5))).deliver.empty());  // no RESET in flight
  EXPECT_EQ(s.receive(reply(1, kAck1)).deliver, std::vector<Bytes>{kAck1});
}

TEST(ViscaIpSession, AFullQueueDropsTheOldestWaitingPacket) {
  auto s = ready_session({3, 2});
  (void)s.submit(kAbsolute);  // in flight
  (void)s.submit({0x81, 0x21, 0xFF});
  (void)s.submit({0x81, 0x22, 0xFF});
  (void)s.submit(kDrive);
  EXPECT_EQ(s.counters().dropped, 1U);
  EXPECT_EQ(s.receive(reply(1, kAck1)).send, datagram(PayloadType::visca_command, 2, Bytes{0x81, 0x22, 0xFF}));
}

}  // namespace
}  // namespace minder::hw
