#include <minder/server/control/control_loop.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <future>
#include <mutex>

#include <boost/asio/post.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/strand.hpp>

#include <minder/common/shared_holder.hpp>
#include <minder/core/people/camera_bearing.hpp>
#include <minder/hardware/devices.hpp>
#include <minder/server/control/control_devices.hpp>

namespace minder::server {
namespace ctl = core::control;
namespace net = boost::asio;
using Clock = std::chrono::steady_clock;
using nlohmann::json;

const char* to_string(ControlMode m) {
  switch (m) {
    case ControlMode::automatic: return "auto";
    case ControlMode::manual: return "manual";
    case ControlMode::stopped: return "stopped";
  }
  return "stopped";
}

std::optional<ControlMode> control_mode_from_string(std::string_view s) {
  if (s == "auto") return ControlMode::automatic;
  if (s == "manual") return ControlMode::manual;
  if (s == "stopped") return ControlMode::stopped;
  return std::nullopt;
}

struct ControlLoop::Impl : std::enable_shared_from_this<Impl> {
  Impl(net::any_io_executor executor, std::shared_ptr<ControlDevices> d, ControlParams p, ControlClock c)
      : owned(std::move(d)), devices(*owned), params(std::move(p)), clock(std::move(c)),
        strand(net::make_strand(std::move(executor))),
        requested_mode(params.mode), controller(ctl::make_controller(params.controller)), states(params.states),
        picker(params.target), mode(params.mode), timer(strand) {}

  std::shared_ptr<ControlDevices> owned;
  ControlDevices& devices;
  const ControlParams params;
  const ControlClock clock;  // what the stall, stale-laser and manual-duration checks measure
  net::strand<net::any_io_executor> strand;

  // --- what other threads read or write -----------------------------------------------------

  // Held while a request changes the mode and posts its work, so the strand applies mode changes
  // (and the manual commands checked against them) in the order requested_mode went through them.
  std::mutex request_mu;
  std::atomic<ControlMode> requested_mode;  // written under request_mu; what mode() and snapshot() report
  std::optional<int> person_designation;    // under request_mu: what target_person() reports
  std::atomic<std::uint64_t> e_stops{0};
  struct Published {
    json message;                           // the `control` message of the last decision
    std::optional<double> frame_interval;   // s, between the last two frames
  };
  common::SharedHolder<const Published> published{std::make_shared<const Published>()};

  // --- strand only --------------------------------------------------------------------------

  std::unique_ptr<ctl::Controller> controller;
  ctl::FollowStateMachine states;
  TargetPicker picker;
  ControlMode mode;
  std::optional<int> designated;         // the face track set by set_target_track
  std::optional<int> designated_person;  // the laser person set by set_target_person
  struct Persons {
    LaserPersons people;
    Clock::time_point received;
  };
  std::optional<Persons> persons;  // the latest scan's, from on_persons
  bool person_in_doubt = false;    // on the last frame: the master identity's person is in doubt
  std::optional<Clock::time_point> last_frame;
  bool stalled = false;
  std::optional<double> last_t, frame_interval;
  double last_bearing = 0.0;  // of the target, when last seen (CCW +)
  double sweep_dir = 1.0;
  std::optional<std::string> safety_reason;  // latched reason of the last safety stop in auto
  std::optional<std::string> e_stop_reason;  // why the last e-stop stopped the robot, until the mode changes
  struct Manual {
    double left, right;
    Clock::time_point until;
  };
  std::optional<Manual> manual_wheels;
  json last = json::object();
  net::steady_timer timer;  // the watchdog
  bool shut_down = false;   // set by the destructor's handler: later handlers touch nothing

  // Runs `f` on the strand, unless the loop has been shut down by then. The handler owns the Impl.
  template <class F>
  void post(F&& f) {
    net::post(strand, [self = shared_from_this(), f = std::forward<F>(f)]() mutable {
      if (!self->shut_down) f();
    });
  }

  void publish() { published.store(std::make_shared<const Published>(Published{last, frame_interval})); }

  // --- frame path ---------------------------------------------------------------------------

