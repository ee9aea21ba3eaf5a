// `minder-eval tracking-synth`: renders a synthetic multi-face sequence from real face photos
// (see core/track/synthetic_scene.hpp: type A one face, B several without overlap, C several
// crossing and occluding), runs the full tracking stage on it and scores Fahn & Wang's track
// cardinality measures (Eq. 34-36) and identity switches against the exact ground truth.
#include <minder/eval/command.hpp>

#include <minder/core/track/face_box.hpp>
#include <minder/eval/track/face_photos.hpp>
#include <minder/eval/track/synthetic_scene.hpp>
#include <minder/core/track/tracking_stage.hpp>
#include <minder/server/config/tracker_config.hpp>

#include <opencv2/imgcodecs.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>

namespace {

namespace track = minder::core::track;
using minder::eval::UsageError;

nlohmann::json run(const minder::eval::Args& args) {
  const std::string type = args.str("type");
  if (type != "A" && type != "B" && type != "C") throw UsageError("--type must be A, B or C");
  track::SceneParams sp;
  sp.type = type == "A" ? track::SceneType::A : type == "B" ? track::SceneType::B : track::SceneType::C;
  sp.frames = static_cast<int>(args.integer_or("frames", 300));
  if (sp.frames < 1) throw UsageError("--frames must be >= 1");
  sp.seed = static_cast<std::uint64_t>(args.integer_or("seed", 1));
  sp.faces = static_cast<int>(args.integer_or("faces", 3));
  sp.face_width = static_cast<float>(args.number_or("face-width", sp.face_width));
  if (sp.face_width < 8.f || sp.face_width > 160.f) throw UsageError("--face-width must be 8..160 pixels");
  const std::string method = args.str_or("tracker", "pf");
  if (!track::tracker_method_from_string(method)) throw UsageError("--tracker must be pf, camshift or csrt");
  auto params = minder::server::tracking_params_from(args.str_or("tracker-config", ""), method,
                                                     args.str_or("detector", ""));
  params.tracker.seed = sp.seed;
  track::FacePhotos photos;
  try {
    photos = track::load_face_photos(args.str("photos"), args.str("gt"));
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--photos/--gt: ") + e.what());
  }
  const track::SyntheticScene scene(photos.faces, sp);
  track::TrackingStage stage(params);

  if (args.has("write-frames")) std::filesystem::create_directories(args.str("write-frames"));
  // Per frame one row per true face (its box scored against: the reported convention), per
  // reported track and per detection (the detector's convention), for per-frame diagnosis.
  std::ofstream dump;
  if (args.has("dump")) {
    dump.open(args.str("dump"));
    if (!dump) throw UsageError("--dump: cannot write " + args.str("dump"));
    dump << "frame,kind,id,state,x,y,w,h\n";
  }
  const auto row = [&](int k, const char* kind, int id, std::string_view state, const cv::Rect2f& b) {
    dump << k << ',' << kind << ',' << id << ',' << state << ',' << b.x << ',' << b.y << ',' << b.width << ','
         << b.height << '\n';
  };
  track::CardinalityScore score;
  // Per face: visible frames on which a detection of this frame overlaps it at IoU >= 0.5 (the
  // scoring threshold), to tell detector misses from tracker misses.
  std::map<int, long long> detected;
  double total_ms = 0.0;
  for (int k = 0; k < sp.frames; ++k) {
    const track::SceneFrame f = scene.render(k);
    const minder::core::Frame frame{static_cast<std::uint64_t>(k), f.t, f.image};
    minder::core::FrameResult result;
    const auto start = std::chrono::steady_clock::now();
    stage.process(frame, result);
    total_ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    // The scene's boxes are the photos' dlib boxes, the detector's convention; tracks report
    // face boxes (face_box.hpp), so the truth is put in the same convention before scoring.
    std::vector<track::GroundTruthFace> truth = f.faces;
    for (auto& g : truth) g.box = track::face_box_of(g.box, params.tracker.face_box);
    score.add(truth, result.tracks);
    if (dump.is_open()) {
      for (const auto& g : truth) row(k, "face", g.id, g.visible ? "visible" : "hidden", g.box);
      for (const auto& t : result.tracks) row(k, "track", t.id, track::to_string(t.state), t.box);
      for (const auto& d : result.detections) row(k, "detection", 0, "", d.box);
    }
    // Detections stay in the detector's convention: compared with the scene's own boxes.
    for (const auto& g : f.faces) {
      if (!g.visible) continue;
      double best = 0.0;
      for (const auto& d : result.detections) best = std::max(best, static_cast<double>(minder::core::iou(d.box, g.box)));
      detected[g.id] += best >= 0.5;
    }
    if (args.has("write-frames")) {
      char name[32];
      std::snprintf(name, sizeof name, "/%05d.png", k);
      cv::imwrite(args.str("write-frames") + name, f.image);
    }
    if (k % 100 == 0) std::cerr << "frame " << k << ": " << result.tracks.size() << " tracks\n";
  }
  const auto r = score.result();
  const double n = sp.frames;
  nlohmann::json out{{"type", type},
          {"A", r.A},
          {"R", r.R},
          {"A_prime", r.A_prime},
          {"R_prime", r.R_prime},
          {"mc", r.mc},
          {"fc", r.fc},
          {"md", r.md},
          {"id_switches", r.id_switches},
          {"ms_per_frame", total_ms / n},
          {"tracking_ms_per_frame", stage.tracking_ms() / n},
          {"frames", sp.frames},
          {"faces", type == "A" ? 1 : sp.faces},
          {"seed", sp.seed},
          {"tracker", method},
          {"detector", std::string(minder::core::to_string(params.detector.method))}};
  if (args.has("per-face")) {
    nlohmann::json per_face = nlohmann::json::array();
    const auto photo_of = scene.photo_indices();
    for (const auto& [id, c] : r.faces)
      per_face.push_back({{"face", id},
                          {"photo", photos.labels[photo_of[static_cast<std::size_t>(id)]]},
                          {"visible", c.visible},
                          {"tracked", c.matched},
                          {"detected", detected[id]},
                          {"id_switches", c.id_switches}});
    out["per_face"] = per_face;
    out["R_prime_by_kind"] = {{"duplicate", r.R_prime_duplicate}, {"off", r.R_prime_off}, {"ghost", r.R_prime_ghost}};
  }
  return out;
}

const minder::eval::Registration kTrackingSynth{{
    "tracking-synth",
    "--photos DIR --gt CSV --type A|B|C [--frames N] [--seed S] [--faces K] [--face-width PX] [--tracker pf|camshift|csrt] "
    "[--detector METHOD] [--tracker-config JSON|FILE] [--write-frames DIR] [--dump CSV] [--per-face]",
    {"photos", "gt", "type", "frames", "seed", "faces", "face-width", "tracker", "detector", "tracker-config", "write-frames",
     "dump"},
    {"per-face"},
    run,
}};

}  // namespace
