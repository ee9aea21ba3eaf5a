// The controller's half of Sony VISCA over IP as a pure state machine, driven by the UDP port
// (visca_ip_port.hpp): it opens with RESET, numbers every outgoing VISCA packet, keeps one message
// in flight (stop-and-wait, as Sony's delivery confirmation describes), resends it on timeout under
// the same sequence number, matches replies by sequence number and hands each reply to the driver
// once, in protocol order. No I/O and no clock: the caller transmits what it returns and calls
// on_timeout() when the retransmit timer it runs (while in_flight()) expires.
//
// Replies: one for the message in flight answers it (ACK, error, inquiry answer, or the completion
// of IF_Clear); a completion that overtakes its command's ACK is held back and delivered right
// after it; later replies to an answered command (its completion) are delivered once; a datagram
// already delivered (duplicate), one for a sequence number not recently sent (stale) and a
// malformed one are ignored and counted.
//
// The camera's control ERROR 0F 01 (sequence number) for a retransmitted message means it already
// performed it and the reply was lost. As Sony's delivery confirmation advises, the message is sent
// again under a new sequence number, so the driver gets its answer instead of waiting out its
// deadline: an inquiry or a drive changes nothing by being repeated; a repeated absolute move or
// home while the first still runs is answered "not executable" and the first one completes. 0F 01
// for a message sent once means the camera is out of step: the session sends RESET again and then
// the message. ERROR 0F 02 refuses the message.
//
// Not thread-safe (plain state).
#pragma once

#include <cstdint>
#include <deque>
#include <optional>
#include <vector>

#include <minder/hardware/codec/bytes.hpp>
#include <minder/hardware/codec/visca_ip.hpp>

namespace minder::hw::visca_ip {

struct SessionParams {
  unsigned max_retransmits = 3;   // resends of one message before the camera counts as unreachable
  std::size_t max_queued = 16;    // VISCA packets waiting for the wire; the oldest is dropped beyond
};

struct SessionCounters {
  std::uint64_t sent = 0;         // messages transmitted for the first time (RESET included)
  std::uint64_t retransmits = 0;
  std::uint64_t resets = 0;
  std::uint64_t reissued = 0;     // messages sent again under a new number after ERROR 0F 01
  std::uint64_t refused = 0;      // messages the camera refused with ERROR 0F 02
  std::uint64_t duplicates = 0;   // replies already delivered, ignored
  std::uint64_t stale = 0;        // replies to nothing recently sent, ignored
  std::uint64_t malformed = 0;    // datagrams that do not decode, ignored
  std::uint64_t dropped = 0;      // queued packets dropped because the queue was full
};

class ControllerSession {
 public:
  explicit ControllerSession(SessionParams params = {});

  // Begins (again) with RESET and returns its datagram; submitted packets wait for its ACK.
  [[nodiscard]] Bytes start();
  // A VISCA packet from the driver: the datagram to transmit now, or nullopt when it waits.
  [[nodiscard]] std::optional<Bytes> submit(Bytes visca_packet);

  struct Step {
    std::vector<Bytes> deliver;  // VISCA replies for the driver, in order
    std::optional<Bytes> send;   // a datagram to transmit now
  };
  [[nodiscard]] Step receive(ByteView datagram);
  // Precondition: in_flight(). The datagram to resend, or nullopt when the retransmissions are
  // exhausted (the camera is unreachable).
  [[nodiscard]] std::optional<Bytes> on_timeout();

  [[nodiscard]] bool ready() const { return ready_; }
  [[nodiscard]] bool in_flight() const { return in_flight_.has_value(); }
  [[nodiscard]] std::size_t queued() const { return queue_.size(); }
  [[nodiscard]] const SessionCounters& counters() const { return counters_; }

 private:
  struct InFlight {
    Message message;
    bool reset = false;
    bool command = false;  // expects an ACK before its completion
    unsigned transmissions = 1;
    std::optional<Bytes> held_completion;
  };
  struct Answered {
    std::uint32_t sequence;
    bool command;
    std::vector<Bytes> delivered;
  };

  std::optional<Bytes> next();
  void answer(Step& step);
  void on_visca_reply(const Message& m, Step& step);
  void on_control(const Message& m, Step& step);

  SessionParams params_;
  std::optional<InFlight> in_flight_;
  std::deque<Bytes> queue_;
  std::deque<Answered> recent_;
  std::uint32_t next_sequence_ = 0;
  bool ready_ = false;
  SessionCounters counters_;
};

}  // namespace minder::hw::visca_ip