  void frame(const core::FrameResult& f) {
    last_frame = clock();
    stalled = false;
    if (last_t && f.t > *last_t) frame_interval = f.t - *last_t;
    last_t = f.t;

    const auto ptz = devices.ptz_position();
    const double pan = ptz.pan_deg.value_or(0.0);
    const double tilt = ptz.tilt_deg.value_or(0.0);
    TargetChoice choice = picker.pick(f, designated, params.follow_nearest);
    const std::optional<LaserPerson> person = person_target(choice);
    const auto& target = choice.target;

    std::optional<std::string> fault = devices.link_fault();
    ctl::StateObservation obs{.auto_mode = mode == ControlMode::automatic && !fault,
                              .idle_reason = fault           ? fault
                                             : e_stop_reason ? e_stop_reason
                                                             : std::optional<std::string>(std::string("mode ") + to_string(mode)),
                              .faces = choice.faces,
                              .ruled_out = choice.ruled_out,
                              .target_track = target ? std::optional(target->id) : std::nullopt,
                              .target_person = person ? std::optional(person->id) : std::nullopt};
    const auto state = states.update(obs, f.t);

    ctl::ControlOutput out;
    std::optional<double> distance_cm;
    ctl::ObstacleDecision obstacle;
    if (fault && mode == ControlMode::automatic) {
      if (safety_reason != fault) devices.safe_stop(*fault);
      safety_reason = fault;
      controller->reset();
    } else if (mode == ControlMode::automatic) {
      safety_reason.reset();
      out = decide(f, state, choice, person, pan, tilt, distance_cm, obstacle);
      devices.ptz_drive(out.pan_dps, out.tilt_dps);
      devices.set_wheels(out.left, out.right);
    } else {
      out = commanded();  // manual or stopped: report what the head and wheels were told last
    }
    last = message(state, target, person, distance_cm, out, obstacle, pan, tilt);
    if (mode == ControlMode::automatic && !safety_reason && !person) {
      if (person_in_doubt)
        last["reason"] = "holding: the master's laser person is in doubt";
      else if (choice.held)
        last["reason"] = "holding: master track " + std::to_string(choice.held->id) +
                         (choice.held->state == core::TrackState::occluded ? " occluded" : " identity not re-confirmed");
    }
    publish();
  }

  // The laser person to follow on this frame. A designated one outranks every face (c loses its
  // face target): followed while the laser tracks it, whatever identity it carries. Otherwise
  // the master's person, only with no face track to follow, no designated track, and no doubt
  // about the master's face (a face held for anything but being predicted only — a crossing, a
  // jump — holds the robot).
  std::optional<LaserPerson> person_target(TargetChoice& c) {
    person_in_doubt = false;
    if (designated_person) {
      c.target.reset(), c.held.reset();
      return designated_laser_person();
    }
    if (!params.follow_person || c.target || designated) return std::nullopt;
    if (c.held && c.held->state != core::TrackState::occluded) return std::nullopt;
    const auto seen = devices.people_seen(fresh_persons());
    if (!seen) return std::nullopt;
    const MasterPerson m = master_person(*seen);
    person_in_doubt = m.choice == PersonChoice::in_doubt;
    return m.choice == PersonChoice::follow ? m.person : std::nullopt;
  }

  std::optional<LaserPersons> fresh_persons() const {
    if (persons && clock() - persons->received <= params.laser_stale) return persons->people;
    return std::nullopt;
  }

  // The designated person in the latest scan. Without a fresh scan the robot holds; a fresh scan
  // without it ends the designation (its laser track ended) and the master is followed again.
  std::optional<LaserPerson> designated_laser_person() {
    const auto seen = devices.people_seen(fresh_persons());
    if (!seen) return std::nullopt;
    for (const auto& p : *seen)
      if (p.id == *designated_person) return p;
    {
      std::lock_guard lock(request_mu);  // a designation requested since is not this one's to end
      if (person_designation == designated_person) person_designation.reset();
    }
    designated_person.reset();
    return std::nullopt;
  }

  ctl::ControlOutput commanded() {
    ctl::ControlOutput out;
    const DriveCommands c = devices.commanded();
    out.pan_dps = c.pan_dps, out.tilt_dps = c.tilt_dps, out.left = c.left, out.right = c.right;
    out.ptz = ctl::ptz_command_of(out.pan_dps, out.tilt_dps);
    out.wheels = ctl::wheel_command_of_sides(out.left, out.right);
    return out;
  }

