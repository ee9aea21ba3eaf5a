#include <minder/eval/open_set_split.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace minder::eval {

namespace {

namespace rec = core::recognize;
using Clock = std::chrono::steady_clock;

double rate(std::size_t n, std::size_t of) { return of == 0 ? 0.0 : static_cast<double>(n) / static_cast<double>(of); }

// What the open-set decision orders probes by: a probe nearer to the background is refused at any
// cut.
double open_set_score(const rec::Match& m) {
  return m.nearer_background() ? std::numeric_limits<double>::infinity() : m.score();
}

}  // namespace

double tar_at_far(std::vector<double> unknown, const std::vector<std::pair<double, bool>>& known, double far) {
  std::sort(unknown.begin(), unknown.end());
  const auto allowed = static_cast<std::size_t>(std::floor(far * static_cast<double>(unknown.size())));
  // Accept scores strictly below the (allowed+1)-th smallest unknown score.
  const double cut = allowed < unknown.size() ? unknown[allowed] : INFINITY;
  std::size_t hits = 0;
  for (const auto& [score, right] : known) hits += right && score < cut ? 1 : 0;
  return rate(hits, known.size());
}

SplitResult run_split(const rec::RecognizerParams& params, const SplitFaces& faces) {
  SplitResult r;
  const auto t0 = Clock::now();
  const auto model = rec::Recognizer::train(params, faces.train, faces.background);
  r.train_ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();

  std::size_t right = 0, accepted_right = 0, rejected = 0;
  std::vector<std::pair<double, bool>> known_scores;
  std::vector<double> unknown_scores;
  const auto t1 = Clock::now();
  for (const auto& p : faces.known_probes) {
    const auto m = model->predict(p.face);
    right += m.nearest == p.label ? 1 : 0;
    accepted_right += m.label == p.label ? 1 : 0;
    known_scores.emplace_back(open_set_score(m), m.nearest == p.label);
  }
  for (const auto& p : faces.unknown_probes) {
    const auto m = model->predict(p);
    rejected += m.label ? 0 : 1;
    unknown_scores.push_back(open_set_score(m));
  }
  r.predict_us_total = std::chrono::duration<double, std::micro>(Clock::now() - t1).count();
  r.predictions = faces.known_probes.size() + faces.unknown_probes.size();
  r.rank1 = rate(right, faces.known_probes.size());
  r.accepted_right = rate(accepted_right, faces.known_probes.size());
  r.rejection = rate(rejected, faces.unknown_probes.size());
  if (!faces.unknown_probes.empty()) r.tar_at_far_1pct = tar_at_far(unknown_scores, known_scores, 0.01);
  return r;
}

}  // namespace minder::eval
