// Tracking: one particle-filter step per face, and the tracking stage (schedule + detector +
// tracker) per frame at 640x480 with 1 and 8 faces, at full resolution and on a 320-wide copy.
#include "scene.hpp"

#include <minder/core/track/particle_filter.hpp>
#include <minder/core/track/tracking_stage.hpp>

#include <benchmark/benchmark.h>

namespace {

using namespace minder;

// Two frames a few pixels apart, alternated, so the filter has motion to follow.
void BM_ParticleFilterStep(benchmark::State& state) {
  const int width = static_cast<int>(state.range(0));
  const bench::Scene a = bench::make_scene(width, 1), b = bench::make_scene(width, 1, width / 80);
  const auto pf = core::track::make_particle_filter({}, 1);
  pf->reset(a.image, a.faces[0], 0.0);
  double t = 0.0;
  bool flip = false;
  for (auto _ : state) {
    t += 1.0 / 30.0;
    flip = !flip;
    benchmark::DoNotOptimize(pf->step(flip ? b.image : a.image, t, false));
  }
}

// Args: faces, working width (0 = full resolution).
void BM_TrackingStage640(benchmark::State& state) {
  const int faces = static_cast<int>(state.range(0));
  const bench::Scene a = bench::make_scene(640, faces), b = bench::make_scene(640, faces, 8);
  core::track::TrackingStageParams p;
  p.working_width = static_cast<int>(state.range(1));
  core::track::TrackingStage stage(p);
  std::uint64_t k = 0;
  for (auto _ : state) {
    core::FrameResult r;
    stage.process({k, static_cast<double>(k) / 30.0, (k / 15) % 2 ? b.image : a.image}, r);
    ++k;
    benchmark::DoNotOptimize(r.tracks);
  }
}

BENCHMARK(BM_ParticleFilterStep)->Arg(320)->Arg(640)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TrackingStage640)->Args({1, 0})->Args({1, 320})->Args({8, 0})->Args({8, 320})->Unit(benchmark::kMillisecond);

}  // namespace
