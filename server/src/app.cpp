#include <minder/server/app.hpp>

#include "frame_sources.hpp"
#include "identities.hpp"
#include "latest_frame.hpp"
#include "robot.hpp"
#include "status_document.hpp"
#include "routes/routes.hpp"

#include <minder/api/http_server.hpp>
#include <minder/api/static_files.hpp>
#include <minder/core/pipeline.hpp>
#include <minder/server/audit_log.hpp>
#include <minder/server/config_error.hpp>
#include <minder/server/control/control_routes.hpp>
#include <minder/server/config/config.hpp>
#include <minder/server/config_reapply.hpp>
#include <minder/server/track_corrections.hpp>
#include <minder/server/event_log.hpp>
#include <minder/server/frame_encoder.hpp>
#include <minder/server/frame_messages.hpp>
#include <minder/server/frame_path.hpp>
#include <minder/server/frame_processor.hpp>
#include <minder/server/frame_sink.hpp>
#include <minder/server/periodic_topics.hpp>
#include <minder/server/log.hpp>
#include <minder/server/metrics.hpp>
#include <minder/server/mqtt_link.hpp>
#include <minder/server/openapi.hpp>
#include <minder/server/perception_loop.hpp>
#include <minder/server/perception_stats.hpp>
#include <minder/server/people/people_service.hpp>
#include <minder/server/people/persons_routes.hpp>
#include <minder/server/pipeline_factory.hpp>
#include <minder/server/sim/sim_rig.hpp>
#include <minder/server/stream_messages.hpp>

#include <boost/asio/executor_work_guard.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/strand.hpp>
#include <boost/asio/thread_pool.hpp>

#include <cstdlib>
#include <future>
#include <thread>

