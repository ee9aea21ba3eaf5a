#include <minder/hardware/sim/visca_ip_camera.hpp>

namespace minder::hw::sim {

namespace vip = visca_ip;

ViscaIpCamera::ViscaIpCamera(ViscaDevice::Params params) : head_(params) {}

void ViscaIpCamera::emit(const Bytes& head_output, std::optional<std::uint32_t> answering, std::vector<Bytes>& out) {
  for (auto& packet : framer_.feed(head_output)) {
    const unsigned kind = packet[1] >> 4, socket = packet[1] & 0x0F;
    const bool on_socket = socket >= 1 && socket <= socket_sequence_.size();
    if (answering && kind == 0x4 && on_socket) socket_sequence_[socket - 1] = *answering;
    std::uint32_t sequence = answering.value_or(0);
    if (!answering && on_socket) sequence = socket_sequence_[socket - 1];
    out.push_back(vip::encode({vip::PayloadType::visca_reply, sequence, std::move(packet)}));
  }
}

void ViscaIpCamera::advance(SimTime now, std::vector<Bytes>& out) {
  Bytes head_output;
  head_.advance(now, head_output);
  emit(head_output, std::nullopt, out);
}

void ViscaIpCamera::receive(ByteView datagram, SimTime now, std::vector<Bytes>& out) {
  const auto m = vip::decode(datagram);
  if (!m) {
    ++counters_.malformed;
    return;
  }
  ++counters_.datagrams;
  // Completions due before this message go out first, under their own commands' numbers.
  advance(now, out);
  switch (m->type) {
    case vip::PayloadType::control_command:
      if (m->payload == Bytes{vip::kReset}) {
        ++counters_.resets;
        last_performed_.reset();
        out.push_back(vip::encode(vip::reset_ack(m->sequence)));
        return;
      }
      break;
    case vip::PayloadType::visca_command:
    case vip::PayloadType::visca_inquiry:
    case vip::PayloadType::device_setting: {
      if (m->payload[0] == visca::kBroadcast) return;  // no daisy chain behind an IP camera
      if (last_performed_ && m->sequence <= *last_performed_) {
        ++counters_.repeats_refused;
        out.push_back(vip::encode(vip::control_error(m->sequence, vip::ControlError::sequence)));
        return;
      }
      last_performed_ = m->sequence;
      ++counters_.performed;
      Bytes head_output;
      head_.receive(m->payload, now, head_output);
      emit(head_output, m->sequence, out);
      return;
    }
    default: break;
  }
  ++counters_.types_refused;
  out.push_back(vip::encode(vip::control_error(m->sequence, vip::ControlError::message)));
}

}  // namespace minder::hw::sim
