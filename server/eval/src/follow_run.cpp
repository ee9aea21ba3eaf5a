#include <minder/eval/follow_run.hpp>

#include <stdexcept>
#include <thread>

#include <boost/asio/executor_work_guard.hpp>
#include <boost/asio/io_context.hpp>

#include <minder/api/broadcaster.hpp>
#include <minder/hardware/devices.hpp>
#include <minder/server/config/config.hpp>
#include <minder/server/control/control_loop.hpp>
#include <minder/server/enrolment.hpp>
#include <minder/server/frame_path.hpp>
#include <minder/server/frame_processor.hpp>
#include <minder/server/people/people_service.hpp>
#include <minder/server/pipeline_factory.hpp>
#include <minder/server/scratch_directory.hpp>
#include <minder/server/sim/follow_metrics.hpp>
#include <minder/server/sim/sim_household.hpp>
#include <minder/server/sim/sim_rig.hpp>

namespace minder::server::sim {
namespace {

namespace net = boost::asio;
using nlohmann::json;

// The devices' I/O on a thread of its own, as in minderd.
struct IoThread {
  net::io_context ioc;
  net::executor_work_guard<net::io_context::executor_type> work{ioc.get_executor()};
  std::thread thread{[this] { ioc.run(); }};
  ~IoThread() {
    work.reset();
    ioc.stop();
    thread.join();
  }
};

Config run_config(const FollowRunParams& p) {
  json c = json::object();
  c.merge_patch(p.config_patch);
  c["sim"]["scenario"] = p.scenario;
  c["sim"]["seed"] = p.seed;
  c["control"]["method"] = p.control;
  return read_config(std::move(c));
}

bool all_connected(const hw::Devices& d) {
  for (const auto& s : d.link_states())
    if (s.status != hw::LinkStatus::connected) return false;
  return true;
}

}  // namespace

FollowRunResult run_follow(const FollowRunParams& params) {
  const Config c = run_config(params);
  const SimConfig& sc = c.sim;
  IoThread io;
  const ScratchDirectory dir("minder-follow");  // the household's gallery
  auto rig = SimRig::create(sc, io.ioc.get_executor());
  rig->set_lockstep(true);
  auto& devices = *rig->devices();
  for (int i = 0; i < 5000 && !all_connected(devices); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  if (!all_connected(devices)) throw std::runtime_error("follow: the simulated devices did not connect");

  PipelineServices services;
  FrameProcessor processor(build_pipeline(c, services));
  const EnrolmentParams ep = enrolment_params(c, services);
  Enrolment enrolment(dir.path() / "gallery.sqlite", services.models, ep);
  (void)enrol_household(rig->camera(), rig->robot().world(), sc.seed, enrolment, friends_enrolled_in(params.scenario));
  enrolment.wait_idle();
  if (!services.models->load()) throw std::runtime_error("follow: the household's recogniser did not train");

  const hw::SafetyStatus safety_before = devices.safety();
  FollowRunResult out;
  FollowMetrics metrics(sc.camera.camera);
  const auto source = rig->frame_source();
  const double dt = 1.0 / source->fps();
  const auto start = std::chrono::steady_clock::now();
  {
    ControlLoop loop(io.ioc.get_executor(), devices, c.control, [&rig] { return rig->now(); });
    // The laser people as minderd tracks them, polled in step with the frames (never start()ed).
    const auto people = PeopleService::create(io.ioc.get_executor(), people_settings(c.people, c.control),
                                              [&rig] { return rig->devices(); }, std::make_shared<api::Broadcaster>());
    people->set_persons_sink([&loop](LaserPersons persons) { loop.on_persons(std::move(persons)); });
    // The world and the head as the frame was rendered: the metrics score the frame against them.
    World w = rig->robot().world();
    HeadPose head = rig->robot().head();
    FunctionSink score([&](const ProcessedFrame& f) {
      const core::FrameResult& r = f.outcome.result;
      const json& decision = control_message(f.messages);
      metrics.observe(w, head, r, decision, dt);
      if (params.on_frame) {
        std::vector<std::optional<std::size_t>> who;
        for (const auto& t : r.tracks) who.push_back(metrics.person_in(w, head, t.box));
        params.on_frame(w, r, decision, who, people->snapshot()["persons"]);
      }
    });
    FramePath path(processor, {&score}, [&](const core::Frame& f, const FrameOutcome& o) {
      people->on_frame(o.result, f.image);
      people->poll_now();  // its people reach the loop's strand before this frame's decision
      return loop.decide(o.result);  // in step: the decision is made before the world moves on
    });
    while (rig->robot().world().time() + dt / 2 < params.duration_s) {
      auto frame = source->next();  // steps, settles (sensors at the world's time), renders
      if (!frame) break;
      w = rig->robot().world();
      head = rig->robot().head();
      (void)path.run(*frame);
      rig->settle();  // the commands reach the simulators before the next step
    }
    people->stop();
    out.summary = json{{"scenario", params.scenario}, {"seed", params.seed}, {"duration_s", rig->robot().world().time()},
                       {"control", params.control}};
    const hw::SafetyStatus safety = devices.safety();
    // Every stop goes through Devices::safe_stop (the loop's e-stops too), so the devices count them all.
    const auto m = metrics.summary(rig->robot().world().collisions(), safety.safe_stops - safety_before.safe_stops);
    out.summary.update(m);
    // What stopped the robot: every safe stop of the run by its reason (an e-stop is one too).
    json reasons = json::object();
    for (const auto& [why, n] : safety.stops_by_reason) {
      const auto before = safety_before.stops_by_reason.find(why);
      const std::uint64_t during = n - (before == safety_before.stops_by_reason.end() ? 0 : before->second);
      if (during > 0) reasons[why] = during;
    }
    out.summary["e_stop_reasons"] = reasons;
  }
  out.unsettled = rig->unsettled();
  out.real_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out.world = rig->robot().world();
  return out;
}

}  // namespace minder::server::sim