  ctl::ControlOutput decide(const core::FrameResult& f, ctl::FollowState state, const TargetChoice& choice,
                            const std::optional<LaserPerson>& person, double pan, double tilt,
                            std::optional<double>& distance_cm, ctl::ObstacleDecision& obstacle) {
    const auto& target = choice.target;
    ctl::ControlInput in{.t = f.t, .target = std::nullopt, .pan_deg = pan, .tilt_deg = tilt};
    std::optional<double> bearing;
    double cx = 0.0, cy = 0.0;
    if (target) {
      cx = target->box.x + target->box.width / 2.0, cy = target->box.y + target->box.height / 2.0;
      bearing = core::people::camera_bearing_deg(cx, f.width, params.controller.hfov_deg, pan);
    } else if (person) {
      bearing = person->bearing_deg;
    }
    if (bearing) {
      last_bearing = *bearing;
      // The nearest echo at the bearing, as for a face; a person between the scan's echoes keeps
      // the tracked range.
      if (const auto d = devices.aim_laser(bearing)) distance_cm = *d * 100.0;
      else if (person) distance_cm = person->range_m * 100.0;
      const bool stale = devices.laser_stale(params.laser_stale);
      const auto d = stale ? std::nullopt : distance_cm;
      in.target = target ? ctl::TargetView{cx, cy, f.width, f.height, d}
                         : view_of_bearing(*bearing, pan, f.width, f.height, params.controller.hfov_deg, d);
      if (stale) safety_reason = "stale laser data";
    } else {
      devices.aim_laser(std::nullopt);
    }
    ctl::ControlOutput out = controller->step(in);
    if (state == ctl::FollowState::searching || state == ctl::FollowState::lost) {
      // Lost: the head looks where the target was last seen (it mostly walked out of detection
      // range there, or behind someone); searching: a slow sweep. The body holds position.
      if (state == ctl::FollowState::lost) {
        const double error = -last_bearing - pan;
        out.pan_dps = std::abs(error) < 1.0 ? 0.0 : std::clamp(2.0 * error, -params.search_pan_dps, params.search_pan_dps);
        sweep_dir = last_bearing > 0 ? -1.0 : 1.0;  // the sweep that follows starts on that side
      } else {
        if (pan > params.search_pan_limit_deg) sweep_dir = -1.0;
        else if (pan < -params.search_pan_limit_deg) sweep_dir = 1.0;
        const bool at_limit = std::abs(pan) >= params.search_pan_limit_deg && (pan > 0) == (sweep_dir > 0);
        out.pan_dps = at_limit ? 0.0 : sweep_dir * params.search_pan_dps;
      }
      // Looking for faces, not at the floor: the tilt goes to where standing people's faces are.
      const double tilt_error = params.search_tilt_deg - tilt;
      out.tilt_dps =
          std::abs(tilt_error) < 1.0 ? 0.0 : std::clamp(2.0 * tilt_error, -params.search_pan_dps, params.search_pan_dps);
      out.ptz = out.pan_dps > 0 ? ctl::PtzCommand::right : out.pan_dps < 0 ? ctl::PtzCommand::left : ctl::PtzCommand::none;
    } else if (state == ctl::FollowState::acquiring && choice.candidate) {
      // The face whose identity is being voted comes into the head's dead band (head only, the
      // body holds): at the image edge the detector's box cuts the face, and half a face is never
      // recognised. Within the band the head stays still: every move it need not make is one
      // that may have to be reversed.
      const auto& c = choice.candidate->box;
      const double band = params.controller.dead_band_exit_deg;
      const auto aim = [&](double error_deg) {
        return std::abs(error_deg) <= band ? 0.0
                                           : std::clamp(3.0 * error_deg, -params.acquire_pan_dps, params.acquire_pan_dps);
      };
      out.pan_dps = aim(ctl::pixel_to_angle_deg(c.x + c.width / 2.0, f.width, params.controller.hfov_deg));
      out.tilt_dps = aim(-ctl::pixel_to_angle_deg(c.y + c.height / 2.0, f.height, params.controller.vfov_deg));
      out.ptz = ctl::ptz_command_of(out.pan_dps, out.tilt_dps);
    }
    if (const auto avoid = obstacles_ahead(bearing, person)) {
      obstacle = *avoid;
      const double speed = (out.left + out.right) / 2.0, diff = (out.right - out.left) / 2.0;
      if (speed > 0.0 && (obstacle.speed_scale < 1.0 || obstacle.steer_dps != 0.0 || obstacle.no_turn_left ||
                          obstacle.no_turn_right)) {
        const auto steer = ctl::mix_wheels(0.0, obstacle.steer_dps, params.controller);
        const double s = speed * obstacle.speed_scale, d = ctl::turn_allowed(diff + (steer.right - steer.left) / 2.0, obstacle);
        out.left = std::clamp(s - d, -1.0, 1.0), out.right = std::clamp(s + d, -1.0, 1.0);
      } else if (speed < 0.0 && obstacle.reverse_scale < 1.0) {
        const double s = speed * obstacle.reverse_scale;
        out.left = std::clamp(s - diff, -1.0, 1.0), out.right = std::clamp(s + diff, -1.0, 1.0);
      }
    }
    return out;
  }

