#include <minder/server/app.hpp>

#include "latest_frame.hpp"
#include "status_document.hpp"
#include "routes/routes.hpp"

#include <minder/api/http_server.hpp>
#include <minder/api/static_files.hpp>
#include <minder/core/pipeline.hpp>
#include <minder/core/source/frame_source.hpp>
#include <minder/server/api_settings.hpp>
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
#include <minder/server/frame_capture.hpp>
#include <minder/server/frame_encoder.hpp>
#include <minder/server/frame_messages.hpp>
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
#include <minder/server/scene_watcher.hpp>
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

std::unique_ptr<core::FrameSource> open_source(const json& c) {
  auto spec = core::parse_source_spec(c["source"]["spec"].get<std::string>());
  if (c["source"]["spec"].get<std::string>().find("loop=") == std::string::npos) spec.loop = c["source"]["loop"].get<bool>();
  return core::open_frame_source(spec);
}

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
    const json& c = typed->document;
    const auto endpoint = api::parse_endpoint(c["api"]["listen"].get<std::string>());
    network = !api::is_loopback(endpoint.address());
    if (options.record) {
      RecordOptions record = *options.record;
      record.on_full = [this] {
        if (!finished.exchange(true) && options.on_finished) options.on_finished();
      };
      recorder = std::make_unique<SessionRecorder>(std::move(record), c);
    }
    sinks = {&latest, &broadcast_sink};
    if (recorder) sinks.push_back(recorder.get());
    sinks.push_back(&encoder_sink);
    if (auto level = parse_log_level(c["log_level"].get<std::string>())) set_log_level(*level);
    router->set_access(access_rules(c, network));
    EnrolmentParams ep = enrolment_params(*typed, services);
    ep.retrain_nice = gallery_work_nice;
    enrolment = std::make_unique<Enrolment>(options.data_dir / "gallery.sqlite", trained_models, ep,
                                            [this](const core::recognize::TrainingOutcome& outcome) { on_trained(outcome); });
    sampler = std::make_unique<TrackSampler>(*enrolment);
    strangers = std::make_unique<StrangerBook>(*enrolment, typed->recognition.strangers);
    processor = std::make_unique<FrameProcessor>(
        build_pipeline(*typed, services), &corrections,
        std::vector<FrameProcessor::Observer>{[this](const core::Frame& f, const core::FrameResult& r) { sampler->on_frame(f, r); },
                                              [this](const core::Frame& f, const core::FrameResult& r) { strangers->on_frame(f, r); }},
        ModelFeed{trained_models, services.models});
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
    router->set_fallback(api::static_files(find_web_root(c["api"]["web_root"])));
    server = std::make_unique<api::HttpServer>(
        ioc, endpoint, router, broadcaster, policy_from(c), [this] { return hello().dump(); },
        api::ServerObservers{[this](const api::AnsweredRequest& r) {
                               metrics.on_request(r.route, r.status);
                               audit.record(r);
                             },
                             [this](double capture_ms, double publish_ms) { metrics.on_delivered(capture_ms, publish_ms); }});
    frames.set_quality(c["stream"]["jpeg_quality"].get<int>(), c["stream"]["max_frame_width"].get<int>());
    mqtt = std::make_unique<MqttLink>(MqttServices{[this] { return control_loop(); }, [this](int id) { return latest.track_alive(id); },
                                                   [this](std::optional<int> t) { set_follow_track(t); },
                                                   &enrolment->gallery()});
    broadcaster->add_tap([this](const api::StreamMessage& m) { mqtt->on_stream(m); });
    config.on_change([this](const ConfigChange& change) { on_config_change(change); });
  }

  std::shared_ptr<ControlLoop> control_loop() const {
    auto rc = robot_control.load();
    return rc ? std::shared_ptr<ControlLoop>(rc, &rc->loop) : nullptr;
  }

  // ---- perception strand ------------------------------------------------------------------

  // The frame path: FrameProcessor, the control loop's decision, then the frame's stream messages
  // (FrameMessages, the events numbered by the event log) to every sink — the REST snapshots, the
  // broadcaster, the recorder, the frame encoder.
  void process(CapturedFrame& cf) {
    frame_captured = cf.captured;
    const FrameOutcome outcome = processor->process(cf.frame);
    const core::FrameResult& r = outcome.result;
    stats.on_processed(r, std::chrono::steady_clock::now());
    metrics.on_frame(r);
    people->on_frame(r, cf.frame.image);
    json control_message = nullptr;
    if (auto c = robot_control.load()) control_message = c->loop.decide(r);
    std::vector<StreamMessage> messages = messages_of_frame.of(outcome, control_message);
    for (auto& m : messages)
      if (m.topic == "events") m.body = events.append(std::move(m.body));
    const ProcessedFrame processed{cf.frame, outcome, messages};
    for (FrameSink* sink : sinks) sink->on_frame(processed);
    publish_devices_and_status(r);
    stats.on_published(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - cf.captured).count());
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

  // ---- capture ----------------------------------------------------------------------------

  void start_capture(const json& c) {
    std::lock_guard lock(capture_mutex);
    if (stopping) return;  // stop() sets it before taking the lock: no capture outlives it
    if (capture) capture->stop();
    capture.reset();
    capture_error.clear();
    try {
      std::unique_ptr<core::FrameSource> source;
      if (options.replay)
        source = recording_frame_source(options.replay, options.replay_pacing, [this] {
          if (!finished.exchange(true) && options.on_finished) options.on_finished();
        });
      else if (sim_rig && sim::is_sim_source(c["source"]["spec"].get<std::string>()))
        source = sim_rig->frame_source();
      else
        source = open_source(c);
      capture = std::make_unique<FrameCapture>(std::move(source), [this](CapturedFrame f) {
        stats.on_captured(f.captured);
        loop->submit(std::move(f));
      });
      capture->start();
      MINDER_LOG(info, "capture") << "source " << capture->description();
    } catch (const std::exception& e) {
      capture_error = e.what();
      MINDER_LOG(error, "capture") << capture_error;
    }
  }

  // Paper 3's scene camera, restarted whenever the attention section changes. It feeds the
  // object list (GET /api/v1/objects) even while the attention stage itself is off.
  void start_scene(const Config& c) {
    std::lock_guard lock(capture_mutex);
    if (scene) scene->stop();
    scene.reset();
    const auto& attention = c.attention;
    if (attention.scene_source.empty()) return;
    try {
      scene = std::make_unique<SceneWatcher>(core::open_frame_source(core::parse_source_spec(attention.scene_source)),
                                             attention.stage.objects, attention.stage.detect_every, services.objects);
      scene->start();
      MINDER_LOG(info, "attention") << "scene source " << attention.scene_source;
    } catch (const std::exception& e) {
      MINDER_LOG(error, "attention") << "scene source " << attention.scene_source << ": " << e.what();
    }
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
      start_capture(config.get());
    });
  }

  // ---- config -----------------------------------------------------------------------------

  void on_config_change(const ConfigChange& change) {
    const std::shared_ptr<const Config> typed = change.after;
    const json& after = typed->document;
    if (auto level = parse_log_level(after["log_level"].get<std::string>())) set_log_level(*level);
    router->set_access(access_rules(after, network));
    server->set_policy(policy_from(after));
    frames.set_quality(after["stream"]["jpeg_quality"].get<int>(), after["stream"]["max_frame_width"].get<int>());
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
    if (change.changed({"source"}))
      net::post(control, [this, typed] { start_capture(typed->document); });
    if (change.changed({"attention"}))
      net::post(control, [this, typed] { start_scene(*typed); });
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
    {
      std::lock_guard lock(capture_mutex);
      m.frames_captured = capture ? capture->captured() : 0;
    }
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
    json source = {{"spec", config.get()["source"]["spec"]}};
    {
      std::lock_guard lock(capture_mutex);
      source["description"] = capture ? capture->description() : "";
      source["state"] = capture ? to_string(capture->state()) : "failed";
      const std::string err = capture ? capture->error() : capture_error;
      source["error"] = err.empty() ? json(nullptr) : json(err);
      source["captured"] = capture ? capture->captured() : 0;
      if (scene) source["scene"] = scene->status();
    }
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
  // Where the retrainer stores; the processor hands each new model to services.models between frames.
  std::shared_ptr<core::recognize::ModelHolder> trained_models = std::make_shared<core::recognize::ModelHolder>();
  std::unique_ptr<PerceptionLoop> loop;
  std::atomic<std::shared_ptr<hw::Devices>> devices;
  // The control loop's strand runs on a thread of its own: no perception, enrolment or request can
  // hold up a stop. Declared before robot_control, so it outlives every loop.
  net::thread_pool control_thread{1};
  std::atomic<std::shared_ptr<Control>> robot_control;
  std::shared_ptr<PeopleService> people;  // laser people on its own pool strand; stopped in App::stop
  std::shared_ptr<sim::SimRig> sim_rig;  // source "sim": set once in start(), before any other thread reads it
  std::mutex capture_mutex;
  std::unique_ptr<FrameCapture> capture;
  std::string capture_error;
  std::unique_ptr<SceneWatcher> scene;
  LatestFrame latest;  // the REST snapshots of the newest frame
  TrackCorrections corrections;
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
  FrameMessages messages_of_frame;            // perception strand only
  EventLog events;
  std::unique_ptr<MqttLink> mqtt;    // fed by the broadcaster's tap; stopped in App::stop
  PeriodicTopics periodic_topics;    // perception strand only
  std::chrono::steady_clock::time_point frame_captured;  // perception strand only: the frame in process()
  std::chrono::steady_clock::time_point started;
  std::atomic<bool> stopping{false};
  std::unique_ptr<SessionRecorder> recorder;  // --record; frames from the perception strand
  FunctionSink broadcast_sink{[this](const ProcessedFrame& f) { broadcast(f); }};
  FunctionSink encoder_sink{[this](const ProcessedFrame& f) { frames.offer(f.frame, f.outcome.result, frame_captured); }};
  std::vector<FrameSink*> sinks;  // set in the constructor, then only read (perception strand)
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
  const json& c = typed->document;
  // A replay plays the recorded frames and device bytes, even of a recorded simulated robot.
  if (!impl_->options.replay && sim::is_sim_source(c["source"]["spec"].get<std::string>()))
    impl_->sim_rig = sim::SimRig::create(typed->sim, impl_->ioc.get_executor());
  impl_->start_devices(*typed);
  impl_->people->start();
  impl_->enrolment->retrain();  // the model of the gallery as it was left
  impl_->server->start();
  if (impl_->sim_rig) impl_->enrol_sim_household();  // starts the capture when done
  else impl_->start_capture(c);
  impl_->start_scene(*typed);
  impl_->mqtt->configure(typed->mqtt);
  MINDER_LOG(info, "http") << "listening on http://" << endpoint();
}

void App::run() {
  auto& ioc = impl_->ioc;
  const auto threads = impl_->config.get()["api"]["io_threads"].get<int>();
  std::vector<std::thread> extra;
  for (int i = 1; i < threads; ++i) extra.emplace_back([&ioc] { ioc.run(); });
  ioc.run();  // until stop() stops the context; the work guard keeps it alive while idle
  for (auto& t : extra) t.join();
}

void App::stop() {
  if (impl_->stopping.exchange(true)) return;
  MINDER_LOG(info, "main") << "shutting down";
  {
    std::lock_guard lock(impl_->capture_mutex);
    if (impl_->capture) impl_->capture->stop();
    if (impl_->scene) impl_->scene->stop();
  }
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