namespace minder::server {

namespace net = boost::asio;
using nlohmann::json;

std::filesystem::path default_data_dir() {
  if (const char* x = std::getenv("XDG_DATA_HOME"); x && *x) return std::filesystem::path(x) / "minder";
  if (const char* h = std::getenv("HOME"); h && *h) return std::filesystem::path(h) / ".local/share/minder";
  return "minder-data";
}

struct App::Impl {
  explicit Impl(AppOptions o)
      : options(std::move(o)),
        config(options.file_config, options.cli_config, options.data_dir / "config.json"),
        pool(2),
        control(net::make_strand(pool.get_executor())),
        router(std::make_shared<api::Router>()),
        broadcaster(std::make_shared<api::Broadcaster>()),
        audit(options.data_dir / "audit.jsonl"),
        started(std::chrono::steady_clock::now()) {
    const auto typed = config.typed();
    const Config& c = *typed;
    network = !api::is_loopback(c.api.listen.address());
    if (options.record) {
      RecordOptions record = *options.record;
      record.on_full = [this] { report_finished(); };
      recorder = std::make_unique<SessionRecorder>(std::move(record), c.document);
    }
    robot = std::make_unique<Robot>(Robot::Options{ioc.get_executor(), recorder.get(), options.replay, options.replay_pacing});
    set_log_level(c.log_level);
    router->set_access(access_rules(c.api, network));
    identities = std::make_unique<Identities>(c, services, options.data_dir, options.replay.get());
    processor = std::make_unique<FrameProcessor>(build_pipeline(c, services), &corrections, identities->observers(),
                                                 identities->model_feed(services));
    std::vector<FrameSink*> sinks{&stats_sink, &latest, &broadcast_sink};
    if (recorder) sinks.push_back(recorder.get());
    sinks.push_back(&encoder_sink);
    frame_path = std::make_unique<FramePath>(
        *processor, std::move(sinks), [this](const core::Frame& f, const FrameOutcome& out) { return decide(f, out); },
        [this](std::vector<StreamMessage>& messages) { events.append_events(messages); });
    loop = std::make_unique<PerceptionLoop>(pool.get_executor(), [this](CapturedFrame& f) { process(f); });
    add_system_routes(*router, AppServices{config, control, [this] { return health(); }, [this] { return status(); },
                                           [this] { return latest.tracks(); }, [this] { return latest.attention(); },
                                           [this](std::uint64_t since) { return events.since(since); },
                                           [this](std::uint64_t since) { return audit.since(since); }});
    add_object_routes(*router, services.objects);
    add_device_routes(*router, [this] { return robot->devices(); });
    add_meta_routes(*router, [this] { return metrics.render(metrics_state()); });
    add_control_routes(*router, [this] { return robot->control_loop(); });
    people = PeopleService::create(pool.get_executor(), people_settings(typed->people, typed->control), [this] { return robot->devices(); }, broadcaster);
    people->set_persons_sink([this](LaserPersons persons) {
      if (auto loop = robot->control_loop()) loop->on_persons(std::move(persons));
    });
    add_persons_routes(*router, people);
    add_people_routes(*router, PeopleServices{identities->enrolment(), identities->sampler(), identities->work(), identities->reads(),
                                              [this](int id) { return latest.track_alive(id); },
                                              [this](int id, std::optional<core::recognize::Person> p) { corrections.correct(id, std::move(p)); },
                                              [this] { return corrections.followed(); },
                                              [this](std::optional<int> t) { set_follow_track(t); },
                                              [this](int person) { return people->face_track_of(person); },
                                              [this](int person) { follow_laser_person(person); },
                                              [this] { return robot->target_person(); }});
    add_stranger_routes(*router, StrangerServices{identities->enrolment(), identities->strangers(), identities->work(),
                                                  identities->reads()});
    accept_documented_bodies(*router);
    router->set_fallback(api::static_files(find_web_root(c.api.web_root)));
    server = std::make_unique<api::HttpServer>(
        ioc, c.api.listen, router, broadcaster, policy_from(c.api, c.stream), [this] { return hello().dump(); },
        api::ServerObservers{[this](const api::AnsweredRequest& r) {
                               metrics.on_request(r.route, r.status);
                               audit.record(r);
                             },
                             [this](double capture_ms, double publish_ms) { metrics.on_delivered(capture_ms, publish_ms); }});
    frames.set_quality(c.stream.jpeg_quality, c.stream.max_frame_width);
    mqtt = std::make_unique<MqttLink>(MqttServices{[this] { return robot->control_loop(); }, [this](int id) { return latest.track_alive(id); },
                                                   [this](std::optional<int> t) { set_follow_track(t); },
                                                   &identities->enrolment().gallery()});
    broadcaster->add_tap([this](const api::StreamMessage& m) { mqtt->on_stream(m); });
    config.on_change([this, appliers = config_appliers()](const ConfigChange& change) { reapply(change, appliers); });
  }

  // A recording is full or a replay ran out of frames: on_finished, once.
  void report_finished() {
    if (!finished.exchange(true) && options.on_finished) options.on_finished();
  }

  // ---- perception strand ------------------------------------------------------------------

  // The frame path (FramePath): FrameProcessor, the laser people and the control loop's
  // decision, the frame's stream messages with the events numbered by the event log, then every
  // sink — the statistics, the REST snapshots, the broadcaster, the recorder, the frame encoder.
  void process(CapturedFrame& cf) {
    frame_captured = cf.captured;
    identities->advance_to(cf.frame.seq);
    const FrameOutcome outcome = frame_path->run(cf.frame);
    publish_devices_and_status(outcome.result);
    stats.on_published(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - cf.captured).count());
  }

  // The frame path's control step: the laser people see the face tracks, then the control loop decides.
  json decide(const core::Frame& f, const FrameOutcome& outcome) {
    people->on_frame(outcome.result, f.image);
    return robot->decide(outcome.result);
  }

  void broadcast(const ProcessedFrame& f) {
    const core::FrameResult& r = f.outcome.result;
    for (const auto& m : f.messages) broadcaster->publish(m.topic, m.body.dump(), r.seq, r.t, frame_captured);
  }

  // ---- following ---------------------------------------------------------------------------