  // The sonar's and the laser's obstacle decisions, the more cautious of the two; nullopt with
  // neither sensor. `bearing`: the target's; `person`: the laser person followed, if any.
  std::optional<ctl::ObstacleDecision> obstacles_ahead(std::optional<double> bearing, const std::optional<LaserPerson>& person) {
    std::optional<ctl::ObstacleDecision> d;
    if (const auto sonar = devices.sonar_nearest()) d = ctl::assess_obstacles(*sonar, bearing, params.obstacles);
    auto [followed, others] = laser_people(bearing, person);
    if (const auto view = devices.laser_obstacles(followed, others, params.laser_obstacles)) {
      const double max_age_s = std::chrono::duration<double>(params.laser_stale).count();
      const auto laser = ctl::assess_laser_obstacles(*view, max_age_s, params.obstacles);
      d = d ? ctl::most_cautious(*d, laser) : laser;
    }
    return d;
  }

  // From the latest fresh scan: the followed person's track (the laser person followed, else the
  // person at the target's bearing) and everybody else's.
  std::pair<std::optional<ctl::PolarPoint>, std::vector<ctl::PolarPoint>> laser_people(
      std::optional<double> bearing, const std::optional<LaserPerson>& person) const {
    std::optional<ctl::PolarPoint> followed;
    std::vector<ctl::PolarPoint> others;
    if (person) followed = ctl::PolarPoint{person->bearing_deg, person->range_m};
    if (const auto seen = fresh_persons())
      for (const auto& p : *seen)
        if (!person || p.id != person->id) others.push_back({p.bearing_deg, p.range_m});
    if (!followed && bearing)
      if (const auto i = ctl::person_at_bearing(others, *bearing, params.laser_obstacles)) {
        followed = others[*i];
        others.erase(others.begin() + static_cast<std::ptrdiff_t>(*i));
      }
    return {followed, std::move(others)};
  }

  json message(ctl::FollowState state, const std::optional<core::Track>& target, const std::optional<LaserPerson>& person,
               std::optional<double> distance_cm,
               const ctl::ControlOutput& out, const ctl::ObstacleDecision& obstacle, double pan, double tilt) const {
    json j{{"type", "control"},
           {"state", ctl::to_string(state)},
           {"reason", safety_reason ? *safety_reason : states.reason()},
           {"mode", to_string(mode)},
           {"target_track", target ? json(target->id) : json(nullptr)},
           {"distance_cm", distance_cm ? json(*distance_cm) : json(nullptr)},
           {"ptz", {{"command", ctl::to_string(out.ptz)}, {"pan_speed", out.pan_dps}, {"tilt_speed", out.tilt_dps},
                    {"pan_deg", pan}, {"tilt_deg", tilt}}},
           {"wheels", {{"command", ctl::to_string(out.wheels)}, {"left", out.left}, {"right", out.right}}},
           {"obstacle", obstacle.sector ? json{{"sector", *obstacle.sector}, {"range_cm", *obstacle.range_m * 100.0}}
                                        : json(nullptr)}};
    // Only while a laser person is followed: messages of face following stay as they were.
    if (person) j["target_person"] = {{"id", person->id}, {"bearing_deg", person->bearing_deg}, {"range_m", person->range_m}};
    return j;
  }

  // --- watchdog ----------------------------------------------------------------------------

