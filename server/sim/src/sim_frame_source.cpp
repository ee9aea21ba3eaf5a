#include <minder/server/sim/sim_frame_source.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <random>
#include <stdexcept>
#include <tuple>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>

#include <minder/core/detect/factory.hpp>

namespace minder::server::sim {
namespace {

constexpr double kRad = std::numbers::pi / 180.0;
constexpr double kShoulderM = 0.44;

}  // namespace

Silhouette silhouette(const Person& p, const Projection& face) {
  const double u = face.u, v = face.v, ppm = face.pixels_per_m;
  const int fs = std::max(2, static_cast<int>(kFaceCropM * ppm));
  const int shoulder = static_cast<int>(kShoulderM * ppm);
  return {cv::Rect(static_cast<int>(u - fs / 2.0), static_cast<int>(v - fs / 2.0), fs, fs),
          cv::Rect(static_cast<int>(u - shoulder / 2.0), static_cast<int>(v + fs / 2.0), shoulder,
                   static_cast<int>(p.height_m * ppm))};
}

std::vector<cv::Mat> load_face_crops(const std::string& dir) {
  cv::CascadeClassifier cascade("/usr/share/opencv4/haarcascades/haarcascade_frontalface_default.xml");
  cv::CascadeClassifier verify("/usr/share/opencv4/haarcascades/haarcascade_frontalface_alt2.xml");
  if (cascade.empty() || verify.empty()) throw std::runtime_error("sim: the Haar face cascades are not installed");
  std::vector<std::filesystem::path> files;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec))
    if (e.path().extension() == ".jpg" || e.path().extension() == ".png") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  std::vector<cv::Mat> crops;
  for (const auto& f : files) {
    cv::Mat img = cv::imread(f.string(), cv::IMREAD_COLOR);
    if (img.empty()) continue;
    // Detection at a bounded size keeps start-up quick; the crops need no more resolution.
    if (const double scale = 640.0 / std::max(img.cols, img.rows); scale < 1.0)
      cv::resize(img, img, cv::Size(), scale, scale, cv::INTER_AREA);
    cv::Mat grey;
    cv::cvtColor(img, grey, cv::COLOR_BGR2GRAY);
    std::vector<cv::Rect> faces;
    cascade.detectMultiScale(grey, faces, 1.1, 6, 0, cv::Size(48, 48));
    // The cascade runs in parallel and returns its faces in no fixed order; sorted, a seed casts
    // the same faces on every run.
    std::sort(faces.begin(), faces.end(),
              [](const cv::Rect& a, const cv::Rect& b) { return std::tie(a.y, a.x, a.width) < std::tie(b.y, b.x, b.width); });
    for (const auto& r : faces) {
      // A margin around the detector's box keeps hair and chin, so the face stays detectable small.
      const int m = r.width / 4;
      const cv::Rect box = cv::Rect(r.x - m, r.y - m, r.width + 2 * m, r.height + 2 * m) & cv::Rect(0, 0, img.cols, img.rows);
      if (box.width != box.height) continue;
      // A second cascade must agree on the crop at a small size: false positives of the first
      // would be faces nobody can detect, true faces must stay detectable far away.
      cv::Mat small;
      cv::resize(grey(box), small, cv::Size(64, 64), 0, 0, cv::INTER_AREA);
      std::vector<cv::Rect> again;
      verify.detectMultiScale(small, again, 1.1, 3, 0, cv::Size(28, 28));
      if (again.size() == 1) crops.push_back(img(box).clone());
    }
  }
  if (crops.empty()) throw std::runtime_error("sim: no face found in " + dir);
  return crops;
}

std::vector<cv::Mat> detectable_faces(std::vector<cv::Mat> crops, const CameraModel& camera) {
  const auto detector = core::create_face_detector(core::DetectorParams{});
  std::erase_if(crops, [&](const cv::Mat& face) {
    for (const double d : {0.9, 1.2}) {
      const StandingView v = standing_view(face, 1.75, d, 0.0, camera);
      const auto found = detector->detect(v.image);
      if (found.size() != 1 || (found[0].box & v.face).area() < 0.3 * v.face.area()) return true;
    }
    return false;
  });
  return crops;
}