  void set_follow_track(std::optional<int> t) {
    corrections.follow(t);
    robot->set_target_track(t);
  }

  void follow_laser_person(int laser_person_id) {
    corrections.follow(std::nullopt);
    robot->set_target_person(laser_person_id);
  }

  // The `devices` and `status` topics, when PeriodicTopics says so. status() only reads snapshots
  // and counters, so once a second on the perception strand costs nothing measurable.
  void publish_devices_and_status(const core::FrameResult& r) {
    const auto links = robot->link_states();
    const auto due = periodic_topics.on_frame(r.t, links);
    if (due.devices) {
      json states = json::array();
      for (const auto& s : links) states.push_back(to_json(s));
      broadcaster->publish("devices", json{{"type", "devices"}, {"seq", r.seq}, {"t", r.t}, {"devices", states}}.dump(), r.seq,
                           r.t, frame_captured);
    }
    if (!due.status) return;
    json st = status();
    st.update(json{{"type", "status"}, {"seq", r.seq}, {"t", r.t}});
    broadcaster->publish("status", st.dump(), r.seq, r.t, frame_captured);
  }

  // ---- config -----------------------------------------------------------------------------

  // Each part re-applies the sections it reads (config_reapply.hpp); what must not run on the
  // caller's thread is posted.
  ConfigAppliers config_appliers() {
    ConfigAppliers a;
    a.log_level = [](const auto& c) { set_log_level(c->log_level); };
    a.access = [this](const auto& c) { router->set_access(access_rules(c->api, network)); };
    a.policy = [this](const auto& c) { server->set_policy(policy_from(c->api, c->stream)); };
    a.frames = [this](const auto& c) { frames.set_quality(c->stream.jpeg_quality, c->stream.max_frame_width); };
    a.devices = [this](const auto& c) { on_control_strand("devices", [this, c] { robot->start(*c); }); };
    a.control = [this](const auto& c) { on_control_strand("control", [this, c] { robot->restart_control(*c); }); };
    a.people = [this](const auto& c) {
      try {
        people->configure(people_settings(c->people, c->control));
      } catch (const std::exception& e) {
        MINDER_LOG(error, "people") << "kept the previous settings: " << e.what();
      }
    };
    a.source = [this](const auto& c) { net::post(control, [this, c] { sources.start_capture(c->source, sim_rig); }); };
    a.scene = [this](const auto& c) { net::post(control, [this, c] { sources.start_scene(c->attention); }); };
    a.strangers = [this](const auto& c) {
      try {
        identities->strangers().set_params(c->recognition.strangers);
      } catch (const std::exception& e) {
        MINDER_LOG(error, "strangers") << "kept the previous settings: " << e.what();
      }
    };
    a.mqtt = [this](const auto& c) { on_control_strand("mqtt", [this, c] { mqtt->configure(c->mqtt); }); };
    a.pipeline = [this](const auto& c) {
      net::post(loop->strand(), [this, c] {
        try {
          processor->set_pipeline(build_pipeline(*c, services));
        } catch (const std::exception& e) {
          MINDER_LOG(error, "pipeline") << "kept the previous pipeline: " << e.what();
        }
      });
    };
    return a;
  }

  // Runs `apply` on the control strand; what it throws is logged under `component`.
  void on_control_strand(const char* component, std::function<void()> apply) {
    net::post(control, [component, apply = std::move(apply)] {
      try {
        apply();
      } catch (const std::exception& e) {
        MINDER_LOG(error, component) << e.what();
      }
    });
  }

  // ---- snapshots for the routes -----------------------------------------------------------