  void arm_watchdog() {
    timer.expires_after(params.watchdog_period);
    timer.async_wait([self = shared_from_this()](boost::system::error_code ec) {  // on the strand: the timer's executor
      if (ec || self->shut_down) return;
      self->watchdog_tick();
      self->arm_watchdog();
    });
  }

  void watchdog_tick() {
    const auto now = clock();
    if (mode == ControlMode::automatic && last_frame && !stalled && now - *last_frame > params.stall_timeout) stall();
    if (manual_wheels) {
      if (now >= manual_wheels->until) {
        manual_wheels.reset();
        devices.set_wheels(0.0, 0.0);
      } else {
        devices.set_wheels(manual_wheels->left, manual_wheels->right);  // keeps the motor watchdog fed
      }
    }
  }

  void stall() {
    stalled = true;
    safety_reason = std::string(kPerceptionStall);
    controller->reset();
    devices.safe_stop(*safety_reason);
    last["reason"] = *safety_reason;
    publish();
  }

  void stop_all(const std::string& why) {
    manual_wheels.reset();
    controller->reset();
    devices.safe_stop(why);
  }

  void shutdown() {
    shut_down = true;
    timer.cancel();
    stop_all("control loop shutdown");
  }
};

ControlLoop::ControlLoop(net::any_io_executor executor, hw::Devices& devices, ControlParams params, ControlClock clock)
    : ControlLoop(std::move(executor), control_devices(devices, clock), std::move(params), clock) {}  // a copy: argument order is unspecified

ControlLoop::ControlLoop(net::any_io_executor executor, std::shared_ptr<ControlDevices> devices, ControlParams params,
                         ControlClock clock)
    : impl_(std::make_shared<Impl>(std::move(executor), std::move(devices), std::move(params), std::move(clock))) {
  impl_->post([i = impl_.get()] { i->arm_watchdog(); });
}

ControlLoop::~ControlLoop() {
  Impl& i = *impl_;
  if (i.strand.running_in_this_thread()) {
    i.shutdown();
    return;
  }
  std::promise<void> done;
  net::post(i.strand, [&i, &done] {
    i.shutdown();
    done.set_value();
  });
  done.get_future().wait();
}

json ControlLoop::decide(core::FrameResult frame) {
  std::promise<void> decided;
  impl_->post([i = impl_.get(), f = std::move(frame), &decided] {
    i->frame(f);
    decided.set_value();
  });
  decided.get_future().wait();
  return snapshot();
}

void ControlLoop::perception_stalled() {
  impl_->post([i = impl_.get()] { i->stall(); });
}

json ControlLoop::snapshot() const {
  json j = impl_->published.load()->message;
  if (j.empty()) j = {{"type", "control"}, {"state", "idle"}, {"reason", "no frame yet"}};
  j["type"] = "control";  // also after an e-stop before any frame, which leaves only state and reason
  j["mode"] = to_string(impl_->requested_mode.load());
  return j;
}

std::optional<double> ControlLoop::velocity_bound_mps() const {
  const auto interval = impl_->published.load()->frame_interval;
  if (!interval) return std::nullopt;
  return ctl::velocity_bound_mps(impl_->params.controller.target_distance_cm / 100.0, *interval, impl_->params.velocity);
}

ControlMode ControlLoop::mode() const { return impl_->requested_mode.load(); }

std::uint64_t ControlLoop::e_stops() const { return impl_->e_stops.load(); }

void ControlLoop::e_stop(const std::string& why) {
  std::lock_guard lock(impl_->request_mu);
  ++impl_->e_stops;
  impl_->requested_mode = ControlMode::stopped;
  impl_->post([i = impl_.get(), why] {
    i->mode = ControlMode::stopped;
    i->e_stop_reason = why;
    i->stop_all(why);
    i->last["state"] = "idle";
    i->last["reason"] = why;
    i->publish();
  });
}

ControlResult ControlLoop::set_mode(std::string_view name) {
  const auto m = control_mode_from_string(name);
  if (!m) return ControlError{422, "bad_mode", "mode must be auto, manual or stopped", "mode"};
  std::lock_guard lock(impl_->request_mu);
  impl_->requested_mode = *m;
  impl_->post([i = impl_.get(), m = *m] {
    if (m != i->mode) {
      i->stop_all(std::string("mode ") + to_string(m));
      i->e_stop_reason.reset();
    }
    i->mode = m;
    i->last_frame.reset();  // the stall watchdog re-arms on the next frame
  });
  return std::nullopt;
}

ControlResult ControlLoop::manual_ptz(const ManualPtz& c) {
  const auto& p = impl_->params;
  const bool speeds = c.pan_speed || c.tilt_speed, position = c.pan_deg || c.tilt_deg;
  if (speeds == position)
    return ControlError{400, "invalid_field", "give pan_speed/tilt_speed or pan_deg/tilt_deg", speeds ? "pan_deg" : "pan_speed"};
  if (c.pan_speed && std::abs(*c.pan_speed) > p.manual_max_pan_dps)
    return ControlError{422, "out_of_range", "pan_speed beyond the head's speed", "pan_speed"};
  if (c.tilt_speed && std::abs(*c.tilt_speed) > p.manual_max_tilt_dps)
    return ControlError{422, "out_of_range", "tilt_speed beyond the head's speed", "tilt_speed"};
  if (c.pan_deg && std::abs(*c.pan_deg) > 100.0)
    return ControlError{422, "out_of_range", "pan_deg must be within ±100", "pan_deg"};
  if (c.tilt_deg && std::abs(*c.tilt_deg) > 25.0)
    return ControlError{422, "out_of_range", "tilt_deg must be within ±25", "tilt_deg"};
  std::lock_guard lock(impl_->request_mu);
  if (impl_->requested_mode != ControlMode::manual)
    return ControlError{409, "wrong_mode", "manual control needs mode manual", "mode"};
  impl_->post([i = impl_.get(), c] {
    if (i->mode != ControlMode::manual) return;  // the strand's own rule; the order of posts keeps it manual here
    if (c.pan_speed || c.tilt_speed) {
      i->devices.ptz_drive(c.pan_speed.value_or(0.0), c.tilt_speed.value_or(0.0));
    } else {
      const auto ptz = i->devices.ptz_position();
      i->devices.ptz_move_to(c.pan_deg.value_or(ptz.pan_deg.value_or(0.0)), c.tilt_deg.value_or(ptz.tilt_deg.value_or(0.0)));
    }
  });
  return std::nullopt;
}

ControlResult ControlLoop::manual_wheels(double left, double right, std::chrono::milliseconds duration) {
  if (!(std::abs(left) <= 1.0)) return ControlError{422, "out_of_range", "left must be within [-1, 1]", "left"};
  if (!(std::abs(right) <= 1.0)) return ControlError{422, "out_of_range", "right must be within [-1, 1]", "right"};
  if (duration.count() <= 0 || duration > impl_->params.max_manual_duration)
    return ControlError{422, "out_of_range",
                        "duration_ms must be in (0, " + std::to_string(impl_->params.max_manual_duration.count()) + "]",
                        "duration_ms"};
  std::lock_guard lock(impl_->request_mu);
  if (impl_->requested_mode != ControlMode::manual)
    return ControlError{409, "wrong_mode", "manual control needs mode manual", "mode"};
  impl_->post([i = impl_.get(), left, right, duration] {
    if (i->mode != ControlMode::manual) return;
    i->manual_wheels = Impl::Manual{left, right, i->clock() + duration};
    i->devices.set_wheels(left, right);
  });
  return std::nullopt;
}

void ControlLoop::set_target_track(std::optional<int> track_id) {
  std::lock_guard lock(impl_->request_mu);
  impl_->person_designation.reset();
  impl_->post([i = impl_.get(), track_id] {
    i->designated = track_id;
    i->designated_person.reset();
  });
}

void ControlLoop::set_target_person(std::optional<int> laser_person_id) {
  std::lock_guard lock(impl_->request_mu);
  impl_->person_designation = laser_person_id;
  impl_->post([i = impl_.get(), laser_person_id] {
    i->designated_person = laser_person_id;
    i->designated.reset();
  });
}

std::optional<int> ControlLoop::target_person() const {
  std::lock_guard lock(impl_->request_mu);
  return impl_->person_designation;
}

void ControlLoop::on_persons(LaserPersons persons) {
  impl_->post([i = impl_.get(), p = std::move(persons)]() mutable {
    i->persons = Impl::Persons{std::move(p), i->clock()};
  });
}

}  // namespace minder::server
