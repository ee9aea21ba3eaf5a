// Detection: the baseline Haar cascade and the fused detector on whole frames and in the
// tracker's search windows, at 320x240 and 640x480.
#include "scene.hpp"

#include <minder/core/detect/factory.hpp>

#include <benchmark/benchmark.h>

namespace {

using namespace minder;

void full_frame(benchmark::State& state, core::DetectorMethod method) {
  core::DetectorParams p;
  p.method = method;
  const auto detector = core::create_face_detector(p);
  const auto scene = bench::make_scene(static_cast<int>(state.range(0)), 1);
  for (auto _ : state) benchmark::DoNotOptimize(detector->detect(scene.image));
}

void BM_HaarFullFrame(benchmark::State& state) { full_frame(state, core::DetectorMethod::haar); }
void BM_FusedFullFrame(benchmark::State& state) { full_frame(state, core::DetectorMethod::fused); }

// The fused detector in one search window (2.2 x the face box), as between full-frame scans.
void BM_FusedRegion(benchmark::State& state) {
  const auto detector = core::create_face_detector(core::DetectorParams{});
  const auto scene = bench::make_scene(static_cast<int>(state.range(0)), 1);
  const cv::Rect2f f = scene.faces[0];
  const cv::Rect window = cv::Rect(cv::Rect2f(f.x - 0.6f * f.width, f.y - 0.6f * f.height, 2.2f * f.width,
                                              2.2f * f.height)) &
                          cv::Rect(0, 0, scene.image.cols, scene.image.rows);
  for (auto _ : state) benchmark::DoNotOptimize(detector->detect(scene.image, {window}));
}

BENCHMARK(BM_HaarFullFrame)->Arg(320)->Arg(640)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FusedFullFrame)->Arg(320)->Arg(640)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FusedRegion)->Arg(320)->Arg(640)->Unit(benchmark::kMillisecond);

}  // namespace