  double uptime_s() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  }

  json health() const { return {{"status", "ok"}, {"version", MINDER_VERSION}, {"uptime_s", uptime_s()}}; }

  json hello() const {
    return {{"type", "hello"},
            {"seq", 0},
            {"t", 0.0},
            {"version", MINDER_VERSION},
            {"topics", api::stream_topics()},
            {"subscribed_by_default", "every topic except frames"}};
  }

  json device_states() const {
    json out = json::array();
    for (const auto& s : robot->link_states()) out.push_back(to_json(s));
    return out;
  }

  MetricsState metrics_state() {
    const auto s = stats.snapshot();
    const auto counters = loop->counters();
    MetricsState m;
    m.uptime_s = uptime_s();
    m.frames_captured = sources.captured();
    m.frames_submitted = counters.submitted;
    m.frames_processed = counters.processed;
    m.frames_dropped = counters.dropped;
    m.captured_fps = s.captured_fps;
    m.processed_fps = s.processed_fps;
    m.stage_errors = s.stage_errors;
    m.ws_clients = broadcaster->clients();
    m.ws_dropped = broadcaster->dropped_total();
    m.stream_frames_encoded = frames.encoded();
    m.stream_frames_skipped = frames.skipped();
    m.http_connections = server->connections();
    m.http_refused_connections = server->refused_connections();
    m.http_rate_limited = server->rate_limited();
    m.devices = robot->link_states();
    m.mqtt = mqtt->metrics();
    return m;
  }

  json status() {
    json source = sources.status();
    source["spec"] = config.typed()->source.spec;
    StatusInputs in;
    in.uptime_s = uptime_s();
    in.source = std::move(source);
    in.perception = stats.snapshot();
    in.frames = loop->counters();
    in.ws_clients = broadcaster->clients();
    in.ws_dropped = broadcaster->dropped_total();
    in.frames_encoded = frames.encoded();
    in.frames_skipped = frames.skipped();
    in.http_connections = server->connections();
    in.devices = device_states();
    in.velocity_bound_mps = robot->velocity_bound();
    return status_document(in);
  }

  AppOptions options;
  ConfigStore config;
  net::io_context ioc;
  net::executor_work_guard<net::io_context::executor_type> work{ioc.get_executor()};
  net::thread_pool pool;
  net::strand<net::thread_pool::executor_type> control;
  std::shared_ptr<api::Router> router;
  std::shared_ptr<api::Broadcaster> broadcaster;
  AuditLog audit;
  bool network = false;  // bound beyond loopback: reads need a token (set once, at construction)
  FrameEncoder frames{net::make_strand(pool.get_executor()), broadcaster};  // joined with the pool in App::stop
  ServerMetrics metrics;  // before the server: its sessions report to it
  std::unique_ptr<api::HttpServer> server;
  PerceptionStats stats;
  PipelineServices services;  // perception strand only, except the thread-safe shared parts
  std::unique_ptr<PerceptionLoop> loop;
  std::shared_ptr<PeopleService> people;  // laser people on its own pool strand; stopped in App::stop
  std::shared_ptr<sim::SimRig> sim_rig;  // source "sim": set once in start(), before any other thread reads it
  // The main and the scene camera; the capture thread hands frames to the perception loop.
  FrameSources sources{options.replay ? std::optional<FrameSources::Replay>(FrameSources::Replay{
                                            options.replay, options.replay_pacing, [this] { report_finished(); }})
                                      : std::nullopt,
                       [this](CapturedFrame f) {
                         stats.on_captured(f.captured);
                         loop->submit(std::move(f));
                       },
                       services.objects};
  LatestFrame latest;  // the REST snapshots of the newest frame
  TrackCorrections corrections;
  // The enrolment, the sampler, the stranger book and the gallery's queues; after everything the
  // queues' jobs use (the sources, for the simulated household's), so they are joined first.
  std::unique_ptr<Identities> identities;
  std::unique_ptr<FrameProcessor> processor;  // perception strand only; observes the sampler and strangers
  EventLog events;
  std::unique_ptr<MqttLink> mqtt;    // fed by the broadcaster's tap; stopped in App::stop
  PeriodicTopics periodic_topics;    // perception strand only
  std::chrono::steady_clock::time_point frame_captured;  // perception strand only: the frame in process()
  std::chrono::steady_clock::time_point started;
  std::atomic<bool> stopping{false};
  std::unique_ptr<SessionRecorder> recorder;  // --record; frames from the perception strand
  std::unique_ptr<Robot> robot;  // the device links and the control loop; after the recorder it records to
  FunctionSink stats_sink{[this](const ProcessedFrame& f) {
    stats.on_processed(f.outcome.result, std::chrono::steady_clock::now());
    metrics.on_frame(f.outcome.result);
  }};
  FunctionSink broadcast_sink{[this](const ProcessedFrame& f) { broadcast(f); }};
  FunctionSink encoder_sink{[this](const ProcessedFrame& f) { frames.offer(f.frame, f.outcome.result, frame_captured); }};
  std::unique_ptr<FramePath> frame_path;  // perception strand only; over the processor and the sinks above
  std::atomic<bool> finished{false};          // on_finished has been called
};

