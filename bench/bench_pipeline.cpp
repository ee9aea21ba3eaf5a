// The whole core as minderd builds it (build_pipeline on the default config: tracking,
// recognition with an empty gallery, attention) and one follow-controller step, per frame at
// 640x480 with 1 and 8 faces. `minder-eval pipeline` measures the same on real sequences.
#include "scene.hpp"

#include <minder/core/control/controller.hpp>
#include <minder/server/config/config.hpp>
#include <minder/server/pipeline_factory.hpp>

#include <benchmark/benchmark.h>

namespace {

using namespace minder;

void BM_Pipeline640(benchmark::State& state) {
  const int faces = static_cast<int>(state.range(0));
  const bench::Scene a = bench::make_scene(640, faces), b = bench::make_scene(640, faces, 8);
  server::PipelineServices services;
  core::Pipeline pipeline =
      server::build_pipeline(server::read_config(nlohmann::json::object()), services);
  std::uint64_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(pipeline.run({k, static_cast<double>(k) / 30.0, (k / 15) % 2 ? b.image : a.image}));
    ++k;
  }
}

void BM_ControllerStep(benchmark::State& state) {
  const auto controller = core::control::make_controller({});
  double t = 0.0;
  for (auto _ : state) {
    t += 1.0 / 30.0;
    benchmark::DoNotOptimize(controller->step({t, core::control::TargetView{350.0, 200.0, 640, 480, 120.0}, 2.0, 1.0}));
  }
}

BENCHMARK(BM_Pipeline640)->Arg(1)->Arg(8)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ControllerStep)->Unit(benchmark::kMicrosecond);

}  // namespace
