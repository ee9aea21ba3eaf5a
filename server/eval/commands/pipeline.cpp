// `minder-eval pipeline`: the whole perception core as the server builds it (build_pipeline:
// tracking with its detection schedule, recognition against a 50-person gallery, landmarks and
// head pose) plus the follow decisions of core/control, run on an image sequence side by side
// with the naive baseline — the Haar frontal default cascade on every full frame and
// nearest-box association — and timed frame by frame.
//
// Latency is frame in → decisions and stream messages out, through the server's frame path
// (FramePath): FrameProcessor (Pipeline::run and the identity changes), the follow state machine
// and controller as its control step, FrameMessages (without a control message: no devices), and
// a sink that serialises every message as minderd's broadcast does. Frame reading
// and --scale resizing are outside every timing. --threads sets OpenCV's thread count, which the
// core's per-track loops share with OpenCV's own parallel code (both pipeline and baseline).
// --duration-s loops the sequence (frame time keeps increasing) for a long-run memory check.
// cpu_ms_per_frame is the process CPU time (every thread) over the timed spans, for either clock:
// with --threads 2 on a busy machine it tells the work done from the waiting.
#include <minder/eval/command.hpp>
#include <minder/eval/config_argument.hpp>
#include <minder/eval/face_dataset.hpp>
#include <minder/eval/rss.hpp>
#include <minder/eval/sequence.hpp>

#include <minder/core/control/controller.hpp>
#include <minder/core/control/state_machine.hpp>
#include <minder/core/detect/factory.hpp>
#include <minder/eval/track/metrics.hpp>
#include <minder/eval/track/nearest_box_tracker.hpp>
#include <minder/server/config/config.hpp>
#include <minder/server/frame_path.hpp>
#include <minder/server/frame_processor.hpp>
#include <minder/server/perception_stats.hpp>
#include <minder/server/pipeline_factory.hpp>

#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <chrono>
#include <ctime>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>

namespace {

namespace core = minder::core;
namespace ctl = minder::core::control;
namespace rec = minder::core::recognize;
namespace track = minder::core::track;
using minder::eval::rss_mb;
using minder::eval::split_list;
using minder::eval::UsageError;
using Clock = std::chrono::steady_clock;
using nlohmann::json;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// Milliseconds on the wall clock, or with `cpu` (--clock cpu) of this process's CPU time, so
// one-thread figures stay meaningful on a machine shared with other work (with more threads
// it sums their time).
double now_ms(bool cpu) {
  if (!cpu) return std::chrono::duration<double, std::milli>(Clock::now().time_since_epoch()).count();
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) / 1e6;
}

// The first `people` subjects of the gallery folders, `samples` images each, trained with the
// configured recogniser. Person 1 is the master (no one in the shared tracking sequences is
// enrolled, so every face votes stranger: the full recognition cost, no follow target).
std::shared_ptr<const rec::RecognitionModel> build_gallery(const minder::server::Config& config, const std::string& dirs,
                                                           std::size_t people, std::size_t samples) {
  const auto& params = config.recognition.recognizer;
  std::vector<rec::LabelledFace> faces;
  auto model = std::make_shared<rec::RecognitionModel>();
  for (const auto& dir : split_list(dirs)) {
    std::size_t undetected = 0;
    for (auto& s : minder::eval::load_dataset(dir, params.normalize, nullptr, undetected, nullptr, samples)) {
      if (model->people.size() >= people) break;
      const auto id = static_cast<std::int64_t>(model->people.size() + 1);
      model->people[id] = rec::Person{id, s.name, id == 1 ? core::Role::master : core::Role::known};
      for (auto& f : s.faces) faces.push_back({std::move(f), static_cast<int>(id)});
    }
  }
  if (model->people.size() < people)
    throw UsageError("--gallery: found " + std::to_string(model->people.size()) + " people, --gallery-people asks for " +
                     std::to_string(people));
  const auto start = Clock::now();
  model->recognizer = rec::Recognizer::train(params, faces);
  std::cerr << "gallery: " << model->people.size() << " people, " << faces.size() << " samples, trained in "
            << ms_since(start) << " ms\n";
  return model;
}

// The follow decision of one frame, as server/control's ControlLoop makes it without devices:
// the master's live track, else (follow_nearest) the largest live track.
class FollowDecisions {
 public:
  explicit FollowDecisions(const minder::server::ControlParams& control)
      : params_(control),
        states_(params_.states),
        controller_(ctl::make_controller(params_.controller)) {}

  ctl::ControlOutput step(const core::FrameResult& f) {
    const core::Track* target = nullptr;
    int faces = 0;
    for (const auto& t : f.tracks) faces += track::is_reported(t) ? 1 : 0;
    for (const bool master_only : {true, false}) {
      if (target || (!master_only && !params_.follow_nearest)) break;
      for (const auto& t : f.tracks)
        if (track::is_reported(t) && (!master_only || t.identity.role == core::Role::master) &&
            (!target || t.box.area() > target->box.area()))
          target = &t;
    }
    states_.update({.auto_mode = true, .idle_reason = std::nullopt, .faces = faces,
                    .target_track = target ? std::optional(target->id) : std::nullopt, .target_person = std::nullopt},
                   f.t);
    ctl::ControlInput in{.t = f.t, .target = std::nullopt, .pan_deg = 0.0, .tilt_deg = 0.0};
    if (target)
      in.target = ctl::TargetView{target->box.x + target->box.width / 2.0, target->box.y + target->box.height / 2.0,
                                  f.width, f.height, std::nullopt};
    return controller_->step(in);
  }

