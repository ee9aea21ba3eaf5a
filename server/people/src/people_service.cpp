#include <minder/server/people/people_service.hpp>

#include <minder/api/broadcaster.hpp>
#include <minder/core/people/person_tracker.hpp>
#include <minder/hardware/devices.hpp>
#include <minder/server/control/control_config.hpp>
#include <minder/server/people/body_evidence.hpp>
#include <minder/server/people/identity_doubt.hpp>
#include <minder/server/people/laser_scan.hpp>
#include <minder/server/people/person_identities.hpp>
#include <minder/server/people/persons_message.hpp>

#include <boost/asio/post.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/strand.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <future>
#include <mutex>

namespace minder::server {

namespace net = boost::asio;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

PeopleSettings people_settings(PeopleParams people, const ControlParams& control) {
  return {std::move(people), control.controller.hfov_deg};
}

namespace {

// Faces older than this pair with nobody: the camera stopped, or perception stalled.
constexpr double kFaceStaleS = 0.5;
// The rate cap lets a message through this much early: scans arrive with jitter, and a scanner
// exactly at the cap would otherwise lose every other scan.
constexpr double kRateSlack = 0.8;
// Looking for every known body costs milliseconds per person: five times a second keeps an
// identity re-confirmed well within any hold while leaving the strand free for the scans.
constexpr double kBodyClaimPeriodS = 0.2;

std::optional<PersonIdentity> identity_of(const core::Identity& i) {
  if (!i.person_id) return std::nullopt;
  return PersonIdentity{*i.person_id, i.name.value_or(""), i.role, i.share};
}

}  // namespace

struct PeopleService::Impl {
  Impl(const net::any_io_executor& pool, PeopleSettings s, DevicesSource d, std::shared_ptr<api::Broadcaster> b)
      : strand(net::make_strand(pool)), timer(strand), settings(std::move(s)), devices(std::move(d)),
        broadcaster(std::move(b)), identities(settings.people.identity), body_on(settings.people.body_appearance) {}

  double now_s() const { return std::chrono::duration<double>(Clock::now() - epoch).count(); }

  // ---- strand -------------------------------------------------------------------------------

  void poll() {
    const auto d = devices();
    if (d.get() != devices_seen.lock().get()) {
      devices_seen = d;
      tracker = core::people::PersonTracker{};
      identities = PersonIdentities(settings.people.identity);
      doubt = IdentityDoubt(core::people::PersonTrackerParams{}.leg_gate_m);
      last_scan.reset();
      const auto link = d ? d->link_state("laser") : std::nullopt;
      laser = link ? link->driver : "";
      set_latest(no_persons_message(settings.people.enabled && link));
    }
    if (!d || !settings.people.enabled) return;
    if (auto scan = d->laser_scan(); scan && scan != last_scan) {
      last_scan = scan;
      track(*scan);
    }
  }

  void track(const hw::LaserScan& scan) {
    const auto begun = Clock::now();
    const auto planar = to_planar_scan(scan);
    tracker.update(planar);
    const auto people = tracker.people();
    const double t = now_s();
    std::vector<int> ids;
    for (const auto& p : people) ids.push_back(p.id);
    identities.retain(ids, t);
    if (t - faces_t > kFaceStaleS) identities.on_faces(positions(people), {}, t);
    doubt.on_scan(people, identities);
    ++scan_seq;
    json msg = persons_message(PersonsFrame{frame_seq, frame_t, scan_seq, planar.t_s, laser, &planar, &tracker.legs(), &people,
                                            &identities, &doubt, t});
    if (sink) sink(laser_persons(people));
    const double ms = std::chrono::duration<double, std::milli>(Clock::now() - begun).count();
    msg["tracker_ms"] = std::round(ms * 1000.0) / 1000.0;
    set_latest(msg);
    if (!last_published || t - *last_published >= kRateSlack / settings.people.max_rate_hz) {
      last_published = t;
      broadcaster->publish("persons", msg.dump(), frame_seq, frame_t);
    }
  }

  void faces(const std::vector<FaceSighting>& seen, double t, std::uint64_t seq, double frame_time) {
    faces_t = t;
    frame_seq = seq, frame_t = frame_time;
    identities.on_faces(positions(tracker.people()), seen, t);
  }

  // The frame's bodies (after faces() of the same frame): learning, then claims when due.
  void bodies(const std::vector<NamedFace>& named, const cv::Mat& image, const core::people::CameraView& camera, double t) {
    const auto binned = core::people::bin_colours(image, body.params().appearance);
    body.learn(binned, named);
    if (last_claims_t && t - *last_claims_t < kBodyClaimPeriodS) return;
    last_claims_t = t;
    identities.on_bodies(positions(tracker.people()), body.claims(binned, camera, named), t);
  }

  LaserPersons laser_persons(const std::vector<core::people::PersonTrack>& people) const {
    LaserPersons out;
    for (const auto& p : people) {
      LaserPerson lp{p.id, bearing_deg_of(p.position), p.position.norm(), std::nullopt, core::Role::stranger, doubt.in_doubt(p.id)};
      if (const auto* s = identities.find(p.id); s && s->identity) lp.person_id = s->identity->person_id, lp.role = s->identity->role;
      out.push_back(lp);
    }
    return out;
  }

  static std::vector<PersonAt> positions(const std::vector<core::people::PersonTrack>& people) {
    std::vector<PersonAt> out;
    for (const auto& p : people) out.push_back({p.id, p.position});
    return out;
  }

  void set_latest(json msg) {
    std::lock_guard lock(mu);
    latest = std::move(msg);
  }

