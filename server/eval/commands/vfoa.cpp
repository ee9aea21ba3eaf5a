// `minder-eval vfoa`: the whole VFOA chain (landmarks -> solvePnP pose -> smoothing -> target
// mapping -> dwell) on rendered scenes with known answers, scored like Afroze & Hoque's Table II:
// for each true target (left / middle / right object) the trials and the share mapped correctly,
// for every person in the frame.
//
// How the scenes are made (deterministic for a --seed): a 640x480 camera with the default
// intrinsics; three registered objects at bearings -B, 0, +B degrees (--bearing, default 30),
// 12 degrees wide, 1 m from the robot; 1..--people persons per scene standing 1.6-2.6 m away
// anywhere in view, each with their own face (the generic 3-D face scaled ±4 % per axis plus
// 1.5 mm per-point noise). Each person looks at one object chosen at random: the yaw is the exact
// direction from their nose tip to the object's centre plus a uniform error of up to
// ±--jitter degrees (default 3), pitch in ±10, roll in ±5 degrees. The 68 landmarks are the face
// projected through the camera plus Gaussian pixel noise of --noise x the inter-ocular distance
// (default 0.03, above the dlib NME measured on Helen), fresh on each of --frames frames (5) per
// scene. Tracks are hand-made as the tracker reports them: the face ellipse (Track::ellipse) is the
// landmarks' bounding box, Track::box that ellipse in the reported box convention. The stage fits
// landmarks in track::face_region (the ellipse's box), so the rendered landmarks are keyed by that
// box; a person-frame without an attention entry counts as `missing`. The landmark fitter is thereby
// replaced by the rendering (its accuracy is measured by `headpose`); everything after it is the
// production attention stage. Also reported: Afroze & Hoque's three-object rule (pose class ->
// object) on the same frames, which is only right for people straight in front of the middle object.
#include <minder/eval/command.hpp>

#include <minder/core/attention/attention_stage.hpp>
#include <minder/core/attention/head_pose.hpp>
#include <minder/core/track/face_box.hpp>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <map>
#include <random>

