// `minder-eval headpose --images DIR --pts DIR`: landmark accuracy and head pose agreement on
// photos annotated with 68 iBUG points (.pts, 1-based pixels), e.g. the shared Helen subset.
//
// For each annotated face: dlib's frontal face detector finds the face (on a copy scaled to at
// most --detect-size px, not upsampled by default: Helen's faces are large; boxes scaled back;
// the detection overlapping the annotated points most is taken), the configured landmark detector fits 68 points, and the solvePnP head pose solver
// runs on them. There are no real yaw labels in the data: the reference is the same solver run
// on the ground-truth points. NME is the mean point error over the outer-eye-corner distance.
// ms_per_face is the wall time of landmarks + pose alone, on one OpenCV thread; cpu_ms_* are the
// same calls' thread CPU time, the one-core cost even on a shared machine.
// Afroze & Hoque's baseline classifier (default models) is scored against the reference pose class.
#include <minder/eval/command.hpp>

#include <minder/eval/attention/baseline_pose.hpp>
#include <minder/core/attention/head_pose.hpp>
#include <minder/core/attention/landmark_detector.hpp>
#include <minder/core/detect/grouping.hpp>

#include <dlib/image_processing/frontal_face_detector.h>
#include <dlib/opencv/cv_image.h>

#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>

namespace {

namespace fs = std::filesystem;
namespace at = minder::core::attention;
using minder::eval::UsageError;

std::optional<at::Landmarks> read_pts(const fs::path& file) {
  std::ifstream in(file);
  at::Landmarks pts{};
  std::size_t n = 0;
  std::string line;
  while (std::getline(in, line)) {
    float x = 0.f, y = 0.f;
    // Header lines ("version: 1", "n_points: 68", braces) do not parse as two numbers.
    if (std::sscanf(line.c_str(), "%f %f", &x, &y) != 2) continue;
    if (n == pts.size()) return std::nullopt;
    pts[n++] = {x - 1.f, y - 1.f};
  }
  if (n != pts.size()) return std::nullopt;
  return pts;
}

std::optional<fs::path> image_for(const fs::path& dir, const std::string& stem) {
  for (const char* ext : {".jpg", ".jpeg", ".png", ".bmp", ".JPG", ".PNG"}) {
    const fs::path p = dir / (stem + ext);
    if (fs::exists(p)) return p;
  }
  return std::nullopt;
}

// CPU time of this thread: the one-core cost even when other processes share the machine.
double thread_cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) / 1e6;
}

// The dlib detection best overlapping the annotated points' box; empty if none overlaps.
std::optional<cv::Rect2f> detect_face(dlib::frontal_face_detector& detector, const cv::Mat& grey,
                                      const at::Landmarks& truth, int detect_size, int upsample) {
  const double scale = std::min(1.0, detect_size / static_cast<double>(std::max(grey.cols, grey.rows)));
  cv::Mat small;
  cv::resize(grey, small, cv::Size(), scale, scale, cv::INTER_AREA);
  const dlib::cv_image<unsigned char> img(small);
  const cv::Rect2f gt = cv::boundingRect(std::vector<cv::Point2f>(truth.begin(), truth.end()));
  std::optional<cv::Rect2f> best;
  double best_iou = 0.1;
  for (const auto& r : detector(img, upsample)) {
    const cv::Rect2f box(static_cast<float>(r.left() / scale), static_cast<float>(r.top() / scale),
                         static_cast<float>(r.width() / scale), static_cast<float>(r.height() / scale));
    if (const double v = minder::core::iou(box, gt); v > best_iou) {
      best_iou = v;
      best = box;
    }
  }
  return best;
}

