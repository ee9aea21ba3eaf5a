#include <minder/eval/attention/baseline_pose.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

namespace minder::core::attention {
namespace {

constexpr double kMinSpread = 1e-3;
constexpr double kThresholdQuantile = 0.95;

double side_expectation(const Landmarks& pts, const std::array<int, kSideCount>& side, double sign, double iod) {
  const cv::Point2f nose = pts[kNoseTip];
  std::vector<double> x, p(kSideCount, 1.0 / kSideCount);
  x.reserve(kSideCount);
  for (int i : side) x.push_back(sign * (nose.x - pts[static_cast<std::size_t>(i)].x) / iod);
  return expected_value(x, p);
}

double distance(const BaselineFeatures& f, const BaselineModel& m) {
  const double de = (f.expected_pose - m.mean.expected_pose) / m.spread.expected_pose;
  const double dg = (f.eye_nose - m.mean.eye_nose) / m.spread.eye_nose;
  return std::sqrt(0.5 * (de * de + dg * dg));
}

}  // namespace

double expected_value(const std::vector<double>& x, const std::vector<double>& p) {
  if (x.size() != p.size()) throw std::invalid_argument("expected_value: x and p differ in size");
  double e = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) e += x[i] * p[i];
  return e;
}

BaselineFeatures baseline_features(const Landmarks& pts) {
  const double iod = std::max(inter_ocular(pts), 1e-6);
  // Left-side points lie left of the nose (positive nose.x - x), right-side points right of it.
  const double el = side_expectation(pts, kLeftSide, 1.0, iod);
  const double er = side_expectation(pts, kRightSide, -1.0, iod);
  const cv::Point2f nose = pts[kNoseTip];
  const double dl = cv::norm(eye_centre(pts, kLeftEyeFirst) - nose);
  const double dr = cv::norm(eye_centre(pts, kRightEyeFirst) - nose);
  BaselineFeatures f;
  f.expected_pose = (el + er) > 1e-9 ? (el - er) / (el + er) : 0.0;
  f.eye_nose = (dl + dr) > 1e-9 ? (dl - dr) / (dl + dr) : 0.0;
  return f;
}

BaselineModels train_baseline(const std::vector<std::pair<Landmarks, PoseClass>>& samples) {
  std::array<std::vector<BaselineFeatures>, 3> by_class;
  for (const auto& [pts, c] : samples) by_class[static_cast<std::size_t>(c)].push_back(baseline_features(pts));
  BaselineModels out;
  for (std::size_t c = 0; c < 3; ++c) {
    const auto& fs = by_class[c];
    if (fs.size() < 2) throw std::invalid_argument("train_baseline: every pose class needs two samples");
    BaselineModel& m = out.models[c];
    for (const auto& f : fs) {
      m.mean.expected_pose += f.expected_pose / static_cast<double>(fs.size());
      m.mean.eye_nose += f.eye_nose / static_cast<double>(fs.size());
    }
    double ve = 0.0, vg = 0.0;
    for (const auto& f : fs) {
      ve += std::pow(f.expected_pose - m.mean.expected_pose, 2);
      vg += std::pow(f.eye_nose - m.mean.eye_nose, 2);
    }
    const double n1 = static_cast<double>(fs.size() - 1);
    m.spread.expected_pose = std::max(std::sqrt(ve / n1), kMinSpread);
    m.spread.eye_nose = std::max(std::sqrt(vg / n1), kMinSpread);
    std::vector<double> d;
    d.reserve(fs.size());
    for (const auto& f : fs) d.push_back(distance(f, m));
    std::sort(d.begin(), d.end());
    m.threshold = d[std::min(d.size() - 1, static_cast<std::size_t>(kThresholdQuantile * static_cast<double>(d.size())))];
  }
  return out;
}

BaselineModels default_baseline_models(const PoseClassBounds& bounds, std::uint32_t seed) {
  constexpr int kSamples = 1500;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> yaw(-60.0, 60.0), pitch(-15.0, 15.0), roll(-10.0, 10.0),
      scale(0.96, 1.04);
  std::normal_distribution<double> shape(0.0, 1.5), pixel(0.0, 1.0);
  const CameraIntrinsics k{640.0, 640.0, 320.0, 240.0};
  const cv::Vec3d position(0.0, 0.0, 640.0);  // inter-ocular distance of about 90 px
  std::vector<std::pair<Landmarks, PoseClass>> samples;
  samples.reserve(kSamples);
  for (int s = 0; s < kSamples; ++s) {
    auto model = face_model();
    const double sx = scale(rng), sy = scale(rng), sz = scale(rng);
    for (auto& p : model) {
      p.x = static_cast<float>(p.x * sx + shape(rng));
      p.y = static_cast<float>(p.y * sy + shape(rng));
      p.z = static_cast<float>(p.z * sz + shape(rng));
    }
    const PoseAngles a{yaw(rng), pitch(rng), roll(rng)};
    Landmarks pts = project_face(model, a, position, k);
    for (auto& p : pts) p += cv::Point2f(static_cast<float>(pixel(rng)), static_cast<float>(pixel(rng)));
    samples.emplace_back(pts, classify_yaw(a.yaw_deg, bounds));
  }
  return train_baseline(samples);
}

BaselineResult classify_baseline(const BaselineFeatures& f, const BaselineModels& models) {
  BaselineResult best;
  best.distance = std::numeric_limits<double>::infinity();
  for (std::size_t c = 0; c < 3; ++c) {
    const double d = distance(f, models.models[c]);
    if (d < best.distance) {
      best.pose_class = static_cast<PoseClass>(c);
      best.distance = d;
      best.within_threshold = d <= models.models[c].threshold;
    }
  }
  return best;
}

}  // namespace minder::core::attention
