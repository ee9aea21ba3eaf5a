// VISCA PTZ driver. One exchange awaits its reply at a time (VISCA replies to inquiries carry no
// socket, so lock-step is the only unambiguous way), while socket completions are dispatched
// whenever they arrive. Desired motion is kept as "latest request wins" slots that the pump turns
// into packets once the wire is free.
//
// A completion is a message the camera sends on its own; on a lossy network (VISCA over IP) one can
// be lost. A move whose target the position polls have reported kPollsAtTarget times in a row is
// over, completion or not, so its socket does not stay marked busy; a drive holds no socket.
#include <minder/hardware/ptz.hpp>

#include <algorithm>
#include <array>
#include <cmath>

#include <minder/hardware/codec/visca.hpp>

#include "link_engine.hpp"

namespace minder::hw {
namespace {

enum class Job { drive, absolute, home, zoom };
enum class Awaiting { none, address_set, if_clear, command, pan_tilt_inquiry, zoom_inquiry, cancel };

struct DriveCmd {
  std::uint8_t pan_step = 1, tilt_step = 1;
  visca::PanDir pan = visca::PanDir::stop;
  visca::TiltDir tilt = visca::TiltDir::stop;
  bool operator==(const DriveCmd&) const = default;
};
struct MoveCmd {
  std::int16_t pan = 0, tilt = 0;
  bool operator==(const MoveCmd&) const = default;
};
// Where a socket's job ends (counts / raw zoom), and how many polls in a row have seen it there.
struct SocketTarget {
  std::optional<MoveCmd> position;
  std::optional<std::uint16_t> zoom;
  unsigned polls_at_target = 0;
};
constexpr unsigned kPollsAtTarget = 2;

class ViscaPtz final : public PtzDriver, public detail::LinkEngine {
 public:
  ViscaPtz(const net::any_io_executor& ex, PortOpener opener, std::string port, ViscaParams p, LinkParams link)
      : LinkEngine(ex, std::move(opener), link, detail::link_identity("ptz", "visca", std::move(port))),
        params_(p),
        spec_(model_spec(p.model)) {
    status_.model = p.model;
    status_.pan_tilt = spec_.pan_tilt;
  }

  void drive(double pan_dps, double tilt_dps) override {
    post([this, pan_dps, tilt_dps] {
      if (!require_pan_tilt()) return;
      DriveCmd d;
      d.pan_step = pan_speed_step(spec_, pan_dps);
      d.tilt_step = tilt_speed_step(spec_, tilt_dps);
      d.pan = pan_dps > 0 ? visca::PanDir::right : pan_dps < 0 ? visca::PanDir::left : visca::PanDir::stop;
      d.tilt = tilt_dps > 0 ? visca::TiltDir::up : tilt_dps < 0 ? visca::TiltDir::down : visca::TiltDir::stop;
      pending_move_.reset();
      pending_home_ = false;
      pending_drive_ = d;
      publish([&](PtzStatus& s) {
        s.drive_pan_dps = d.pan == visca::PanDir::stop ? 0.0 : std::copysign(pan_speed_dps(spec_, d.pan_step), pan_dps);
        s.drive_tilt_dps =
            d.tilt == visca::TiltDir::stop ? 0.0 : std::copysign(tilt_speed_dps(spec_, d.tilt_step), tilt_dps);
      });
      pump();
    });
  }

  void move_to(double pan_deg, double tilt_deg) override {
    post([this, pan_deg, tilt_deg] {
      if (!require_pan_tilt()) return;
      const double pan = std::clamp(pan_deg, spec_.pan_min_deg, spec_.pan_max_deg);
      const double tilt = std::clamp(tilt_deg, spec_.tilt_min_deg, spec_.tilt_max_deg);
      pending_move_ = MoveCmd{static_cast<std::int16_t>(std::lround(pan * spec_.pan_counts_per_deg)),
                              static_cast<std::int16_t>(std::lround(tilt * spec_.tilt_counts_per_deg))};
      pending_drive_.reset();
      pending_home_ = false;
      clear_drive_status();
      pump();
    });
  }

  void home() override {
    post([this] {
      if (!require_pan_tilt()) return;
      pending_home_ = true;
      pending_move_.reset();
      pending_drive_.reset();
      clear_drive_status();
      pump();
    });
  }