App::App(AppOptions options) : impl_(std::make_unique<Impl>(std::move(options))) {}

App::~App() {
  stop();
  impl_->identities->join();
  impl_->pool.join();
}

void App::start() {
  const auto typed = impl_->config.typed();
  // A replay plays the recorded frames and device bytes, even of a recorded simulated robot.
  if (!impl_->options.replay && simulated(typed->source)) {
    impl_->sim_rig = sim::SimRig::create(typed->sim, impl_->ioc.get_executor());
    impl_->robot->use_sim_rig(impl_->sim_rig);
  }
  impl_->robot->start(*typed);
  impl_->people->start();
  impl_->identities->enrolment().retrain();  // the model of the gallery as it was left
  impl_->server->start();
  // The simulated household is enrolled before the scenario (the camera, and with it the world's
  // clock) starts.
  if (impl_->sim_rig)
    impl_->identities->enrol_sim_household(impl_->sim_rig, [impl = impl_.get()] {
      impl->sources.start_capture(impl->config.typed()->source, impl->sim_rig);
    });
  else impl_->sources.start_capture(typed->source, impl_->sim_rig);
  impl_->sources.start_scene(typed->attention);
  impl_->mqtt->configure(typed->mqtt);
  MINDER_LOG(info, "http") << "listening on http://" << endpoint();
}

void App::run() {
  auto& ioc = impl_->ioc;
  const int threads = impl_->config.typed()->api.io_threads;
  std::vector<std::thread> extra;
  for (int i = 1; i < threads; ++i) extra.emplace_back([&ioc] { ioc.run(); });
  ioc.run();  // until stop() stops the context; the work guard keeps it alive while idle
  for (auto& t : extra) t.join();
}

void App::stop() {
  if (impl_->stopping.exchange(true)) return;
  MINDER_LOG(info, "main") << "shutting down";
  impl_->sources.stop();
  // Safety first: wheels stopped and the PTZ halted before anything else goes away.
  impl_->robot->stop_control();
  impl_->people->stop();
  impl_->robot->stop_devices();
  impl_->mqtt->stop();  // "offline" on the broker; commands no longer reach the robot
  impl_->server->stop();
  // Let the frame in flight finish: a marker posted to the perception strand runs after it.
  auto drained = std::make_shared<std::promise<void>>();
  net::post(impl_->loop->strand(), [drained] { drained->set_value(); });
  drained->get_future().wait_for(std::chrono::milliseconds(1000));
  if (impl_->recorder) impl_->recorder->finish();
  // Sessions get a moment to send their close frames, then the I/O threads stop for good.
  auto timer = std::make_shared<net::steady_timer>(impl_->ioc, std::chrono::milliseconds(300));
  timer->async_wait([this, timer](boost::system::error_code) { impl_->ioc.stop(); });
}

boost::asio::ip::tcp::endpoint App::endpoint() const { return impl_->server->local_endpoint(); }

boost::asio::any_io_executor App::executor() { return impl_->ioc.get_executor(); }

ConfigStore& App::config() { return impl_->config; }

std::vector<api::RouteInfo> App::routes() const { return impl_->router->routes(); }

const ServerMetrics& App::metrics() const { return impl_->metrics; }

}  // namespace minder::server
