// `minder-eval tracking`: the full tracking stage (detector + tracker) on an image sequence with
// one ground-truth box per frame (OTB / MIL format), scored as in OTB (IoU success, AUC, centre
// precision) and the multimodal paper (Eq. 12), with id switches of the answering track.
// --init detect (default): the system starts with no help; frames before the first track are
// lost. --init gt: one confirmed track is seeded from the first annotated box, after which the
// system runs as usual (detections still correct and revive it).
// Times (wall): ms_per_frame = the whole stage; tracking_ms_per_frame = the tracker alone;
// silent_tracking_ms_per_frame = the tracker alone on the frames with tracks and no detection
// (where the silence bridge runs); silent_tracking_cpu_ms_per_frame = the same in process CPU
// time (the tracker's share of the stage's wall time on those frames times the stage's CPU time).
#include <minder/eval/command.hpp>
#include <minder/eval/sequence.hpp>

#include <minder/eval/track/metrics.hpp>
#include <minder/core/track/tracking_stage.hpp>
#include <minder/server/config/tracker_config.hpp>

#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <fstream>
#include <iostream>

namespace {

namespace track = minder::core::track;
using minder::eval::UsageError;
using minder::eval::frame_path;
using minder::eval::read_gt;

nlohmann::json run(const minder::eval::Args& args) {
  const std::string pattern = args.str("frames");
  if (pattern.find('%') == std::string::npos) throw UsageError("--frames needs a printf pattern like DIR/img%05d.png");
  const long long first = args.integer("first");
  const long long last = args.integer("last");
  if (last < first) throw UsageError("--last must be >= --first");
  const auto gt = read_gt(args.str("gt"));
  const long long gt_first = args.integer("gt-first-frame");
  const std::string init = args.str_or("init", "detect");
  if (init != "detect" && init != "gt") throw UsageError("--init must be detect or gt");
  const std::string method = args.str_or("tracker", "pf");
  if (!track::tracker_method_from_string(method)) throw UsageError("--tracker must be pf, camshift or csrt");
  const auto params = minder::server::tracking_params_from(args.str_or("tracker-config", ""), method,
                                                           args.str_or("detector", ""));
  track::TrackingStage stage(params);
  const double fps = args.number_or("fps", 30.0);

  std::ofstream dump;
  if (args.has("dump")) {
    dump.open(args.str("dump"));
    if (!dump) throw UsageError("--dump: cannot write " + args.str("dump"));
    dump << "frame,gt_x,gt_y,gt_w,gt_h,id,state,x,y,w,h\n";
  }
  track::SingleTargetScore score;
  bool seeded = false;
  double total_ms = 0.0;
  // Frames with tracks but no detection: the tracker's wall time, and the whole stage's wall and
  // process CPU time (a shared machine inflates the wall clock).
  double silent_ms = 0.0, silent_stage_ms = 0.0, silent_stage_cpu_ms = 0.0;
  long long silent_frames = 0;
  for (long long k = first; k <= last; ++k) {
    const std::string path = frame_path(pattern, k);
    minder::core::Frame frame{static_cast<std::uint64_t>(k - first), static_cast<double>(k - first) / fps,
                              cv::imread(path, cv::IMREAD_UNCHANGED)};
    if (frame.image.empty()) throw UsageError("cannot read frame " + path);
    const std::optional<cv::Rect2f> truth = minder::eval::gt_at(gt, gt_first, k);
    if (init == "gt" && !seeded && truth) {
      stage.seed(frame, *truth);
      seeded = true;
    }
    minder::core::FrameResult result;
    const double tracking_before = stage.tracking_ms();
    const std::clock_t cpu_start = std::clock();
    const auto start = std::chrono::steady_clock::now();
    stage.process(frame, result);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    total_ms += ms;
    // Tracking alone, where the detector is silent: what the silence bridge costs.
    if (result.detections.empty() && !result.tracks.empty()) {
      silent_ms += stage.tracking_ms() - tracking_before;
      silent_stage_ms += ms;
      silent_stage_cpu_ms += 1000.0 * static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
      ++silent_frames;
    }
    score.add(truth, result.tracks);
    if (dump.is_open()) {
      const cv::Rect2f g = truth.value_or(cv::Rect2f());
      for (const auto& t : result.tracks)
        dump << k << ',' << g.x << ',' << g.y << ',' << g.width << ',' << g.height << ',' << t.id << ','
             << track::to_string(t.state) << ',' << t.box.x << ',' << t.box.y << ',' << t.box.width << ','
             << t.box.height << '\n';
      for (const auto& d : result.detections)
        dump << k << ',' << g.x << ',' << g.y << ',' << g.width << ',' << g.height << ",0,detection," << d.box.x
             << ',' << d.box.y << ',' << d.box.width << ',' << d.box.height << '\n';
      if (result.tracks.empty()) dump << k << ',' << g.x << ',' << g.y << ',' << g.width << ',' << g.height << ",,,,,,\n";
    }
    if ((k - first) % 100 == 0) std::cerr << "frame " << k << ": " << result.tracks.size() << " tracks\n";
  }
  const auto r = score.result();
  const double n = static_cast<double>(r.frames);
  const double silent_n = static_cast<double>(std::max(1LL, silent_frames));
  return {{"frames", r.frames},
          {"annotated", r.annotated},
          {"success_rate_iou50", r.success_rate_iou50},
          {"auc", r.auc},
          {"precision_20px", r.precision_20px},
          {"mean_iou", r.mean_iou},
          {"lost_frames", r.lost_frames},
          {"off_frames", r.off_frames},
          {"paper2_success_rate", r.paper2_success_rate},
          {"id_switches", r.id_switches},
          {"ms_per_frame", total_ms / n},
          {"tracking_ms_per_frame", stage.tracking_ms() / n},
          {"detection_ms_per_frame", stage.detection_ms() / n},
          {"silent_frames", silent_frames},
          {"silent_tracking_ms_per_frame", silent_ms / silent_n},
          // The tracker's share of the stage's wall time, applied to the stage's CPU time.
          {"silent_tracking_cpu_ms_per_frame",
           silent_stage_ms > 0.0 ? silent_stage_cpu_ms * (silent_ms / silent_stage_ms) / silent_n : 0.0},
          {"tracker", method},
          {"init", init},
          {"detector", std::string(minder::core::to_string(params.detector.method))}};
}

const minder::eval::Registration kTracking{{
    "tracking",
    "--frames PATTERN --first N --last M --gt FILE --gt-first-frame K [--tracker pf|camshift|csrt] [--init detect|gt] "
    "[--detector METHOD] [--tracker-config JSON|FILE] [--fps F] [--dump CSV]",
    {"frames", "first", "last", "gt", "gt-first-frame", "tracker", "init", "detector", "tracker-config", "fps",
     "dump"},
    {},
    run,
}};

}  // namespace