namespace {

namespace at = minder::core::attention;
namespace mc = minder::core;
using minder::eval::UsageError;

constexpr double kDeg = 180.0 / CV_PI;
const char* const kRows[3] = {"left", "front", "right"};

// Hands the stage the rendered landmarks of the track whose face region it is asked about.
class RenderedLandmarks final : public at::LandmarkDetector {
 public:
  std::vector<std::pair<cv::Rect2f, at::Landmarks>> faces;
  std::string_view name() const override { return "rendered"; }
  std::optional<at::Landmarks> fit(const cv::Mat&, const cv::Rect2f& box) override {
    for (const auto& [b, pts] : faces)
      if (b == box) return pts;
    return std::nullopt;
  }
};

struct Person {
  std::array<cv::Point3f, at::kLandmarkCount> model;
  cv::Vec3d position_mm;
  at::PoseAngles pose;
  int target = 0;  // 0 left, 1 middle, 2 right
};

// Yaw that points the nose tip of `p` at `object_m` (plan view); the nose moves as the head turns,
// so a few fixed-point steps.
double aim(const Person& p, const cv::Point2d& object_m) {
  double yaw = 0.0;
  for (int i = 0; i < 5; ++i) {
    const cv::Vec3d nose = at::rotation_from_angles({yaw, p.pose.pitch_deg, p.pose.roll_deg}) *
                               cv::Vec3d(p.model[at::kNoseTip].x, p.model[at::kNoseTip].y, p.model[at::kNoseTip].z) +
                           p.position_mm;
    yaw = std::atan2(object_m.x - nose[0] / 1000.0, -(object_m.y - nose[2] / 1000.0)) * kDeg;
  }
  return yaw;
}

nlohmann::json run(const minder::eval::Args& args) {
  const int scenes = static_cast<int>(args.integer_or("scenes", 200));
  const int max_people = static_cast<int>(args.integer_or("people", 3));
  const int frames = static_cast<int>(args.integer_or("frames", 5));
  const double bearing = args.number_or("bearing", 30.0);
  const double jitter = args.number_or("jitter", 3.0);
  const double noise = args.number_or("noise", 0.03);
  const auto seed = static_cast<std::uint32_t>(args.integer_or("seed", 6));
  if (scenes < 1 || max_people < 1 || max_people > 6 || frames < 1)
    throw UsageError("--scenes and --frames must be >= 1, --people within [1, 6]");
  if (bearing < 5.0 || bearing > 80.0) throw UsageError("--bearing must be within [5, 80]");
  if (jitter < 0.0 || noise < 0.0) throw UsageError("--jitter and --noise must be >= 0");

  const cv::Size size(640, 480);
  const at::CameraIntrinsics k = at::default_intrinsics(size);
  auto registry = std::make_shared<at::ObjectRegistry>();
  std::array<std::string, 3> ids;
  for (int i = 0; i < 3; ++i) {
    at::ObjectSpec spec;
    spec.name = std::string(kRows[i]) + " object";
    spec.bearing_deg = (i - 1) * bearing;
    spec.width_deg = 12.0;
    spec.range_m = 1.0;
    ids[static_cast<std::size_t>(i)] = std::get<at::SceneObject>(registry->add(spec)).id;
  }
  at::VfoaParams vp;
  const auto candidates = at::target_candidates(registry->list(), vp);

  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> depth(1600.0, 2600.0), lateral(-0.4, 0.4), height(-100.0, 100.0),
      pitch(-10.0, 10.0), roll(-5.0, 5.0), err(-jitter, jitter), scale(0.96, 1.04);
  std::uniform_int_distribution<int> pick(0, 2), count(1, max_people);
  std::normal_distribution<double> shape(0.0, 1.5), pixel(0.0, 1.0);

  std::array<int, 3> trials{}, correct{}, paper_correct{}, none{};
  std::vector<int> slot_trials(static_cast<std::size_t>(max_people), 0), slot_correct(slot_trials);
  std::map<std::string, int> pose_classes;
  int missing = 0;
  for (int s = 0; s < scenes; ++s) {
    std::vector<Person> people(static_cast<std::size_t>(count(rng)));
    for (auto& p : people) {
      p.model = at::face_model();
      const double sx = scale(rng), sy = scale(rng), sz = scale(rng);
      for (auto& m : p.model)
        m = cv::Point3f(static_cast<float>(m.x * sx + shape(rng)), static_cast<float>(m.y * sy + shape(rng)),
                        static_cast<float>(m.z * sz + shape(rng)));
      const double z = depth(rng);
      p.position_mm = cv::Vec3d(lateral(rng) * z, height(rng), z);
      p.target = pick(rng);
      p.pose = {0.0, pitch(rng), roll(rng)};
      const auto& c = candidates[static_cast<std::size_t>(p.target)];
      p.pose.yaw_deg = aim(p, c.position_m) + err(rng);
    }
    auto landmarks = std::make_shared<RenderedLandmarks>();
    at::AttentionStageParams sp;
    sp.intrinsics = k;
    sp.vfoa = vp;
    auto stage = at::make_attention_stage(sp, landmarks, registry);
    for (int f = 0; f < frames; ++f) {
      landmarks->faces.clear();
      mc::Frame frame{static_cast<std::uint64_t>(f), f / 15.0, cv::Mat(size, CV_8UC1, cv::Scalar::all(0))};
      mc::FrameResult result;
      for (std::size_t i = 0; i < people.size(); ++i) {
        at::Landmarks pts = at::project_face(people[i].model, people[i].pose, people[i].position_mm, k);
        const double sigma = noise * at::inter_ocular(pts);
        for (auto& pt : pts) pt += cv::Point2f(static_cast<float>(sigma * pixel(rng)), static_cast<float>(sigma * pixel(rng)));
        mc::Track t;
        t.id = static_cast<int>(i) + 1;
        t.state = mc::TrackState::confirmed;
        const cv::Rect2f face = cv::boundingRect(std::vector<cv::Point2f>(pts.begin(), pts.end()));
        t.ellipse.center = (face.tl() + face.br()) * 0.5f;
        t.ellipse.axes = face.size();
        t.box = mc::track::convert_box(face, mc::track::kJawEllipse, mc::track::FaceBoxParams{});
        landmarks->faces.emplace_back(mc::track::face_region(t), pts);
        result.tracks.push_back(t);
      }
      stage->process(frame, result);
      for (std::size_t i = 0; i < people.size(); ++i) {
        const auto row = static_cast<std::size_t>(people[i].target);
        ++trials[row];
        ++slot_trials[i];
        const auto it = std::find_if(result.attention.begin(), result.attention.end(),
                                     [&](const mc::TrackAttention& a) { return a.track_id == static_cast<int>(i) + 1; });
        if (it == result.attention.end()) {
          ++missing;
          continue;
        }
        ++pose_classes[std::string(kRows[row]) + "->" + at::to_string(it->pose_class)];
        const bool ok = it->target && it->target->object_id == ids[row];
        correct[row] += ok;
        slot_correct[i] += ok;
        none[row] += !it->target;
        paper_correct[row] += at::three_object_index(it->pose_class) == people[i].target;
      }
    }
  }

  nlohmann::json table = nlohmann::json::array();
  int all_trials = 0, all_correct = 0;
  for (std::size_t r = 0; r < 3; ++r) {
    all_trials += trials[r];
    all_correct += correct[r];
    table.push_back({{"head_pose", kRows[r]},
                     {"trials", trials[r]},
                     {"correct", correct[r]},
                     {"no_target", none[r]},
                     {"errors", trials[r] - correct[r]},
                     {"accuracy", trials[r] ? correct[r] / static_cast<double>(trials[r]) : 0.0},
                     {"paper_rule_accuracy", trials[r] ? paper_correct[r] / static_cast<double>(trials[r]) : 0.0}});
  }
  nlohmann::json by_slot = nlohmann::json::array();
  for (std::size_t i = 0; i < slot_trials.size(); ++i)
    by_slot.push_back({{"person", i + 1},
                       {"trials", slot_trials[i]},
                       {"accuracy", slot_trials[i] ? slot_correct[i] / static_cast<double>(slot_trials[i]) : 0.0}});
  std::cerr << "vfoa: " << all_trials << " person-frames, " << all_correct << " correct\n";
  return {{"table", table},
          {"accuracy", all_trials ? all_correct / static_cast<double>(all_trials) : 0.0},
          {"by_person_in_frame", by_slot},
          {"true_target_to_pose_class", pose_classes},
          {"missing", missing},
          {"scenes", scenes},
          {"frames_per_scene", frames},
          {"max_people", max_people},
          {"object_bearings_deg", {-bearing, 0.0, bearing}},
          {"yaw_jitter_deg", jitter},
          {"landmark_noise_iod", noise},
          {"seed", seed},
          {"scene", "rendered: generic 3-D face per person, known gaze targets (see vfoa.cpp)"}};
}

const minder::eval::Registration kVfoa{{
    "vfoa",
    "[--scenes 200] [--people 3] [--frames 5] [--bearing 30] [--jitter 3] [--noise 0.03] [--seed 6]",
    {"scenes", "people", "frames", "bearing", "jitter", "noise", "seed"},
    {},
    run,
}};

}  // namespace