  void zoom_to(double fraction) override {
    post([this, fraction] {
      pending_zoom_ = static_cast<std::uint16_t>(std::lround(std::clamp(fraction, 0.0, 1.0) * spec_.zoom_max));
      pump();
    });
  }

  void stop_motion() override {
    post([this] {
      pending_move_.reset();
      pending_home_ = false;
      pending_zoom_.reset();
      stop_requested_ = true;
      if (spec_.pan_tilt) pending_drive_ = DriveCmd{};
      clear_drive_status();
      pump();
    });
  }

  PtzStatus status() const override {
    std::lock_guard lock(status_mu_);
    return status_;
  }

 private:
  template <class F>
  void publish(F&& f) {
    std::lock_guard lock(status_mu_);
    f(status_);
  }

  bool require_pan_tilt() {
    if (spec_.pan_tilt) return true;
    publish([](PtzStatus& s) { s.last_device_error = "model has no pan/tilt"; });
    return false;
  }

  void clear_drive_status() {
    publish([](PtzStatus& s) {
      s.drive_pan_dps = 0.0;
      s.drive_tilt_dps = 0.0;
    });
  }

  // --- LinkEngine ---
  void on_open() override {
    begin_handshake();
    start_ticker(params_.poll_period);
  }

  void on_down() override {
    awaiting_ = Awaiting::none;
    clear_sockets();
    last_drive_.reset();
    // Nothing from before the loss is replayed: the head comes back stopped.
    pending_drive_.reset();
    pending_move_.reset();
    pending_home_ = false;
    pending_zoom_.reset();
    stop_requested_ = false;
    ready_ = false;
    timeouts_in_row_ = 0;
    publish([](PtzStatus& s) {
      s.drive_pan_dps = s.drive_tilt_dps = 0.0;
      s.moving = false;
      s.busy_sockets = 0;
    });
  }

  void on_stop() override {
    if (!ready_) return;
    for (unsigned i = 0; i < sockets_.size(); ++i)
      if (sockets_[i]) send(visca::cancel(params_.address, i + 1));
    if (spec_.pan_tilt)
      send(visca::pan_tilt_drive(params_.address, 1, 1, visca::PanDir::stop, visca::TiltDir::stop));
    send(visca::zoom_stop(params_.address));
  }

  void on_tick() override {
    poll_due_ = true;
    pump();
  }

  void on_bytes(ByteView bytes) override {
    const auto before = framer_.discarded();
    for (const auto& packet : framer_.feed(bytes)) {
      const auto reply = visca::parse_reply(packet);
      if (!reply) {
        note_discarded(packet.size());
        continue;
      }
      note_message();
      handle(*reply);
      if (!is_open()) return;
    }
    note_discarded(framer_.discarded() - before);
    pump();
  }

  // --- protocol ---
  void begin_handshake() {
    ready_ = false;
    awaiting_ = Awaiting::none;
    clear_sockets();
    if (params_.daisy_chain)
      exchange(visca::address_set(), Awaiting::address_set);
    else
      exchange(visca::if_clear(params_.address), Awaiting::if_clear);
  }

  void handshake_done() {
    answered();
    ready_ = true;
    clear_sockets();
    mark_ready();
  }

  void exchange(Bytes packet, Awaiting what) {
    awaiting_ = what;
    send(std::move(packet));
    expect_within(params_.reply_timeout, [this, what] { on_timeout(what); });
  }

  void answered() {
    awaiting_ = Awaiting::none;
    timeouts_in_row_ = 0;
    met_deadline();
  }

  void on_timeout(Awaiting what) {
    awaiting_ = Awaiting::none;
    ++timeouts_in_row_;
    if (what == Awaiting::address_set || what == Awaiting::if_clear) {
      fail(LinkStatus::error, "no reply to VISCA handshake");
      return;
    }
    if (timeouts_in_row_ >= params_.max_timeouts) {
      fail(LinkStatus::error, "camera not answering");
      return;
    }
    pump();
  }

