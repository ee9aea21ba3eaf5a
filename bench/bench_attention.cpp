// Attention: one dlib 68-point landmark fit (default 10 cascades) and one head-pose solve.
#include "scene.hpp"

#include <minder/core/attention/head_pose.hpp>
#include <minder/core/attention/landmark_detector.hpp>

#include <benchmark/benchmark.h>

#include <filesystem>

namespace {

using namespace minder;
namespace a = minder::core::attention;

void BM_LandmarksFit(benchmark::State& state) {
  const a::LandmarkParams p;
  if (!std::filesystem::exists(p.dlib_model)) {
    state.SkipWithError("dlib model not installed (libdlib-data)");
    return;
  }
  const auto fitter = a::create_landmark_detector(p);
  const auto scene = bench::make_scene(640, 1);
  cv::Mat grey;
  cv::cvtColor(scene.image, grey, cv::COLOR_BGR2GRAY);
  for (auto _ : state) benchmark::DoNotOptimize(fitter->fit(grey, scene.faces[0]));
}

void BM_HeadPose(benchmark::State& state) {
  const a::CameraIntrinsics k = a::default_intrinsics({640, 480});
  const a::Landmarks points = a::project_face({20.0, -5.0, 3.0}, {50.0, 0.0, 900.0}, k);
  for (auto _ : state) benchmark::DoNotOptimize(a::estimate_head_pose(points, k));
}

BENCHMARK(BM_LandmarksFit)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_HeadPose)->Unit(benchmark::kMicrosecond);

}  // namespace