  net::strand<net::any_io_executor> strand;
  net::steady_timer timer;               // strand
  std::atomic<bool> stopped{false};
  // strand only
  PeopleSettings settings;
  DevicesSource devices;
  std::shared_ptr<api::Broadcaster> broadcaster;
  std::weak_ptr<hw::Devices> devices_seen;
  std::shared_ptr<const hw::LaserScan> last_scan;
  std::string laser;
  core::people::PersonTracker tracker;
  PersonIdentities identities;
  BodyEvidence body;
  std::optional<double> last_claims_t;
  IdentityDoubt doubt{core::people::PersonTrackerParams{}.leg_gate_m};
  PersonsSink sink;
  double faces_t = -1e9;
  std::optional<double> last_published;
  std::uint64_t scan_seq = 0;
  std::uint64_t frame_seq = 0;  // of the latest frame on_frame gave
  double frame_t = 0.0;
  Clock::time_point epoch = Clock::now();
  // the camera's field of view and whether body appearance is on, read by on_frame on the
  // perception strand
  std::atomic<double> hfov_deg{settings.hfov_deg};
  std::atomic<double> face_width_m{settings.people.identity.face_width_m};
  std::atomic<bool> body_on;
  // A frame's body step waits on the strand: later frames skip theirs until it has run, so a
  // strand slower than the frames holds one image copy, not a growing queue of them.
  std::atomic<bool> body_pending{false};
  // under mu
  mutable std::mutex mu;
  json latest = no_persons_message(false);
};

std::shared_ptr<PeopleService> PeopleService::create(const net::any_io_executor& pool, PeopleSettings settings,
                                                     DevicesSource devices, std::shared_ptr<api::Broadcaster> broadcaster) {
  return std::shared_ptr<PeopleService>(
      new PeopleService(std::make_unique<Impl>(pool, std::move(settings), std::move(devices), std::move(broadcaster))));
}

PeopleService::PeopleService(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

PeopleService::~PeopleService() = default;

void PeopleService::start() {
  net::post(impl_->strand, [self = shared_from_this()] { self->schedule(); });
}

void PeopleService::stop() {
  impl_->stopped = true;
  net::post(impl_->strand, [self = shared_from_this()] { self->impl_->timer.cancel(); });
}

void PeopleService::set_persons_sink(PersonsSink sink) {
  net::post(impl_->strand, [self = shared_from_this(), sink = std::move(sink)]() mutable { self->impl_->sink = std::move(sink); });
}

void PeopleService::poll_now() {
  std::promise<void> done;
  net::post(impl_->strand, [self = shared_from_this(), &done] {
    if (!self->impl_->stopped) self->impl_->poll();
    done.set_value();
  });
  done.get_future().wait();
}

void PeopleService::schedule() {
  if (impl_->stopped) return;
  impl_->poll();
  impl_->timer.expires_after(impl_->settings.people.poll_period);
  impl_->timer.async_wait([self = shared_from_this()](boost::system::error_code ec) {
    if (!ec) self->schedule();
  });
}

void PeopleService::on_frame(const core::FrameResult& frame, const cv::Mat& image) {
  if (impl_->stopped) return;
  const auto d = impl_->devices();
  const auto ptz = d ? d->ptz() : std::nullopt;
  const double pan = ptz && ptz->pan_deg ? *ptz->pan_deg : 0.0;
  const double hfov = impl_->hfov_deg.load();
  const double face_width = impl_->face_width_m.load();
  std::vector<FaceSighting> seen;
  for (const auto& t : frame.tracks)
    if (t.state == core::TrackState::confirmed)
      seen.push_back({t.id, face_bearing_deg(t.box, frame.width, hfov, pan), identity_of(t.identity),
                      !t.identity.person_id && t.identity.role == core::Role::stranger ? t.identity.votes : 0,
                      face_range_m(t.box, frame.width, hfov, face_width)});
  std::vector<NamedFace> named;
  cv::Mat copy;  // the frame's buffer belongs to the frame path
  if (impl_->body_on.load() && !image.empty() && image.type() == CV_8UC3 && !impl_->body_pending.exchange(true)) {
    copy = image.clone();
    for (const auto& t : frame.tracks)
      if (t.state == core::TrackState::confirmed && t.identity.person_id) named.push_back({*t.identity.person_id, t.box});
  }
  const core::people::CameraView camera{frame.width, hfov, pan};
  net::post(impl_->strand, [self = shared_from_this(), seen = std::move(seen), named = std::move(named), copy, camera,
                            t = impl_->now_s(), seq = frame.seq, ft = frame.t] {
    if (self->impl_->stopped) return;
    self->impl_->faces(seen, t, seq, ft);
    if (!copy.empty()) {
      self->impl_->bodies(named, copy, camera, t);
      self->impl_->body_pending = false;
    }
  });
}

void PeopleService::configure(const PeopleSettings& settings) {
  impl_->hfov_deg = settings.hfov_deg;
  impl_->face_width_m = settings.people.identity.face_width_m;
  impl_->body_on = settings.people.body_appearance;
  net::post(impl_->strand, [self = shared_from_this(), settings] {
    auto& i = *self->impl_;
    const bool enabled_changed = settings.people.enabled != i.settings.people.enabled;
    i.settings = settings;
    i.identities.set_params(settings.people.identity);
    if (enabled_changed) i.devices_seen.reset();  // the next poll starts over (or reports "off")
  });
}

json PeopleService::snapshot() const {
  std::lock_guard lock(impl_->mu);
  return impl_->latest;
}

std::optional<std::optional<int>> PeopleService::face_track_of(int person_id) const {
  std::lock_guard lock(impl_->mu);
  for (const auto& p : impl_->latest["persons"])
    if (p["id"] == person_id) return p["face_track"].is_null() ? std::optional<int>() : std::optional<int>(p["face_track"].get<int>());
  return std::nullopt;
}

}  // namespace minder::server