SimFrameSource::SimFrameSource(SimRobot& robot, SimCameraParams params, AfterStep after_step)
    : robot_(robot), params_(std::move(params)), after_step_(std::move(after_step)) {
  std::vector<cv::Mat> crops = detectable_faces(load_face_crops(params_.face_dir), params_.camera);
  if (crops.size() <= robot_.world().people().size())
    throw std::runtime_error("sim: too few detectable faces in " + params_.face_dir + " for the scenario's people");
  std::mt19937 rng(params_.seed);
  std::shuffle(crops.begin(), crops.end(), rng);
  const std::size_t n = robot_.world().people().size();
  for (std::size_t i = 0; i < n; ++i) faces_.push_back(crops[i % crops.size()]);
  for (std::size_t i = n; i < crops.size(); ++i) unworn_.push_back(crops[i]);
  wardrobe_ = dress(n, params_.seed);
}

const cv::Mat& SimFrameSource::face_of(std::size_t person) const { return faces_.at(person); }

std::optional<core::Frame> SimFrameSource::next() {
  robot_.step(1.0 / params_.fps);
  if (after_step_) after_step_();
  return core::Frame{seq_++, robot_.world().time(), render()};
}

cv::Mat SimFrameSource::render() const { return render_view(robot_.world(), robot_.head(), params_.camera, faces_, wardrobe_);
}

cv::Mat render_view(const World& w, const HeadPose& head, const CameraModel& cam, const std::vector<cv::Mat>& faces,
                    const Wardrobe& wardrobe) {
  cv::Mat img(cam.height, cam.width, CV_8UC3);
  // Floor below the horizon, wall above; the horizon moves with the tilt.
  const double focal = cam.width / 2.0 / std::tan(cam.hfov_deg / 2.0 * kRad);
  const int horizon = std::clamp(static_cast<int>(cam.height / 2.0 + focal * std::tan(head.tilt_deg * kRad)), 0, cam.height);
  img.rowRange(0, horizon).setTo(cv::Scalar(170, 180, 185));
  img.rowRange(horizon, cam.height).setTo(cv::Scalar(95, 110, 125));
  // Far to near, so nearer people hide farther ones.
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < w.people().size(); ++i)
    if (w.present(w.people()[i])) order.push_back(i);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return w.distance_to(w.people()[a]) > w.distance_to(w.people()[b]);
  });
  for (const std::size_t i : order) {
    const Person& p = w.people()[i];
    const auto face = project(w, head, p.x, p.y, face_centre_height(p), cam);
    if (!face || face->depth_m < 0.2) continue;
    const double u = face->u, v = face->v;
    const Silhouette drawn = silhouette(p, *face);
    const int fs = drawn.head.width;
    draw_body(img, drawn.body, p, face->pixels_per_m, wardrobe.outfits.at(i), wardrobe.light.at(p.x, p.y));
    const cv::Rect head_box = drawn.head;
    const double toward = std::atan2(w.robot().y - p.y, w.robot().x - p.x) / kRad;
    double off = std::fmod(std::abs(p.facing_deg - toward) + 360.0, 360.0);
    off = std::min(off, 360.0 - off);
    const cv::Rect clip = head_box & cv::Rect(0, 0, cam.width, cam.height);
    if (clip.empty() || head_box.width > 4 * cam.width) continue;
    if (off > 100.0) {
      cv::ellipse(img, cv::Point(static_cast<int>(u), static_cast<int>(v)), cv::Size(fs * 2 / 5, fs / 2), 0, 0, 360,
                  cv::Scalar(30, 40, 55), cv::FILLED);
      continue;
    }
    cv::Mat scaled;
    cv::resize(faces.at(i), scaled, head_box.size(), 0, 0, cv::INTER_AREA);
    scaled(cv::Rect(clip.x - head_box.x, clip.y - head_box.y, clip.width, clip.height)).copyTo(img(clip));
  }
  return img;
}

StandingView standing_view(const cv::Mat& face, double height_m, double distance_m, double side_m,
                           const CameraModel& camera) {
  Person p;
  p.x = distance_m + WorldParams{}.robot_half_m + p.radius_m, p.y = side_m, p.height_m = height_m;
  const World w(WorldParams{}, Pose{0.0, 0.0, 0.0}, {p});
  const HeadPose head{0.0, std::atan2(face_centre_height(p) - w.params().camera_height_m, p.x) / kRad};
  StandingView v{render_view(w, head, camera, {face}, Wardrobe{{Outfit{}}, RoomLight{}}), {}};
  if (const auto f = project(w, head, p.x, p.y, face_centre_height(p), camera)) {
    const float side = static_cast<float>(kFaceCropM * kFaceBoxShareOfCrop * f->pixels_per_m);
    v.face = cv::Rect2f(static_cast<float>(f->u) - side / 2, static_cast<float>(f->v) - side / 2, side, side);
  }
  return v;
}

}  // namespace minder::server::sim