  void handle(const visca::Reply& r) {
    using visca::ReplyKind;
    switch (r.kind) {
      case ReplyKind::address_set:
        if (awaiting_ == Awaiting::address_set) {
          answered();
          exchange(visca::if_clear_broadcast(), Awaiting::if_clear);
        }
        return;
      case ReplyKind::if_clear:
        if (awaiting_ == Awaiting::if_clear) handshake_done();
        return;
      case ReplyKind::network_change: begin_handshake(); return;
      case ReplyKind::ack:
        if (awaiting_ == Awaiting::command && r.socket >= 1 && r.socket <= 2) {
          // A continuous drive completes with its ACK (the camera sends both at once): it holds
          // no socket, so a completion lost with it cannot leave one marked busy.
          if (sent_job_ != Job::drive) {
            sockets_[r.socket - 1] = sent_job_;
            targets_[r.socket - 1] = sent_target_;
          }
          answered();
          publish_sockets();
        }
        return;
      case ReplyKind::completion:
        if (r.socket == 0 && awaiting_ == Awaiting::if_clear && r.data.empty()) {
          handshake_done();
        } else if (r.socket == 0) {
          on_inquiry_answer(r.data);
        } else if (r.socket <= 2) {
          free_socket(r.socket - 1);
          publish_sockets();
        }
        return;
      case ReplyKind::error: on_error(r); return;
    }
  }

  void on_inquiry_answer(const Bytes& data) {
    if (awaiting_ == Awaiting::pan_tilt_inquiry && data.size() == 8) {
      const auto pan = visca::get_nibbles(ByteView(data).first(4));
      const auto tilt = visca::get_nibbles(ByteView(data).subspan(4));
      if (pan && tilt) {
        publish([&](PtzStatus& s) {
          s.pan_deg = static_cast<std::int16_t>(*pan) / spec_.pan_counts_per_deg;
          s.tilt_deg = static_cast<std::int16_t>(*tilt) / spec_.tilt_counts_per_deg;
          s.updated = std::chrono::system_clock::now();
        });
        const MoveCmd at{static_cast<std::int16_t>(*pan), static_cast<std::int16_t>(*tilt)};
        for (unsigned i = 0; i < targets_.size(); ++i)
          if (sockets_[i] && targets_[i].position) polled(i, *targets_[i].position == at);
      }
      answered();
    } else if (awaiting_ == Awaiting::zoom_inquiry && data.size() == 4) {
      if (const auto z = visca::get_nibbles(data)) {
        publish([&](PtzStatus& s) {
          s.zoom_raw = *z;
          s.zoom = std::min(1.0, static_cast<double>(*z) / spec_.zoom_max);
          s.updated = std::chrono::system_clock::now();
        });
        for (unsigned i = 0; i < targets_.size(); ++i)
          if (sockets_[i] && targets_[i].zoom) polled(i, *targets_[i].zoom == *z);
      }
      answered();
    }
  }

  void on_error(const visca::Reply& r) {
    const bool cancelled = r.error == 0x04 || r.error == 0x05;
    if (cancelled && r.socket >= 1 && r.socket <= 2) {
      free_socket(r.socket - 1);
      publish_sockets();
      if (awaiting_ == Awaiting::cancel) answered();
      return;
    }
    note_device_error();
    publish([&](PtzStatus& s) { s.last_device_error = visca::error_name(r.error); });
    if (r.socket >= 1 && r.socket <= 2) {
      free_socket(r.socket - 1);
      publish_sockets();
    }
    // The command or inquiry in flight was refused; the wire is free again.
    if (awaiting_ == Awaiting::command || awaiting_ == Awaiting::pan_tilt_inquiry ||
        awaiting_ == Awaiting::zoom_inquiry || awaiting_ == Awaiting::cancel) {
      if (awaiting_ == Awaiting::command && sent_job_ == Job::drive) last_drive_.reset();
      answered();
    }
  }

  void publish_sockets() {
    const bool moving = std::any_of(sockets_.begin(), sockets_.end(), [](const auto& j) {
      return j && (*j == Job::absolute || *j == Job::home || *j == Job::zoom);
    });
    const auto busy = static_cast<unsigned>(std::count_if(sockets_.begin(), sockets_.end(), [](const auto& j) {
      return j.has_value();
    }));
    publish([&](PtzStatus& s) {
      s.moving = moving;
      s.busy_sockets = busy;
    });
  }

  std::optional<unsigned> busy_socket(bool pan_tilt_only) const {
    for (unsigned i = 0; i < sockets_.size(); ++i) {
      if (!sockets_[i]) continue;
      if (!pan_tilt_only || *sockets_[i] == Job::absolute || *sockets_[i] == Job::home) return i + 1;
    }
    return std::nullopt;
  }

