// Recognition: normalising one face crop and matching it against a 50-person gallery (DCV on
// LBP, the default), 5 samples each. The gallery is random texture: the cost of a match does
// not depend on what the faces look like.
#include "scene.hpp"

#include <minder/core/recognize/normalize.hpp>
#include <minder/core/recognize/recognizer.hpp>

#include <benchmark/benchmark.h>

namespace {

using namespace minder;
namespace rec = minder::core::recognize;

std::shared_ptr<const rec::Recognizer> gallery_of_50() {
  const rec::RecognizerParams params;
  cv::RNG rng(3);
  std::vector<rec::LabelledFace> faces;
  for (int person = 1; person <= 50; ++person) {
    cv::Mat base(params.normalize.size, CV_8UC1);
    rng.fill(base, cv::RNG::UNIFORM, 0, 256);
    cv::GaussianBlur(base, base, {0, 0}, 2.0);
    for (int s = 0; s < 5; ++s) {
      cv::Mat noise(base.size(), CV_8UC1);
      rng.fill(noise, cv::RNG::UNIFORM, 0, 20);
      faces.push_back({base + noise, person});
    }
  }
  return rec::Recognizer::train(params, faces);
}

void BM_RecognizeFace(benchmark::State& state) {
  static const auto model = gallery_of_50();
  const auto scene = bench::make_scene(640, 1);
  for (auto _ : state) {
    const cv::Mat crop = rec::normalize_face(scene.image, scene.faces[0], std::nullopt, model->normalize());
    benchmark::DoNotOptimize(model->predict(crop));
  }
}

BENCHMARK(BM_RecognizeFace)->Unit(benchmark::kMicrosecond);

}  // namespace
