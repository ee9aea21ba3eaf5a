// Body appearance per frame: the colour binning of a frame, one model's search for its torso
// (core/people/body_finder.hpp), and describing and learning the torso under a face, on the
// simulated household's camera view (clothes, lighting) at 320 and 640 pixels wide.
#include <minder/core/people/body_appearance.hpp>
#include <minder/core/people/body_finder.hpp>
#include <minder/server/sim/clothing.hpp>
#include <minder/server/sim/scenarios.hpp>
#include <minder/server/sim/sim_frame_source.hpp>

#include <benchmark/benchmark.h>

#include <opencv2/imgproc.hpp>

#include "scene.hpp"

namespace {

namespace people = minder::core::people;
namespace sim = minder::server::sim;

struct HouseholdView {
  cv::Mat image;
  cv::Rect2f master_face;
};

// The household after 25 s with the head on the master; `width` scales the 320-pixel view.
HouseholdView household_view(int width) {
  sim::World w = sim::make_scenario("household", 1);
  while (w.time() < 25.0) w.step(0.1, 0.0, 0.0);
  const std::vector<cv::Mat> faces(w.people().size(), cv::Mat(64, 64, CV_8UC3, cv::Scalar(120, 150, 210)));
  const sim::CameraModel cam;
  const sim::Person& m = w.people()[0];
  const sim::HeadPose head{-w.bearing_to(m), 0.0};
  HouseholdView v{sim::render_view(w, head, cam, faces, sim::dress(w.people().size(), 1)), {}};
  if (const auto f = sim::project(w, head, m.x, m.y, sim::face_centre_height(m), cam)) {
    const auto side = static_cast<float>(sim::kFaceCropM * sim::kFaceBoxShareOfCrop * f->pixels_per_m);
    v.master_face = cv::Rect2f(static_cast<float>(f->u) - side / 2, static_cast<float>(f->v) - side / 2, side, side);
  }
  const double scale = width / static_cast<double>(cam.width);
  cv::resize(v.image, v.image, cv::Size(), scale, scale, cv::INTER_LINEAR);
  v.master_face = cv::Rect2f(v.master_face.x * scale, v.master_face.y * scale, v.master_face.width * scale,
                             v.master_face.height * scale);
  return v;
}

void BM_BodyBinColours(benchmark::State& state) {
  const auto v = household_view(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(people::bin_colours(v.image).bins.data);
}
BENCHMARK(BM_BodyBinColours)->Arg(320)->Arg(640)->Unit(benchmark::kMicrosecond);

void BM_BodyLearnUnderFace(benchmark::State& state) {
  const auto v = household_view(static_cast<int>(state.range(0)));
  const auto binned = people::bin_colours(v.image);
  people::BodyModel model;
  for (auto _ : state) benchmark::DoNotOptimize(model.learn(people::describe(binned, people::torso_box(v.master_face))));
}
BENCHMARK(BM_BodyLearnUnderFace)->Arg(320)->Arg(640)->Unit(benchmark::kMicrosecond);

// One model searched for in a frame (the face is gone): the stage's cost per person looked for.
void BM_BodyFind(benchmark::State& state) {
  const int width = static_cast<int>(state.range(0));
  const auto v = household_view(width);
  const auto binned = people::bin_colours(v.image);
  const auto model = people::describe(binned, people::torso_box(v.master_face));
  people::BodySearchParams search;
  search.min_face_px *= width / 320.0, search.max_face_px *= width / 320.0;
  std::size_t found = 0;
  for (auto _ : state) {
    const auto s = people::find_bodies(binned, model, people::CameraView{width, 48.8, 0.0}, search);
    found += s.size();
    benchmark::DoNotOptimize(s.data());
  }
  state.counters["sightings"] = benchmark::Counter(static_cast<double>(found), benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_BodyFind)->Arg(320)->Arg(640)->Unit(benchmark::kMicrosecond);

}  // namespace
