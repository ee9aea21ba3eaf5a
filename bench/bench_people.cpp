// Laser people tracking: one scan through segmentation, leg rules and the person tracker, on a
// simulated room with four walkers, a table and two chairs, for each configured scanner; without
// odometry (as in the server) and with it (the scanner's pose given: free-space evidence on).
#include <minder/core/people/person_tracker.hpp>
#include <minder/eval/people/simulated_people.hpp>

#include <benchmark/benchmark.h>

#include <optional>

namespace {

namespace people = minder::core::people;

// Args: scanner 0 = the URG-04LX (682 beams, 10 Hz), 1 = the LMS200 (361 beams, 5 Hz); odometry
// 0 = none, 1 = the scanner's (standing) pose given with every scan.
void BM_PeopleTrackerScan(benchmark::State& state) {
  people::PeopleSceneParams p;
  p.laser = state.range(0) == 0 ? people::urg04lx() : people::lms200();
  const bool with_pose = state.range(1) != 0;
  p.duration_s = 30.0;
  const people::SimulatedPeopleScene scene(p);
  std::vector<people::PlanarScan> scans;
  for (int k = 0; k < scene.scans(); ++k) scans.push_back(scene.scan(k).scan);
  people::PersonTracker tracker;
  std::size_t k = 0;
  double t0 = 0.0;
  for (auto _ : state) {
    // The scene is replayed with times running on, so the tracker keeps its tracks.
    people::PlanarScan s = scans[k % scans.size()];
    if (k % scans.size() == 0 && k > 0) t0 += scans.back().t_s + 1.0 / p.laser.rate_hz;
    s.t_s += t0;
    tracker.update(s, with_pose ? std::optional<people::Pose2>(people::Pose2{}) : std::nullopt);
    benchmark::DoNotOptimize(tracker.tracks().data());
    ++k;
  }
  state.SetLabel(p.laser.name + (with_pose ? " odometry" : ""));
}
BENCHMARK(BM_PeopleTrackerScan)->ArgsProduct({{0, 1}, {0, 1}})->Unit(benchmark::kMicrosecond);

}  // namespace
