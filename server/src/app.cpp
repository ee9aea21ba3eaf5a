#include <minder/server/app.hpp>

#include "frame_sources.hpp"
#include "latest_frame.hpp"
#include "status_document.hpp"
#include "routes/routes.hpp"

#include <minder/api/http_server.hpp>
#include <minder/api/static_files.hpp>
#include <minder/common/shared_holder.hpp>
#include <minder/core/pipeline.hpp>
#include <minder/server/audit_log.hpp>
#include <minder/server/config_error.hpp>
#include <minder/server/control/control_devices.hpp>
#include <minder/server/control/control_loop.hpp>
#include <minder/server/control/control_routes.hpp>
#include <minder/server/config/config.hpp>
#include <minder/server/background_queue.hpp>
#include <minder/server/enrolment.hpp>
#include <minder/server/track_corrections.hpp>
#include <minder/server/track_sampler.hpp>
#include <minder/server/strangers/stranger_book.hpp>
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
#include <minder/server/replay/replay_inputs.hpp>
#include <minder/server/sim/sim_household.hpp>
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

namespace {

// The control loop with the device set it drives: the loop is declared last, so it is destroyed
// (and safe-stops) before its devices go.
struct Control {
  Control(net::any_io_executor ex, std::shared_ptr<hw::Devices> d, const ControlParams& p, SessionRecorder* recorder)
      : devices(std::move(d)),
        loop(std::move(ex), recorder ? recorder->wrap(control_devices(*devices, p.clock)) : control_devices(*devices, p.clock),
             p) {}
  std::shared_ptr<hw::Devices> devices;
  ControlLoop loop;
};

}  // namespace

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
    set_log_level(c.log_level);
    router->set_access(access_rules(c.api, network));
    EnrolmentParams ep = enrolment_params(*typed, services);
    ep.retrain_nice = gallery_work_nice;
    // A replay recognises with the recording's gallery; its enrolments go to a throw-away one.
    if (options.replay) {
      replayed = std::make_unique<ReplayIdentities>(*options.replay);
      MINDER_LOG(info, "replay") << "recognising with the recording's " << replayed->gallery.size()
                                 << " gallery snapshot(s); enrolments go to a throw-away gallery in " << replayed->scratch.path().string();
    }
    const auto database = replayed ? replayed->enrolment_database() : options.data_dir / "gallery.sqlite";
    enrolment = std::make_unique<Enrolment>(database, trained_models, ep,
                                            [this](const core::recognize::TrainingOutcome& outcome) { on_trained(outcome); });
    sampler = std::make_unique<TrackSampler>(*enrolment);
    strangers = std::make_unique<StrangerBook>(*enrolment, typed->recognition.strangers);
    processor = std::make_unique<FrameProcessor>(
        build_pipeline(*typed, services), &corrections,
        std::vector<FrameProcessor::Observer>{[this](const core::Frame& f, const core::FrameResult& r) { sampler->on_frame(f, r); },
                                              [this](const core::Frame& f, const core::FrameResult& r) { strangers->on_frame(f, r); }},
        ModelFeed{replayed ? replayed->models : trained_models, services.models});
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
    add_device_routes(*router, [this] { return devices.load(); });
    add_meta_routes(*router, [this] { return metrics.render(metrics_state()); });
    add_control_routes(*router, [this] { return control_loop(); });
    people = PeopleService::create(pool.get_executor(), people_settings(typed->people, typed->control), [this] { return devices.load(); }, broadcaster);
    people->set_persons_sink([this](LaserPersons persons) {
      if (auto loop = control_loop()) loop->on_persons(std::move(persons));
    });
    add_persons_routes(*router, people);
    add_people_routes(*router, PeopleServices{*enrolment, *sampler, gallery_work, gallery_reads,
                                              [this](int id) { return latest.track_alive(id); },
                                              [this](int id, std::optional<core::recognize::Person> p) { corrections.correct(id, std::move(p)); },
                                              [this] { return corrections.followed(); },
                                              [this](std::optional<int> t) { set_follow_track(t); },
                                              [this](int person) { return people->face_track_of(person); },
                                              [this](int person) { follow_laser_person(person); },
                                              [this] {
                                                const auto loop = control_loop();
                                                return loop ? loop->target_person() : std::nullopt;
                                              }});
    add_stranger_routes(*router, StrangerServices{*enrolment, *strangers, gallery_work, gallery_reads});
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
    mqtt = std::make_unique<MqttLink>(MqttServices{[this] { return control_loop(); }, [this](int id) { return latest.track_alive(id); },
                                                   [this](std::optional<int> t) { set_follow_track(t); },
                                                   &enrolment->gallery()});
    broadcaster->add_tap([this](const api::StreamMessage& m) { mqtt->on_stream(m); });
    config.on_change([this](const ConfigChange& change) { on_config_change(change); });
  }

  // A recording is full or a replay ran out of frames: on_finished, once.
  void report_finished() {
    if (!finished.exchange(true) && options.on_finished) options.on_finished();
  }

  std::shared_ptr<ControlLoop> control_loop() const {
    auto rc = robot_control.load();
    return rc ? std::shared_ptr<ControlLoop>(rc, &rc->loop) : nullptr;
  }

  // ---- perception strand ------------------------------------------------------------------

  // The frame path (FramePath): FrameProcessor, the laser people and the control loop's
  // decision, the frame's stream messages with the events numbered by the event log, then every
  // sink — the statistics, the REST snapshots, the broadcaster, the recorder, the frame encoder.
  void process(CapturedFrame& cf) {
    frame_captured = cf.captured;
    if (replayed) replayed->advance_to(cf.frame.seq);
    const FrameOutcome outcome = frame_path->run(cf.frame);
    publish_devices_and_status(outcome.result);
    stats.on_published(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - cf.captured).count());
  }

  // The frame path's control step: the laser people see the face tracks, then the control loop decides.
  json decide(const core::Frame& f, const FrameOutcome& outcome) {
    people->on_frame(outcome.result, f.image);
    const auto rc = robot_control.load();
    return rc ? rc->loop.decide(outcome.result) : json(nullptr);
  }

  void broadcast(const ProcessedFrame& f) {
    const core::FrameResult& r = f.outcome.result;
    for (const auto& m : f.messages) broadcaster->publish(m.topic, m.body.dump(), r.seq, r.t, frame_captured);
  }

  // ---- identities -------------------------------------------------------------------------

  void on_trained(const core::recognize::TrainingOutcome& o) {
    if (o.error) {
      MINDER_LOG(info, "recognition") << "no recogniser: " << *o.error;
      return;
    }
    MINDER_LOG(info, "recognition") << "retrained on " << o.model->people.size() << " people in " << o.train_ms << " ms";
    try {
      enrolment->gallery().store_model(o.model->recognizer->serialize());
    } catch (const std::exception& e) {
      MINDER_LOG(warn, "recognition") << "model not saved: " << e.what();
    }
  }

  void set_follow_track(std::optional<int> t) {
    corrections.follow(t);
    if (auto c = robot_control.load()) c->loop.set_target_track(t);
  }

  void follow_laser_person(int laser_person_id) {
    corrections.follow(std::nullopt);
    if (auto c = robot_control.load()) c->loop.set_target_person(laser_person_id);
  }

  // The `devices` and `status` topics, when PeriodicTopics says so. status() only reads snapshots
  // and counters, so once a second on the perception strand costs nothing measurable.
  void publish_devices_and_status(const core::FrameResult& r) {
    const auto d = devices.load();
    const auto links = d ? d->link_states() : std::vector<hw::LinkState>{};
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

  // ---- devices ----------------------------------------------------------------------------

  // Replaces the device set (at start and when the "devices" section changes). The old set is
  // stopped first — wheels stopped, PTZ halted, ports closed — so two drivers never share a port.
  // On the simulated robot the device set is the rig's for the App's lifetime ("devices" is not
  // read), and control runs on the world's clock.
  void start_devices(const Config& c) {
    robot_control.store(nullptr);
    if (auto old = devices.exchange(nullptr); old && !sim_rig) old->stop();
    auto control_params = c.control;
    std::shared_ptr<hw::Devices> d;
    bool drives = true;
    if (sim_rig) {
      // The simulated robot's devices live as long as the rig; the "devices" section is ignored.
      d = sim_rig->devices();
      control_params.clock = [rig = sim_rig] { return rig->now(); };
    } else {
      auto cfg = c.devices;
      if (!cfg.ptz && !cfg.laser && !cfg.motors && !cfg.sonar) return;
      if (recorder) cfg.port_hook = recorder->port_hook();
      if (options.replay) use_recorded_links(cfg, *options.replay, options.replay_pacing, std::chrono::steady_clock::now());
      drives = cfg.ptz || cfg.motors;
      d = std::make_shared<hw::Devices>(std::move(cfg));
      d->start(ioc.get_executor());
    }
    devices.store(d);
    if (drives) robot_control.store(std::make_shared<Control>(control_thread.get_executor(), d, control_params, recorder.get()));
    MINDER_LOG(info, "devices") << "started " << d->names().size() << " device link(s)";
  }

  // The simulated household (the master and friends) enrolled from rendered views, off the frame
  // path on the gallery's queue like any upload; the scenario (the camera, and with it the
  // world's clock) starts once they are enrolled. The queue is empty at start-up, so it is taken.
  void enrol_sim_household() {
    (void)gallery_work.try_post([this, rig = sim_rig] {
      try {
        const auto h = sim::enrol_household(rig->camera(), rig->robot().world(), rig->config().seed, *enrolment,
                                             sim::friends_enrolled_in(rig->config().scenario));
        MINDER_LOG(info, "sim") << (h.enrolled ? "enrolled" : "kept") << " the household: " << h.people
                                << " people, " << h.samples << " samples";
      } catch (const std::exception& e) {
        MINDER_LOG(error, "sim") << "automatic enrolment failed: " << e.what();
      }
      sources.start_capture(config.typed()->source, sim_rig);
    });
  }

  // ---- config -----------------------------------------------------------------------------

  void on_config_change(const ConfigChange& change) {
    const std::shared_ptr<const Config> typed = change.after;
    if (const auto level = change.of(&Config::log_level)) set_log_level(level->after);
    const auto api = change.of(&Config::api);
    const auto stream = change.of(&Config::stream);
    if (api) router->set_access(access_rules(api->after, network));
    if (api || stream) server->set_policy(policy_from(typed->api, typed->stream));
    if (stream) frames.set_quality(stream->after.jpeg_quality, stream->after.max_frame_width);
    if (change.changed({"devices", "control"}))
      net::post(control, [this, typed] {
        try {
          start_devices(*typed);
        } catch (const std::exception& e) {
          MINDER_LOG(error, "devices") << e.what();
        }
      });
    if (change.changed({"people", "control"})) {
      try {
        people->configure(people_settings(typed->people, typed->control));
      } catch (const std::exception& e) {
        MINDER_LOG(error, "people") << "kept the previous settings: " << e.what();
      }
    }
    if (change.of(&Config::source))
      net::post(control, [this, typed] { sources.start_capture(typed->source, sim_rig); });
    if (change.changed({"attention"}))
      net::post(control, [this, typed] { sources.start_scene(typed->attention); });
    if (change.changed({"recognition"})) {
      try {
        strangers->set_params(typed->recognition.strangers);
      } catch (const std::exception& e) {
        MINDER_LOG(error, "strangers") << "kept the previous settings: " << e.what();
      }
    }
    if (change.changed({"mqtt"}))
      net::post(control, [this, typed] {
        try {
          mqtt->configure(typed->mqtt);
        } catch (const std::exception& e) {
          MINDER_LOG(error, "mqtt") << e.what();
        }
      });
    if (pipeline_config_changed(change))
      net::post(loop->strand(), [this, typed] {
        try {
          processor->set_pipeline(build_pipeline(*typed, services));
        } catch (const std::exception& e) {
          MINDER_LOG(error, "pipeline") << "kept the previous pipeline: " << e.what();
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

  // Paper 2's fastest followable speed from the measured frame interval (null without control).
  json velocity_bound() const {
    const auto c = robot_control.load();
    const auto v = c ? c->loop.velocity_bound_mps() : std::nullopt;
    return v ? json(*v) : json(nullptr);
  }

  json device_states() const {
    json out = json::array();
    if (auto d = devices.load())
      for (const auto& s : d->link_states()) out.push_back(to_json(s));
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
    if (auto d = devices.load()) m.devices = d->link_states();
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
    in.velocity_bound_mps = velocity_bound();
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
  // Where the retrainer stores; the processor hands each new model to services.models between
  // frames (a replay's processor reads the recording's models instead: ReplayIdentities).
  std::shared_ptr<core::recognize::ModelHolder> trained_models = std::make_shared<core::recognize::ModelHolder>();
  std::unique_ptr<PerceptionLoop> loop;
  common::SharedHolder<hw::Devices> devices;
  // The control loop's strand runs on a thread of its own: no perception, enrolment or request can
  // hold up a stop. Declared before robot_control, so it outlives every loop.
  net::thread_pool control_thread{1};
  common::SharedHolder<Control> robot_control;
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
  std::unique_ptr<ReplayIdentities> replayed;  // --replay only; its gallery directory outlives the enrolment
  std::unique_ptr<Enrolment> enrolment;
  std::unique_ptr<TrackSampler> sampler;
  std::unique_ptr<StrangerBook> strangers;  // after the enrolment it writes to: destroyed first
  // The gallery's work (the people and stranger routes' changes and uploads, the simulated
  // household's enrolment) on a thread of its own below the frame path's priority, and so off
  // the perception pool; its reads (cheap SQLite queries) on another at normal priority, so a
  // reader never waits behind uploads. After everything their jobs use, so they are joined first.
  // Their bound answers bursts with 503.
  static constexpr std::size_t gallery_queue_capacity = 32;
  static constexpr int gallery_work_nice = 10;  // retraining runs at this nice value too
  BackgroundQueue gallery_work{gallery_queue_capacity, gallery_work_nice};
  BackgroundQueue gallery_reads{gallery_queue_capacity, 0};
  std::unique_ptr<FrameProcessor> processor;  // perception strand only; observes the sampler and strangers
  EventLog events;
  std::unique_ptr<MqttLink> mqtt;    // fed by the broadcaster's tap; stopped in App::stop
  PeriodicTopics periodic_topics;    // perception strand only
  std::chrono::steady_clock::time_point frame_captured;  // perception strand only: the frame in process()
  std::chrono::steady_clock::time_point started;
  std::atomic<bool> stopping{false};
  std::unique_ptr<SessionRecorder> recorder;  // --record; frames from the perception strand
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
  impl_->gallery_work.join();
  impl_->gallery_reads.join();
  impl_->pool.join();
}

void App::start() {
  const auto typed = impl_->config.typed();
  // A replay plays the recorded frames and device bytes, even of a recorded simulated robot.
  if (!impl_->options.replay && simulated(typed->source))
    impl_->sim_rig = sim::SimRig::create(typed->sim, impl_->ioc.get_executor());
  impl_->start_devices(*typed);
  impl_->people->start();
  impl_->enrolment->retrain();  // the model of the gallery as it was left
  impl_->server->start();
  if (impl_->sim_rig) impl_->enrol_sim_household();  // starts the capture when done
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
  impl_->robot_control.store(nullptr);
  impl_->people->stop();
  if (auto d = impl_->devices.exchange(nullptr)) d->stop();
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
