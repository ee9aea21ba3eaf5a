#include <minder/hardware/sim/visca_device.hpp>

#include <algorithm>
#include <cmath>

namespace minder::hw::sim {
namespace {
// Moves `x` toward `target` by at most `step`; true when it arrived.
bool approach(double& x, double target, double step) {
  if (std::abs(target - x) <= step) {
    x = target;
    return true;
  }
  x += target > x ? step : -step;
  return false;
}
}  // namespace

ViscaDevice::ViscaDevice(Params p) : params_(p), spec_(model_spec(p.model)) {}

HeadState ViscaDevice::state() const {
  HeadState s;
  s.pan_deg = pan_;
  s.tilt_deg = tilt_;
  s.zoom = zoom_ / spec_.zoom_max;
  s.pan_dps = pan_v_;
  s.tilt_dps = tilt_v_;
  s.busy_sockets = static_cast<unsigned>(std::count_if(sockets_.begin(), sockets_.end(), [](const auto& x) {
    return x.has_value();
  }));
  s.commands = commands_;
  s.errors_sent = errors_;
  s.discarded = framer_.discarded();
  return s;
}

void ViscaDevice::reply(Bytes& out, std::initializer_list<std::uint8_t> body) {
  out.push_back(visca::reply_header(params_.address));
  out.insert(out.end(), body.begin(), body.end());
  out.push_back(visca::kTerminator);
}

void ViscaDevice::error(Bytes& out, unsigned socket, std::uint8_t code) {
  ++errors_;
  reply(out, {static_cast<std::uint8_t>(0x60 | socket), code});
}

std::optional<unsigned> ViscaDevice::free_socket() const {
  for (unsigned i = 0; i < sockets_.size(); ++i)
    if (!sockets_[i]) return i + 1;
  return std::nullopt;
}

void ViscaDevice::clear() {
  sockets_ = {};
  pan_v_ = tilt_v_ = zoom_v_ = 0;
}

void ViscaDevice::receive(ByteView in, SimTime now, Bytes& out) {
  advance(now, out);
  for (const auto& packet : framer_.feed(in)) handle(packet, out);
}

void ViscaDevice::handle(const Bytes& p, Bytes& out) {
  if (p[0] == visca::kBroadcast) {
    if (p == Bytes{0x88, 0x30, 0x01, 0xFF}) {
      out.insert(out.end(), {0x88, 0x30, static_cast<std::uint8_t>(params_.address + 1), 0xFF});
    } else if (p == Bytes{0x88, 0x01, 0x00, 0x01, 0xFF}) {
      clear();
      out.insert(out.end(), p.begin(), p.end());
    }
    return;
  }
  if (p[0] != visca::header_to(params_.address)) return;  // for another camera on the chain
  ++commands_;
  const Bytes m(p.begin() + 1, p.end() - 1);
  if (m.size() == 1 && (m[0] & 0xF0) == 0x20) {
    const unsigned s = m[0] & 0x0F;
    if (s >= 1 && s <= 2 && sockets_[s - 1]) {
      if (sockets_[s - 1]->job == Job::zoom) zoom_v_ = 0;
      sockets_[s - 1].reset();
      error(out, s, 0x04);
    } else {
      error(out, s, 0x05);
    }
    return;
  }
  if (m.size() >= 2 && m[0] == 0x09) return inquiry(m, out);
  if (m == Bytes{0x01, 0x00, 0x01}) {
    clear();
    return reply(out, {0x50});
  }
  if (m.size() >= 2 && m[0] == 0x01 && m[1] == 0x06) return handle_pan_tilt(m, out);
  if (m.size() >= 2 && m[0] == 0x01 && m[1] == 0x04) return handle_zoom(m, out);
  error(out, 0, 0x02);
}

void ViscaDevice::handle_pan_tilt(const Bytes& m, Bytes& out) {
  if (!spec_.pan_tilt) return error(out, 0, 0x02);
  const auto speeds_ok = [&](std::uint8_t v, std::uint8_t w) {
    return v >= 1 && v <= spec_.max_pan_step && w >= 1 && w <= spec_.max_tilt_step;
  };
  const bool pan_tilt_job = std::any_of(sockets_.begin(), sockets_.end(), [](const auto& s) {
    return s && s->job != Job::zoom;
  });
  const auto socket = free_socket();
  if (m.size() == 7 && m[2] == 0x01) {  // Pan-tiltDrive
    const std::uint8_t d1 = m[5], d2 = m[6];
    if (!speeds_ok(m[3], m[4]) || d1 < 1 || d1 > 3 || d2 < 1 || d2 > 3) return error(out, 0, 0x02);
    if (pan_tilt_job) return error(out, 0, 0x41);
    if (!socket) return error(out, 0, 0x03);
    pan_v_ = d1 == 3 ? 0.0 : (d1 == 2 ? 1.0 : -1.0) * pan_speed_dps(spec_, m[3]);
    tilt_v_ = d2 == 3 ? 0.0 : (d2 == 1 ? 1.0 : -1.0) * tilt_speed_dps(spec_, m[4]);
    reply(out, {static_cast<std::uint8_t>(0x40 | *socket)});
    return reply(out, {static_cast<std::uint8_t>(0x50 | *socket)});
  }
  Socket job{Job::home};
  if (m.size() == 13 && m[2] == 0x02) {  // AbsolutePosition
    const auto pan = visca::get_nibbles(ByteView(m).subspan(5, 4));
    const auto tilt = visca::get_nibbles(ByteView(m).subspan(9, 4));
    if (!speeds_ok(m[3], m[4]) || !pan || !tilt) return error(out, 0, 0x02);
    job.job = Job::absolute;
    job.pan_target = static_cast<std::int16_t>(*pan) / spec_.pan_counts_per_deg;
    job.tilt_target = static_cast<std::int16_t>(*tilt) / spec_.tilt_counts_per_deg;
    constexpr double kSlack = 1e-6;
    if (job.pan_target < spec_.pan_min_deg - kSlack || job.pan_target > spec_.pan_max_deg + kSlack ||
        job.tilt_target < spec_.tilt_min_deg - kSlack || job.tilt_target > spec_.tilt_max_deg + kSlack)
      return error(out, 0, 0x02);
    job.pan_dps = pan_speed_dps(spec_, m[3]);
    job.tilt_dps = tilt_speed_dps(spec_, m[4]);
  } else if (m.size() == 3 && m[2] == 0x04) {  // Home
    job.pan_dps = spec_.pan_max_dps;
    job.tilt_dps = spec_.tilt_max_dps;
  } else {
    return error(out, 0, 0x02);
  }
  if (pan_tilt_job) return error(out, 0, 0x41);
  if (!socket) return error(out, 0, 0x03);
  pan_v_ = tilt_v_ = 0;
  sockets_[*socket - 1] = job;
  reply(out, {static_cast<std::uint8_t>(0x40 | *socket)});
}

void ViscaDevice::handle_zoom(const Bytes& m, Bytes& out) {
  const auto socket = free_socket();
  const double full_speed = spec_.zoom_max / spec_.zoom_travel_s;
  if (m.size() == 4 && m[2] == 0x07) {
    const std::uint8_t c = m[3];
    double v = 0;
    if (c == 0x02) v = full_speed / 2;
    else if (c == 0x03) v = -full_speed / 2;
    else if ((c & 0xF0) == 0x20 && (c & 0x0F) <= 7) v = full_speed * ((c & 0x0F) + 1) / 8.0;
    else if ((c & 0xF0) == 0x30 && (c & 0x0F) <= 7) v = -full_speed * ((c & 0x0F) + 1) / 8.0;
    else if (c != 0x00) return error(out, 0, 0x02);
    if (!socket) return error(out, 0, 0x03);
    zoom_v_ = v;
    reply(out, {static_cast<std::uint8_t>(0x40 | *socket)});
    return reply(out, {static_cast<std::uint8_t>(0x50 | *socket)});
  }
  if (m.size() == 7 && m[2] == 0x47) {
    const auto z = visca::get_nibbles(ByteView(m).subspan(3, 4));
    if (!z || *z > spec_.zoom_max) return error(out, 0, 0x02);
    if (!socket) return error(out, 0, 0x03);
    Socket job{Job::zoom};
    job.zoom_target = *z;
    zoom_v_ = 0;
    sockets_[*socket - 1] = job;
    return reply(out, {static_cast<std::uint8_t>(0x40 | *socket)});
  }
  if (m.size() == 4 && m[2] == 0x00 && (m[3] == 0x02 || m[3] == 0x03)) {
    if (!socket) return error(out, 0, 0x03);
    reply(out, {static_cast<std::uint8_t>(0x40 | *socket)});
    return reply(out, {static_cast<std::uint8_t>(0x50 | *socket)});
  }
  error(out, 0, 0x02);
}

void ViscaDevice::inquiry(const Bytes& m, Bytes& out) {
  const auto hdr = visca::reply_header(params_.address);
  if (m == Bytes{0x09, 0x06, 0x12} && spec_.pan_tilt) {
    Bytes r{hdr, 0x50};
    visca::put_nibbles(r, static_cast<std::uint16_t>(static_cast<std::int16_t>(std::lround(pan_ * spec_.pan_counts_per_deg))));
    visca::put_nibbles(r, static_cast<std::uint16_t>(static_cast<std::int16_t>(std::lround(tilt_ * spec_.tilt_counts_per_deg))));
    r.push_back(0xFF);
    out.insert(out.end(), r.begin(), r.end());
  } else if (m == Bytes{0x09, 0x04, 0x47}) {
    Bytes r{hdr, 0x50};
    visca::put_nibbles(r, static_cast<std::uint16_t>(std::lround(zoom_)));
    r.push_back(0xFF);
    out.insert(out.end(), r.begin(), r.end());
  } else if (m == Bytes{0x09, 0x04, 0x00}) {
    reply(out, {0x50, 0x02});
  } else if (m == Bytes{0x09, 0x06, 0x11} && spec_.pan_tilt) {
    reply(out, {0x50, spec_.max_pan_step, spec_.max_tilt_step});
  } else if (m == Bytes{0x09, 0x00, 0x02}) {
    const std::uint8_t model_lo = params_.model == PtzModel::evi_d30 ? 0x02 : 0x24;
    reply(out, {0x50, 0x00, 0x20, 0x04, model_lo, 0x01, 0x00, 0x02});
  } else {
    error(out, 0, 0x02);
  }
}

void ViscaDevice::advance(SimTime now, Bytes& out) {
  const double dt = std::chrono::duration<double>(now - last_).count();
  last_ = now;
  if (dt <= 0) return;
  pan_ = std::clamp(pan_ + pan_v_ * dt, spec_.pan_min_deg, spec_.pan_max_deg);
  tilt_ = std::clamp(tilt_ + tilt_v_ * dt, spec_.tilt_min_deg, spec_.tilt_max_deg);
  zoom_ = std::clamp(zoom_ + zoom_v_ * dt, 0.0, static_cast<double>(spec_.zoom_max));
  for (unsigned i = 0; i < sockets_.size(); ++i) {
    auto& s = sockets_[i];
    if (!s) continue;
    bool done = false;
    if (s->job == Job::zoom) {
      done = approach(zoom_, s->zoom_target, spec_.zoom_max / spec_.zoom_travel_s * dt);
    } else {
      const bool p = approach(pan_, s->pan_target, s->pan_dps * dt);
      const bool t = approach(tilt_, s->tilt_target, s->tilt_dps * dt);
      done = p && t;
    }
    if (done) {
      s.reset();
      reply(out, {static_cast<std::uint8_t>(0x50 | (i + 1))});
    }
  }
}

}  // namespace minder::hw::sim