 private:
  minder::server::ControlParams params_;
  ctl::FollowStateMachine states_;
  std::unique_ptr<ctl::Controller> controller_;
};

struct Timings {
  std::vector<double> latency_ms;
  std::map<std::string, double> stage_ms;  // summed
  double total_ms = 0.0;
  double cpu_ms = 0.0;  // process CPU time over the same spans (all threads), whatever the clock
};

json per_stage(const Timings& t, double frames) {
  json out = json::object();
  for (const auto& [name, ms] : t.stage_ms) out[name] = ms / frames;
  return out;
}

json run(const minder::eval::Args& args) {
  const std::string pattern = args.str("frames");
  if (pattern.find('%') == std::string::npos) throw UsageError("--frames needs a printf pattern like DIR/img%05d.png");
  const long long first = args.integer("first");
  const long long last = args.integer("last");
  if (last < first) throw UsageError("--last must be >= --first");
  const double scale = args.number_or("scale", 1.0);
  if (!(scale > 0.0 && scale <= 8.0)) throw UsageError("--scale must be in (0, 8]");
  const long long threads = args.integer_or("threads", 1);
  if (threads < 1 || threads > 64) throw UsageError("--threads must be in 1..64");
  const double fps = args.number_or("fps", 30.0);
  if (!(fps > 0.0)) throw UsageError("--fps must be > 0");
  const double duration_s = args.number_or("duration-s", 0.0);
  const bool baseline_on = !args.has("no-baseline");
  std::vector<std::optional<cv::Rect2f>> gt;
  long long gt_first = 0;
  if (args.has("gt")) {
    gt = minder::eval::read_gt(args.str("gt"));
    gt_first = args.integer("gt-first-frame");
  }
  cv::setNumThreads(static_cast<int>(threads));
  const std::string clock = args.str_or("clock", "wall");
  if (clock != "wall" && clock != "cpu") throw UsageError("--clock must be wall or cpu");
  const bool use_cpu_clock = clock == "cpu";

  const minder::server::Config config = minder::server::read_config(minder::eval::config_argument(args.str_or("config", "")));
  minder::server::PipelineServices services;
  services.models->store(build_gallery(config, args.str_or("gallery", "../shared/data/recognition/att_faces,"
                                                                      "../shared/data/recognition/yaleb_cropped_b01-b10"),
                                       static_cast<std::size_t>(args.integer_or("gallery-people", 50)),
                                       static_cast<std::size_t>(args.integer_or("gallery-samples", 5))));
  minder::server::FrameProcessor processor(minder::server::build_pipeline(config, services));
  FollowDecisions follow(config.control);
  // The frame path as minderd runs it, timed at its steps: the control step starts when the
  // processor is done, and the sink (which serialises the messages, as the broadcast does) ends
  // the frame. The follow decision is made and timed but, with no devices, sends no message.
  double control_start = 0.0, control_end = 0.0, end = 0.0;
  minder::server::FunctionSink serialise([&](const minder::server::ProcessedFrame& f) {
    std::size_t bytes = 0;
    for (const auto& m : f.messages) bytes += m.body.dump().size();
    (void)bytes;
    end = now_ms(use_cpu_clock);
  });
  minder::server::FramePath server_path(processor, {&serialise}, [&](const core::Frame&, const minder::server::FrameOutcome& o) {
    control_start = now_ms(use_cpu_clock);
    (void)follow.step(o.result);
    control_end = now_ms(use_cpu_clock);
    return json(nullptr);
  });
  core::DetectorParams haar;
  haar.method = core::DetectorMethod::haar;
  const auto baseline_detector = core::create_face_detector(haar);
  track::NearestBoxTracker baseline_tracker;

  track::SingleTargetScore score, baseline_score;
  Timings timed, baseline;
  cv::Size size;
  const double rss_start = rss_mb();
  double rss_after_first_pass = 0.0;
  long long frames = 0;
  const auto run_start = Clock::now();
  for (int pass = 0;; ++pass) {
    for (long long k = first; k <= last; ++k) {
      const std::string path = minder::eval::frame_path(pattern, k);
      cv::Mat image = cv::imread(path, cv::IMREAD_UNCHANGED);
      if (image.empty()) throw UsageError("cannot read frame " + path);
      if (scale != 1.0) cv::resize(image, image, {}, scale, scale, scale > 1.0 ? cv::INTER_LINEAR : cv::INTER_AREA);
      size = image.size();
      const core::Frame frame{static_cast<std::uint64_t>(frames), static_cast<double>(frames) / fps, image};
      ++frames;

      const double cpu_start = now_ms(true);
      double start = now_ms(use_cpu_clock);
      const minder::server::FrameOutcome outcome = server_path.run(frame);
      const core::FrameResult& result = outcome.result;
      timed.cpu_ms += now_ms(true) - cpu_start;
      const double control_ms = control_end - control_start, message_ms = end - control_end;
      const double latency = end - start;
      timed.latency_ms.push_back(latency);
      timed.total_ms += latency;
      // Stage times come from the pipeline's wall clock; with --clock cpu they are rescaled to
      // add up to the frame's CPU time (the split stays the wall-clock split).
      double wall = 0.0;
      for (const auto& s : result.timings) wall += s.ms;
      const double stage_scale = use_cpu_clock && wall > 0.0 ? (control_start - start) / wall : 1.0;
      for (const auto& s : result.timings) timed.stage_ms[s.stage] += s.ms * stage_scale;
      timed.stage_ms["control"] += control_ms;
      timed.stage_ms["messages"] += message_ms;
      for (const auto& e : result.errors) std::cerr << "frame " << k << ": " << e << "\n";

      // GT boxes are in pixels of the files; the frames were scaled.
      std::optional<cv::Rect2f> truth = pass == 0 && !gt.empty() ? minder::eval::gt_at(gt, gt_first, k) : std::nullopt;
      if (truth) {
        const auto f = static_cast<float>(scale);
        truth = cv::Rect2f(truth->x * f, truth->y * f, truth->width * f, truth->height * f);
      }
      if (pass == 0) score.add(truth, result.tracks);
      if (baseline_on && pass == 0) {
        start = now_ms(use_cpu_clock);
        const auto tracks = baseline_tracker.update(baseline_detector->detect(image));
        const double ms = now_ms(use_cpu_clock) - start;
        baseline.latency_ms.push_back(ms);
        baseline.total_ms += ms;
        baseline_score.add(truth, tracks);
      }
      if (frames % 200 == 0)
        std::cerr << "frame " << frames << ": " << result.tracks.size() << " tracks, " << timed.total_ms / frames
                  << " ms/frame, rss " << rss_mb() << " MiB\n";
    }
    if (pass == 0) rss_after_first_pass = rss_mb();
    if (std::chrono::duration<double>(Clock::now() - run_start).count() >= duration_s) break;
  }

  const double n = static_cast<double>(frames);
  const double fps_measured = 1000.0 * n / timed.total_ms;
  json out = {{"frames", frames},
              {"width", size.width},
              {"height", size.height},
              {"fps", fps_measured},
              {"latency_ms_p50", minder::server::percentile(timed.latency_ms, 0.50)},
              {"latency_ms_p99", minder::server::percentile(timed.latency_ms, 0.99)},
              {"latency_ms_max", minder::server::percentile(timed.latency_ms, 1.0)},
              {"per_stage_ms", per_stage(timed, n)},
              {"cpu_ms_per_frame", timed.cpu_ms / n},
              {"rss_mb", rss_mb()},
              {"rss_start_mb", rss_start},
              {"rss_after_first_pass_mb", rss_after_first_pass},
              {"threads", threads},
              {"clock", clock},
              {"gallery_people", services.models->load()->people.size()}};
  if (duration_s > 0.0) out["run_s"] = std::chrono::duration<double>(Clock::now() - run_start).count();
  if (baseline_on) {
    const double bn = static_cast<double>(baseline.latency_ms.size());
    out["baseline_fps"] = 1000.0 * bn / baseline.total_ms;
    out["speedup"] = fps_measured / out["baseline_fps"].get<double>();
    out["baseline_latency_ms_p50"] = minder::server::percentile(baseline.latency_ms, 0.50);
    out["baseline_latency_ms_p99"] = minder::server::percentile(baseline.latency_ms, 0.99);
  }
  if (!gt.empty()) {
    const auto r = score.result();
    out["annotated"] = r.annotated;
    out["success_rate_iou50"] = r.success_rate_iou50;
    out["precision_20px"] = r.precision_20px;
    out["id_switches"] = r.id_switches;
    if (baseline_on) {
      const auto b = baseline_score.result();
      out["baseline_success_rate_iou50"] = b.success_rate_iou50;
      out["baseline_precision_20px"] = b.precision_20px;
      out["baseline_id_switches"] = b.id_switches;
    }
  }
  return out;
}

const minder::eval::Registration kPipeline{{
    "pipeline",
    "--frames PATTERN --first N --last M [--scale F] [--gt FILE --gt-first-frame K] [--threads T] "
    "[--config JSON|FILE] [--gallery DIR,DIR] [--gallery-people 50] [--gallery-samples 5] [--fps 30] "
    "[--duration-s S] [--clock wall|cpu] [--no-baseline]",
    {"frames", "first", "last", "scale", "gt", "gt-first-frame", "threads", "config", "gallery", "gallery-people",
     "gallery-samples", "fps", "duration-s", "clock"},
    {"no-baseline"},
    run,
}};

}  // namespace
