#include <minder/hardware/net/visca_ip_session.hpp>

#include <algorithm>

#include <minder/hardware/codec/visca.hpp>

namespace minder::hw::visca_ip {
namespace {

// Answered messages remembered for matching late completions and spotting duplicates. A long
// absolute move completes many polls after its ACK, so the window spans tens of seconds of traffic.
constexpr std::size_t kWindow = 256;

bool is_visca_reply(const Bytes& p) {
  return p.size() >= visca::kMinPacket && p.size() <= visca::kMaxPacket && p.back() == visca::kTerminator &&
         (p[0] & 0x80) != 0;
}

}  // namespace

ControllerSession::ControllerSession(SessionParams params) : params_(params) {}

Bytes ControllerSession::start() {
  if (in_flight_ && !in_flight_->reset) queue_.push_front(in_flight_->message.payload);
  ready_ = false;
  recent_.clear();
  in_flight_ = InFlight{reset(0), true, false, 1, std::nullopt};
  // The camera counts from 0 after RESET; the first message after it carries 1.
  next_sequence_ = 1;
  ++counters_.resets;
  ++counters_.sent;
  return encode(in_flight_->message);
}

std::optional<Bytes> ControllerSession::submit(Bytes visca_packet) {
  if (queue_.size() >= params_.max_queued) {
    queue_.pop_front();
    ++counters_.dropped;
  }
  queue_.push_back(std::move(visca_packet));
  return next();
}

std::optional<Bytes> ControllerSession::next() {
  if (!ready_ || in_flight_ || queue_.empty()) return std::nullopt;
  Bytes packet = std::move(queue_.front());
  queue_.pop_front();
  const auto type = request_type(packet);
  in_flight_ = InFlight{Message{type, next_sequence_++, std::move(packet)}, false, type == PayloadType::visca_command,
                        1, std::nullopt};
  ++counters_.sent;
  return encode(in_flight_->message);
}

std::optional<Bytes> ControllerSession::on_timeout() {
  if (!in_flight_ || in_flight_->transmissions > params_.max_retransmits) return std::nullopt;
  ++in_flight_->transmissions;
  ++counters_.retransmits;
  return encode(in_flight_->message);
}

ControllerSession::Step ControllerSession::receive(ByteView datagram) {
  Step step;
  const auto m = decode(datagram);
  if (!m) {
    ++counters_.malformed;
    return step;
  }
  switch (m->type) {
    case PayloadType::visca_reply: on_visca_reply(*m, step); break;
    case PayloadType::control_reply:
    case PayloadType::control_command: on_control(*m, step); break;
    default: ++counters_.malformed; break;  // a controller's message type, not a camera's
  }
  return step;
}

void ControllerSession::answer(Step& step) {
  Answered a{in_flight_->message.sequence, in_flight_->command, step.deliver};
  if (in_flight_->held_completion) {
    step.deliver.push_back(*in_flight_->held_completion);
    a.delivered.push_back(std::move(*in_flight_->held_completion));
  }
  recent_.push_back(std::move(a));
  if (recent_.size() > kWindow) recent_.pop_front();
  in_flight_.reset();
  step.send = next();
}

void ControllerSession::on_visca_reply(const Message& m, Step& step) {
  const Bytes& p = m.payload;
  if (!is_visca_reply(p)) {
    ++counters_.malformed;
    return;
  }
  if (in_flight_ && !in_flight_->reset && m.sequence == in_flight_->message.sequence) {
    const unsigned kind = p[1] >> 4, socket = p[1] & 0x0F;
    if (in_flight_->command && kind == 0x5 && socket != 0) {
      in_flight_->held_completion = p;  // overtook its ACK
      return;
    }
    step.deliver.push_back(p);
    answer(step);
    return;
  }
  const auto a = std::find_if(recent_.begin(), recent_.end(), [&](const Answered& x) { return x.sequence == m.sequence; });
  if (a == recent_.end() || !a->command) {
    ++counters_.stale;  // nothing sent under that number lately, or an inquiry already answered
    return;
  }
  if (std::find(a->delivered.begin(), a->delivered.end(), p) != a->delivered.end()) {
    ++counters_.duplicates;
    return;
  }
  a->delivered.push_back(p);
  step.deliver.push_back(p);
}

void ControllerSession::on_control(const Message& m, Step& step) {
  if (!in_flight_ || m.sequence != in_flight_->message.sequence) {
    ++counters_.stale;
    return;
  }
  if (m.type == PayloadType::control_reply) {
    if (!in_flight_->reset || m.payload != Bytes{kResetAck}) {
      ++counters_.stale;
      return;
    }
    in_flight_.reset();
    ready_ = true;
    step.send = next();
    return;
  }
  const auto error = control_error_of(m);
  if (!error || in_flight_->reset) {
    ++counters_.stale;
    return;
  }
  if (*error == ControlError::message) {
    ++counters_.refused;
    answer(step);
    return;
  }
  if (in_flight_->transmissions == 1) {
    step.send = start();  // the camera expects other numbers: resynchronise
    return;
  }
  // Performed, and its reply lost: the old number is retired (late replies to it still find it)
  // and the packet goes out again, first in line, under a new one.
  queue_.push_front(in_flight_->message.payload);
  ++counters_.reissued;
  answer(step);
}

}  // namespace minder::hw::visca_ip
