// One open-set recognition split of `minder-eval recognition`: train on the enrolled faces (and
// a background cohort), then score every known and unknown probe. Pure apart from timing;
// thread-compatible.
#pragma once

#include <minder/core/recognize/recognizer.hpp>

#include <cstddef>
#include <vector>

namespace minder::eval {

struct SplitFaces {
  std::vector<core::recognize::LabelledFace> train;         // enrolled people's samples
  std::vector<core::recognize::LabelledFace> background;    // people nobody enrolled, by person
  std::vector<core::recognize::LabelledFace> known_probes;  // enrolled people's other photos
  std::vector<cv::Mat> unknown_probes;                      // people neither enrolled nor in the background
};

struct SplitResult {
  double rank1 = 0;              // known probes whose nearest enrolled person is right
  double accepted_right = 0;     // known probes accepted as the right person
  double rejection = 0;          // unknown probes refused (0 without unknown probes)
  double tar_at_far_1pct = 0;    // known probes right at the score cut passing 1% of unknowns
  double train_ms = 0;
  double predict_us_total = 0;
  std::size_t predictions = 0;
};

[[nodiscard]] SplitResult run_split(const core::recognize::RecognizerParams& params, const SplitFaces& faces);

// Accepted-and-right rate of known probes at the score cut letting through at most `far` of the
// unknown probes. Scores are distance / T_nearest (infinite for a probe nearer to the background).
[[nodiscard]] double tar_at_far(std::vector<double> unknown, const std::vector<std::pair<double, bool>>& known, double far);

}  // namespace minder::eval