nlohmann::json run(const minder::eval::Args& args) {
  const fs::path images = args.str("images"), pts_dir = args.str("pts");
  if (!fs::is_directory(images)) throw UsageError("--images is not a directory: " + images.string());
  if (!fs::is_directory(pts_dir)) throw UsageError("--pts is not a directory: " + pts_dir.string());
  at::LandmarkParams lp;
  const std::string method = args.str_or("method", "dlib");
  if (method == "lbf") lp.method = at::LandmarkMethod::lbf;
  else if (method != "dlib") throw UsageError("--method must be dlib or lbf, got '" + method + "'");
  lp.dlib_model = args.str_or("model", lp.dlib_model);
  lp.lbf_model = args.str_or("lbf-model", "");
  lp.dlib_cascades = static_cast<int>(args.integer_or("cascades", lp.dlib_cascades));
  if (lp.dlib_cascades < 0) throw UsageError("--cascades must be >= 0 (0 = all)");
  const at::PoseClassBounds bounds{args.number_or("front-deg", 15.0)};
  const int detect_size = static_cast<int>(args.integer_or("detect-size", 1024));
  if (detect_size < 64) throw UsageError("--detect-size must be >= 64");
  const int upsample = static_cast<int>(args.integer_or("upsample", 0));
  if (upsample < 0 || upsample > 2) throw UsageError("--upsample must be 0, 1 or 2");

  cv::setNumThreads(1);
  std::cerr << "headpose: loading " << method << " landmarks\n";
  const auto landmarks = at::create_landmark_detector(lp);
  dlib::frontal_face_detector detector = dlib::get_frontal_face_detector();
  const at::BaselineModels baseline = at::default_baseline_models(bounds);

  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(pts_dir))
    if (e.path().extension() == ".pts") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  if (files.empty()) throw UsageError("no .pts files in " + pts_dir.string());

  int faces = 0, detected = 0, class_agree = 0, baseline_agree = 0, baseline_gt_agree = 0;
  double cpu_landmarks = 0.0, cpu_pose = 0.0;
  bool warmed = false;
  double nme_sum = 0.0, yaw_err = 0.0, pitch_err = 0.0, roll_err = 0.0, ms = 0.0, max_yaw_err = 0.0;
  std::map<std::string, int> reference_classes;
  nlohmann::json per_face = nlohmann::json::array();
  for (const auto& file : files) {
    const auto truth = read_pts(file);
    const auto image_path = image_for(images, file.stem().string());
    if (!truth || !image_path) {
      std::cerr << "headpose: skipping " << file.filename() << " (no 68 points or no image)\n";
      continue;
    }
    const cv::Mat grey = cv::imread(image_path->string(), cv::IMREAD_GRAYSCALE);
    if (grey.empty()) throw std::runtime_error("cannot decode " + image_path->string());
    ++faces;
    const auto k = at::default_intrinsics(grey.size());
    const auto reference = at::estimate_head_pose(*truth, k);
    const auto box = detect_face(detector, grey, *truth, detect_size, upsample);
    if (!box || !reference) {
      std::cerr << "headpose: " << file.stem().string() << " not detected\n";
      continue;
    }
    // One untimed fit first: the model's trees are paged in and cached on first use.
    if (!warmed) warmed = landmarks->fit(grey, *box).has_value();
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = thread_cpu_ms();
    const auto fitted = landmarks->fit(grey, *box);
    const double c1 = thread_cpu_ms();
    const auto pose = fitted ? at::estimate_head_pose(*fitted, k) : std::nullopt;
    const double c2 = thread_cpu_ms();
    ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    cpu_landmarks += c1 - c0;
    cpu_pose += c2 - c1;
    if (!pose) continue;
    ++detected;

    double err = 0.0;
    for (std::size_t i = 0; i < truth->size(); ++i) err += cv::norm((*fitted)[i] - (*truth)[i]);
    const double nme = err / static_cast<double>(truth->size()) / at::inter_ocular(*truth);
    nme_sum += nme;
    const double dy = std::abs(pose->angles.yaw_deg - reference->angles.yaw_deg);
    yaw_err += dy;
    max_yaw_err = std::max(max_yaw_err, dy);
    pitch_err += std::abs(pose->angles.pitch_deg - reference->angles.pitch_deg);
    roll_err += std::abs(pose->angles.roll_deg - reference->angles.roll_deg);
    const auto ref_class = at::classify_yaw(reference->angles.yaw_deg, bounds);
    const auto fit_class = at::classify_yaw(pose->angles.yaw_deg, bounds);
    class_agree += ref_class == fit_class;
    ++reference_classes[at::to_string(ref_class)];
    const auto base = at::classify_baseline(at::baseline_features(*fitted), baseline).pose_class;
    baseline_agree += base == ref_class;
    baseline_gt_agree += at::classify_baseline(at::baseline_features(*truth), baseline).pose_class == ref_class;
    per_face.push_back({{"image", file.stem().string()},
                        {"nme", nme},
                        {"yaw_deg", pose->angles.yaw_deg},
                        {"reference_yaw_deg", reference->angles.yaw_deg},
                        {"pitch_deg", pose->angles.pitch_deg},
                        {"reference_pitch_deg", reference->angles.pitch_deg},
                        {"pose_class", at::to_string(fit_class)},
                        {"reference_class", at::to_string(ref_class)},
                        {"baseline_class", at::to_string(base)}});
    std::cerr << "headpose: " << file.stem().string() << " nme " << nme << " yaw " << pose->angles.yaw_deg
              << " ref " << reference->angles.yaw_deg << "\n";
  }
  if (detected == 0) throw std::runtime_error("no face was detected and fitted");
  const double n = detected;
  return {{"faces", faces},
          {"detected", detected},
          {"landmark_nme", nme_sum / n},
          {"yaw_mae_deg", yaw_err / n},
          {"pitch_mae_deg", pitch_err / n},
          {"roll_mae_deg", roll_err / n},
          {"yaw_max_err_deg", max_yaw_err},
          {"pose_class_agreement", class_agree / n},
          {"baseline_class_agreement", baseline_agree / n},
          {"baseline_on_reference_points_agreement", baseline_gt_agree / n},
          {"reference_classes", reference_classes},
          {"ms_per_face", ms / n},
          {"cpu_ms_per_face", (cpu_landmarks + cpu_pose) / n},
          {"cpu_ms_landmarks", cpu_landmarks / n},
          {"cpu_ms_pose", cpu_pose / n},
          {"reference", "pose of ground-truth landmarks"},
          {"landmarks", std::string(landmarks->name())},
          {"dlib_cascades", lp.dlib_cascades},
          {"face_detector", "dlib frontal (HOG), image scaled to " + std::to_string(detect_size) +
                                " px, upsampled " + std::to_string(upsample) + "x"},
          {"front_half_width_deg", bounds.front_half_width_deg},
          {"intrinsics", "default: focal = image width, principal point = centre"},
          {"per_face", per_face}};
}

const minder::eval::Registration kHeadpose{{
    "headpose",
    "--images DIR --pts DIR [--method dlib|lbf] [--model FILE] [--lbf-model FILE] [--front-deg 15] "
    "[--detect-size 1024] [--upsample 0] [--cascades 10]",
    {"images", "pts", "method", "model", "lbf-model", "front-deg", "detect-size", "upsample", "cascades"},
    {},
    run,
}};

}  // namespace
