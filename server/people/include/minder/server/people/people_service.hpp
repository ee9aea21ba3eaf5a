// PeopleService — laser people tracking as minderd runs it. On its own strand (of the pool
// executor it is given; never an I/O thread, never the perception strand) it looks every
// `poll_period` for a new scan of the current device set's laser (SCIP 2.0, LMS200 or the
// simulated rig's, through their drivers), runs core's PersonTracker on it in the robot's frame
// (no odometry: the laser frame is the fixed frame), pairs the people with the faces of the
// latest frame (PersonIdentities) and publishes the `persons` stream message, at most
// `max_rate_hz` times a second. on_frame() gives it each processed frame: the faces' bearings are
// taken there (box centre, the camera's horizontal field of view, the PTZ pan read at that
// moment) and posted, so the perception strand never waits for the tracker. With
// `people.body_appearance` on, the frame's image goes along: on the strand the torsos under the
// named faces are learned and, at most five times a second, the known bodies are looked for and
// their claims given to PersonIdentities::on_bodies (body_evidence.hpp).
//
// After each tracked scan the persons sink (set_persons_sink) gets the confirmed people with
// their identities, and whether each identity is in doubt (IdentityDoubt), on the strand: the
// control loop posts them to its own.
//
// A new device set (devices restarted) starts a new tracker. With `people.enabled` false or no
// laser configured nothing is tracked and the snapshot says so.
//
// Thread-safety: every public member may be called from any thread. stop() ends the polling; the
// work posted before it is dropped. create() returns the only kind of instance (handlers hold it).
#pragma once

#include <minder/core/types.hpp>
#include <minder/server/control/control_loop.hpp>
#include <minder/server/control/person_target.hpp>
#include <minder/server/people/people_config.hpp>

#include <boost/asio/any_io_executor.hpp>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>

namespace minder::api {
class Broadcaster;
}
namespace minder::hw {
class Devices;
}

namespace minder::server {

struct PeopleSettings {
  PeopleParams people;
  double hfov_deg = 60.0;  // the camera's horizontal field of view (control.hfov_deg)
};

// The `people` section with the camera's field of view from the control section.
[[nodiscard]] PeopleSettings people_settings(PeopleParams people, const ControlParams& control);

class PeopleService : public std::enable_shared_from_this<PeopleService> {
 public:
  using DevicesSource = std::function<std::shared_ptr<hw::Devices>()>;  // the current set, or null

  [[nodiscard]] static std::shared_ptr<PeopleService> create(const boost::asio::any_io_executor& pool,
                                                             PeopleSettings settings, DevicesSource devices,
                                                             std::shared_ptr<api::Broadcaster> broadcaster);
  ~PeopleService();
  PeopleService(const PeopleService&) = delete;
  PeopleService& operator=(const PeopleService&) = delete;

  using PersonsSink = std::function<void(LaserPersons)>;

  void start();
  void stop();
  // Where each tracked scan's people go (empty: nowhere). Takes effect on the strand.
  void set_persons_sink(PersonsSink sink);
  // Looks for a new scan now and waits until it is tracked and handed to the sink: for a lockstep
  // driver (an evaluation) that does not start() the polling. Not from the strand.
  void poll_now();
  // A processed frame (from the perception strand): its faces' bearings, posted, and a copy of
  // `image` (the frame's BGR image) when body appearance is on. Returns at once.
  void on_frame(const core::FrameResult& frame, const cv::Mat& image = {});
  void configure(const PeopleSettings& settings);

  // The latest `persons` message (GET /api/v1/persons).
  [[nodiscard]] nlohmann::json snapshot() const;
  // Whether the latest message lists the person, and the face track paired with it then.
  [[nodiscard]] std::optional<std::optional<int>> face_track_of(int person_id) const;

 private:
  struct Impl;
  explicit PeopleService(std::unique_ptr<Impl> impl);
  void schedule();  // strand: one poll, then the next one after poll_period
  std::unique_ptr<Impl> impl_;
};

}  // namespace minder::server
