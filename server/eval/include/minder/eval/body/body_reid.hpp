// Re-identification by body appearance on the simulated household (`minder-eval body`).
//
// A scenario's world runs with the robot standing still; at each evaluated step the head camera
// is aimed at each person present in turn (pan off the person by a slow sway, so bodies are seen
// anywhere in the image), and the view is rendered with the scenario's clothes and light.
//   learning  (the first `learn_s`): every person whose whole face is in view, not hidden behind
//             a nearer person, has the torso below their ground-truth face box learned (a face
//             tracker's box); the learner decides what to take (core::people::BodyModel).
//   testing   (the rest): everyone is turned away from the robot (no face in view) and each
//             ready model is searched for in every view (core::people::find_bodies):
//               subject's torso in view (at least half inside the image, its centre not hidden):
//                 found on them (correct: the best sighting's centre on their body), on someone
//                 else (wrong), on the background, or missed; bearing error when correct;
//               subject out of view, someone else in view: any sighting there is a false one.
//             Confirmed: the first sighting whose clothes identify() as the subject's among
//             every ready model (what a person track may take as appearance evidence); counted
//             on the subject (confirmed_correct), on someone else, or with the subject absent.
//             And each visible torso (below its ground-truth face box) is compared with every
//             ready model: rank-1 is right when its own model is the most similar.
// No learning in the testing phase: the models must carry across the gap, as after an occlusion.
// Deterministic for a scenario and seed.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include <minder/core/people/body_finder.hpp>

namespace minder::eval {

struct BodyReidOptions {
  std::string scenario = "household";
  unsigned seed = 1;
  double duration_s = 60.0;
  double learn_s = 20.0;
  double step_s = 0.5;  // between evaluated views
  core::people::BodySearchParams search{};
  core::people::IdentifyParams identify{};
};

struct BodyReidCounts {
  std::size_t learned_views = 0;
  std::size_t trials = 0, correct = 0, wrong = 0, background = 0, missed = 0;
  std::size_t confirmed_correct = 0, confirmed_wrong = 0;
  std::size_t absent_trials = 0, absent_sightings = 0, absent_confirmed = 0;
  std::size_t rank_trials = 0, rank1 = 0;
  std::vector<double> bearing_error_deg;  // per correct find

  void add(const BodyReidCounts& other);
  [[nodiscard]] nlohmann::json summary() const;  // the rates (docs/body-appearance.md)
};

// `faces[i]` is drawn on person i (any face crops: the faces' boxes are ground truth here).
// Throws std::invalid_argument for an unknown scenario, or too few faces.
[[nodiscard]] BodyReidCounts run_body_reid(const BodyReidOptions& options, const std::vector<cv::Mat>& faces);

}  // namespace minder::eval