  void free_socket(unsigned i) {
    sockets_[i].reset();
    targets_[i] = {};
  }

  void clear_sockets() {
    sockets_ = {};
    targets_ = {};
  }

  // A poll saw socket i's job at its target (or not).
  void polled(unsigned i, bool at_target) {
    auto& t = targets_[i];
    t.polls_at_target = at_target ? t.polls_at_target + 1 : 0;
    if (t.polls_at_target < kPollsAtTarget) return;
    free_socket(i);
    publish_sockets();
  }

  bool sockets_full() const { return sockets_[0].has_value() && sockets_[1].has_value(); }

  void cancel_socket(unsigned socket) { exchange(visca::cancel(params_.address, socket), Awaiting::cancel); }

  void command(Bytes packet, Job job, SocketTarget target = {}) {
    sent_job_ = job;
    sent_target_ = target;
    exchange(std::move(packet), Awaiting::command);
  }

  void pump() {
    if (!ready_ || awaiting_ != Awaiting::none || !is_open()) return;
    if (stop_requested_) {
      if (const auto s = busy_socket(false)) return cancel_socket(*s);
      stop_requested_ = false;
      last_drive_.reset();  // the stop drive goes out even if the last drive was a stop
    }
    if (pending_drive_) {
      // A drive while an absolute move runs is refused by the camera: cancel the move first.
      if (const auto s = busy_socket(true)) return cancel_socket(*s);
      if (sockets_full()) return cancel_socket(1);
      const DriveCmd d = *pending_drive_;
      pending_drive_.reset();
      if (last_drive_ == d) return pump();
      last_drive_ = d;
      return command(visca::pan_tilt_drive(params_.address, d.pan_step, d.tilt_step, d.pan, d.tilt), Job::drive);
    }
    if (pending_move_ || pending_home_) {
      if (const auto s = busy_socket(true)) return cancel_socket(*s);
      if (sockets_full()) return cancel_socket(1);
      last_drive_.reset();
      if (pending_home_) {
        pending_home_ = false;
        return command(visca::home(params_.address), Job::home, {MoveCmd{}, std::nullopt, 0});
      }
      const MoveCmd m = *pending_move_;
      pending_move_.reset();
      return command(visca::absolute_position(params_.address, spec_.max_pan_step, spec_.max_tilt_step, m.pan, m.tilt),
                     Job::absolute, {m, std::nullopt, 0});
    }
    if (pending_zoom_) {
      if (sockets_full()) return cancel_socket(1);
      const auto z = *pending_zoom_;
      pending_zoom_.reset();
      return command(visca::zoom_direct(params_.address, z), Job::zoom, {std::nullopt, z, 0});
    }
    if (poll_due_) {
      poll_due_ = false;
      poll_pan_tilt_ = !poll_pan_tilt_;
      if (poll_pan_tilt_ && spec_.pan_tilt)
        return exchange(visca::pan_tilt_pos_inquiry(params_.address), Awaiting::pan_tilt_inquiry);
      return exchange(visca::zoom_pos_inquiry(params_.address), Awaiting::zoom_inquiry);
    }
  }

  ViscaParams params_;
  const PtzModelSpec& spec_;
  visca::Framer framer_;
  Awaiting awaiting_ = Awaiting::none;
  Job sent_job_ = Job::drive;
  std::array<std::optional<Job>, 2> sockets_{};
  std::array<SocketTarget, 2> targets_{};
  SocketTarget sent_target_;
  bool ready_ = false;
  bool poll_due_ = false;
  bool poll_pan_tilt_ = false;
  bool stop_requested_ = false;
  unsigned timeouts_in_row_ = 0;
  std::optional<DriveCmd> pending_drive_;
  std::optional<DriveCmd> last_drive_;
  std::optional<MoveCmd> pending_move_;
  bool pending_home_ = false;
  std::optional<std::uint16_t> pending_zoom_;

  mutable std::mutex status_mu_;
  PtzStatus status_;
};

}  // namespace

std::shared_ptr<PtzDriver> make_visca_ptz(const boost::asio::any_io_executor& executor, PortOpener opener,
                                          std::string port_label, ViscaParams params, LinkParams link) {
  return std::make_shared<ViscaPtz>(executor, std::move(opener), std::move(port_label), params, link);
}

}  // namespace minder::hw
