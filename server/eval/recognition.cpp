// `minder-eval recognition`: closed- and open-set face recognition over a folder-per-subject
// dataset, with random seeded splits shared by every method (same --seed = same splits).
#include "command.hpp"
#include "face_dataset.hpp"

#include <minder/core/detect/factory.hpp>
#include <minder/core/recognize/recognizer.hpp>

#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <numeric>
#include <random>
#include <sstream>

namespace {

namespace rec = minder::core::recognize;
using Clock = std::chrono::steady_clock;

using minder::eval::Subject;

struct Stats {
  double mean = 0, min = 0, std = 0;
};

Stats stats(const std::vector<double>& v) {
  Stats s;
  if (v.empty()) return s;
  s.mean = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
  s.min = *std::min_element(v.begin(), v.end());
  double var = 0;
  for (double x : v) var += (x - s.mean) * (x - s.mean);
  s.std = std::sqrt(var / static_cast<double>(v.size()));
  return s;
}

double mean(const std::vector<double>& v) { return stats(v).mean; }

// Accepted-and-right rate of known probes at the score cut letting through at most 1% of the
// unknown probes. Scores are distance / T_nearest, the quantity the open-set decision uses.
double tar_at_far(std::vector<double> unknown, const std::vector<std::pair<double, bool>>& known,
                  double far) {
  std::sort(unknown.begin(), unknown.end());
  const auto allowed = static_cast<std::size_t>(std::floor(far * static_cast<double>(unknown.size())));
  // Accept scores strictly below the (allowed+1)-th smallest unknown score.
  const double cut = allowed < unknown.size() ? unknown[allowed] : INFINITY;
  std::size_t hits = 0;
  for (const auto& [score, right] : known) hits += right && score < cut ? 1 : 0;
  return known.empty() ? 0.0 : static_cast<double>(hits) / static_cast<double>(known.size());
}

cv::Size parse_size(const std::string& s) {
  int w = 0, h = 0;
  char x = 0;
  std::istringstream is(s);
  if (!(is >> w >> x >> h) || x != 'x' || w < 4 || h < 4)
    throw minder::eval::UsageError("--size expects WxH (at least 4x4), got '" + s + "'");
  return {w, h};
}

nlohmann::json run(const minder::eval::Args& args) {
  rec::RecognizerParams params;
  const auto method = rec::parse_method(args.str_or("method", "dcv"));
  if (!method) throw minder::eval::UsageError("--method must be dcv, eigen, fisher or lbph");
  params.method = *method;
  if (args.has("size")) params.normalize.size = parse_size(args.str("size"));
  if (args.has("lighting")) {
    const auto l = rec::parse_lighting(args.str("lighting"));
    if (!l) throw minder::eval::UsageError("--lighting must be none, equalize, clahe or tan_triggs");
    params.normalize.lighting = *l;
  }
  if (args.has("features")) {
    const auto f = rec::parse_feature_kind(args.str("features"));
    if (!f) throw minder::eval::UsageError("--features must be pixels or lbp");
    params.dcv.features = *f;
  }
  if (args.has("dcv-basis")) {
    const std::string b = args.str("dcv-basis");
    if (b != "eigen" && b != "gram_schmidt") throw minder::eval::UsageError("--dcv-basis must be eigen or gram_schmidt");
    params.dcv.basis = b == "eigen" ? rec::DcvBasis::eigen : rec::DcvBasis::gram_schmidt;
  }
  params.dcv.lbp.cell = static_cast<int>(args.integer_or("lbp-cell", params.dcv.lbp.cell));
  params.dcv.lbp.stride = static_cast<int>(args.integer_or("lbp-stride", params.dcv.lbp.stride));
  params.threshold.stranger_cost = args.number_or("stranger-cost", params.threshold.stranger_cost);
  params.threshold.class_weight = args.number_or("class-weight", params.threshold.class_weight);
  params.threshold.margin = args.number_or("margin", params.threshold.margin);
  std::unique_ptr<minder::core::FaceDetector> detector;
  if (args.has("detect")) {
    try {
      detector = minder::core::create_face_detector(minder::core::DetectorParams{});
    } catch (const std::invalid_argument& e) {
      throw minder::eval::UsageError(std::string("--detect: ") + e.what());
    }
  }
  // With --detect, faces are aligned by their eyes (dlib's 68 landmarks) unless --align none.
  const std::string align = args.str_or("align", detector ? "eyes" : "none");
  if (align != "eyes" && align != "none") throw minder::eval::UsageError("--align must be eyes or none");
  if (align == "eyes" && !detector) throw minder::eval::UsageError("--align eyes needs --detect");
  std::unique_ptr<minder::core::attention::LandmarkDetector> landmarks;
  if (align == "eyes") landmarks = minder::core::attention::create_landmark_detector({});
  const auto k = static_cast<std::size_t>(args.integer("train-per-class"));
  const auto splits = args.integer_or("splits", 5);
  const auto seed = static_cast<std::uint64_t>(args.integer_or("seed", 1));
  const auto unknown_classes = static_cast<std::size_t>(args.integer_or("unknown-classes", 0));
  if (k < 1 || splits < 1) throw minder::eval::UsageError("--train-per-class and --splits must be >= 1");

  std::size_t undetected = 0;
  const auto subjects =
      minder::eval::load_dataset(args.str("dataset"), params.normalize, detector.get(), undetected, landmarks.get());
  if (subjects.size() < unknown_classes + 2)
    throw minder::eval::UsageError("dataset has " + std::to_string(subjects.size()) +
                                   " subjects, too few for --unknown-classes " + std::to_string(unknown_classes));
  for (const auto& s : subjects)
    if (s.faces.size() <= k)
      throw minder::eval::UsageError("subject " + s.name + " has " + std::to_string(s.faces.size()) +
                                     " images, needs more than --train-per-class");

  std::mt19937_64 rng(seed);
  std::vector<double> rank1, train_ms, rejection, accept, tar;
  double predict_us_total = 0;
  std::size_t predictions = 0;
  for (long long split = 0; split < splits; ++split) {
    // The draws depend only on the seed, never on the method, so methods share splits.
    std::vector<std::size_t> order(subjects.size());
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), rng);
    std::vector<bool> unknown(subjects.size(), false);
    for (std::size_t i = 0; i < unknown_classes; ++i) unknown[order[i]] = true;
    std::vector<rec::LabelledFace> train;
    std::vector<rec::LabelledFace> known_probes, unknown_probes;
    for (std::size_t c = 0; c < subjects.size(); ++c) {
      std::vector<std::size_t> idx(subjects[c].faces.size());
      std::iota(idx.begin(), idx.end(), 0);
      std::shuffle(idx.begin(), idx.end(), rng);
      for (std::size_t j = 0; j < idx.size(); ++j) {
        rec::LabelledFace f{subjects[c].faces[idx[j]], static_cast<int>(c)};
        if (unknown[c]) unknown_probes.push_back(f);
        else (j < k ? train : known_probes).push_back(f);
      }
    }
    const auto t0 = Clock::now();
    const auto model = rec::Recognizer::train(params, train);
    train_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());

    std::size_t right = 0, accepted_right = 0, rejected = 0;
    std::vector<std::pair<double, bool>> known_scores;
    std::vector<double> unknown_scores;
    const auto t1 = Clock::now();
    for (const auto& p : known_probes) {
      const auto m = model->predict(p.face);
      right += m.nearest == p.label ? 1 : 0;
      accepted_right += m.label == p.label ? 1 : 0;
      known_scores.emplace_back(m.score(), m.nearest == p.label);
    }
    for (const auto& p : unknown_probes) {
      const auto m = model->predict(p.face);
      rejected += m.label ? 0 : 1;
      unknown_scores.push_back(m.score());
    }
    predict_us_total += std::chrono::duration<double, std::micro>(Clock::now() - t1).count();
    predictions += known_probes.size() + unknown_probes.size();

    rank1.push_back(static_cast<double>(right) / static_cast<double>(known_probes.size()));
    accept.push_back(static_cast<double>(accepted_right) / static_cast<double>(known_probes.size()));
    if (!unknown_probes.empty()) {
      rejection.push_back(static_cast<double>(rejected) / static_cast<double>(unknown_probes.size()));
      tar.push_back(tar_at_far(unknown_scores, known_scores, 0.01));
    }
    std::cerr << "split " << split + 1 << "/" << splits << ": rank1 " << rank1.back() << ", train "
              << train_ms.back() << " ms" << (rejection.empty() ? "" : ", rejection " + std::to_string(rejection.back()))
              << ", accepted right " << accept.back() << "\n";
  }

  const Stats r = stats(rank1);
  nlohmann::json out{{"method", std::string(rec::to_string(params.method))},
                     {"dataset", args.str("dataset")},
                     {"classes", subjects.size() - unknown_classes},
                     {"train_per_class", k},
                     {"splits", splits},
                     {"seed", seed},
                     {"size", std::to_string(params.normalize.size.width) + "x" + std::to_string(params.normalize.size.height)},
                     {"lighting", std::string(rec::to_string(params.normalize.lighting))},
                     {"rank1_mean", r.mean},
                     {"rank1_min", r.min},
                     {"rank1_std", r.std},
                     {"train_ms_mean", mean(train_ms)},
                     {"predict_us_mean", predict_us_total / static_cast<double>(std::max<std::size_t>(predictions, 1))}};
  if (detector)
    out["detect"] = {{"detector", std::string(detector->name())}, {"images_without_face", undetected}, {"align", align}};
  if (unknown_classes > 0)
    out["open_set"] = {{"unknown_classes", unknown_classes},
                       {"unknown_rejection_rate", mean(rejection)},
                       {"known_correct_accept_rate", mean(accept)},
                       {"tar_at_far_1pct", mean(tar)}};
  return out;
}

const minder::eval::Registration kRecognition{{
    "recognition",
    "--dataset DIR --train-per-class K [--splits S] [--seed N] [--method dcv|eigen|fisher|lbph] "
    "[--unknown-classes U] [--size WxH] [--lighting none|equalize|clahe|tan_triggs] "
    "[--features pixels|lbp] [--dcv-basis eigen|gram_schmidt] [--lbp-cell PX] [--lbp-stride PX] [--stranger-cost X] [--class-weight W] [--margin M] "
    "[--detect] [--align eyes|none]",
    {"dataset", "train-per-class", "splits", "seed", "method", "unknown-classes", "size", "lighting",
     "features", "lbp-cell", "lbp-stride", "stranger-cost", "class-weight", "margin", "dcv-basis", "align"},
    {"detect"},
    run,
}};

}  // namespace
