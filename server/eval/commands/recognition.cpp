// `minder-eval recognition`: closed- and open-set face recognition over a folder-per-subject
// dataset, with random seeded splits shared by every method (same --seed = same splits).
#include <minder/eval/command.hpp>
#include <minder/eval/face_dataset.hpp>
#include <minder/eval/open_set_split.hpp>

#include <minder/core/detect/factory.hpp>
#include <minder/core/recognize/cohort.hpp>
#include <minder/core/recognize/recognizer.hpp>

#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <numeric>
#include <random>
#include <sstream>

namespace {

namespace rec = minder::core::recognize;

using minder::eval::SplitResult;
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

cv::Size parse_size(const std::string& s) {
  int w = 0, h = 0;
  char x = 0;
  std::istringstream is(s);
  if (!(is >> w >> x >> h) || x != 'x' || w < 4 || h < 4)
    throw minder::eval::UsageError("--size expects WxH (at least 4x4), got '" + s + "'");
  return {w, h};
}

// --gallery-sizes 1,2,3: positive sizes in the order given.
std::vector<std::size_t> parse_sizes(const std::string& s) {
  std::vector<std::size_t> out;
  std::istringstream is(s);
  std::string item;
  while (std::getline(is, item, ',')) {
    std::size_t used = 0;
    long long v = 0;
    try {
      v = std::stoll(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != item.size() || v < 1) throw minder::eval::UsageError("--gallery-sizes expects positive integers, got '" + s + "'");
    out.push_back(static_cast<std::size_t>(v));
  }
  if (out.empty()) throw minder::eval::UsageError("--gallery-sizes expects positive integers, got '" + s + "'");
  return out;
}

// Who plays which part in a split, by position in the shuffled order of the dataset's people:
// `enrolled` people, then `seen` people whose first K photos join the background (strangers the
// robot has seen), then everyone else unknown. `unknown_first` puts the unknown people first
// (the classic --unknown-classes draw).
struct Roles {
  std::size_t enrolled = 0;
  std::size_t seen = 0;
  bool unknown_first = false;
};

minder::eval::SplitFaces draw_split(const std::vector<Subject>& subjects, const Roles& roles, std::size_t k,
                                    const std::vector<cv::Mat>& strangers, const std::vector<rec::LabelledFace>& cohort,
                                    std::mt19937_64& rng) {
  std::vector<std::size_t> order(subjects.size());
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), rng);
  enum class Part { enrolled, seen, unknown };
  std::vector<Part> part(subjects.size(), Part::unknown);
  const std::size_t unknown = subjects.size() - roles.enrolled - roles.seen;
  for (std::size_t i = 0; i < subjects.size(); ++i) {
    const std::size_t pos = roles.unknown_first ? (i + subjects.size() - unknown) % subjects.size() : i;
    part[order[i]] = pos < roles.enrolled ? Part::enrolled : pos < roles.enrolled + roles.seen ? Part::seen : Part::unknown;
  }
  minder::eval::SplitFaces out;
  for (std::size_t c = 0; c < subjects.size(); ++c) {
    std::vector<std::size_t> idx(subjects[c].faces.size());
    std::iota(idx.begin(), idx.end(), 0);
    std::shuffle(idx.begin(), idx.end(), rng);
    for (std::size_t j = 0; j < idx.size(); ++j) {
      rec::LabelledFace f{subjects[c].faces[idx[j]], static_cast<int>(c)};
      switch (part[c]) {
        case Part::enrolled: (j < k ? out.train : out.known_probes).push_back(f); break;
        case Part::seen: if (j < k) out.background.push_back(f); break;
        case Part::unknown: out.unknown_probes.push_back(f.face); break;
      }
    }
  }
  // Cohort faces are one person each; their labels only need to differ from one another.
  for (const auto& c : cohort) out.background.push_back({c.face, static_cast<int>(subjects.size()) + c.label});
  out.unknown_probes.insert(out.unknown_probes.end(), strangers.begin(), strangers.end());
  return out;
}

void report_progress(long long split, long long splits, const SplitResult& r, const std::string& what) {
  std::cerr << (what.empty() ? "" : what + ", ") << "split " << split + 1 << "/" << splits << ": rank1 " << r.rank1
            << ", train " << r.train_ms << " ms, rejection " << r.rejection << ", accepted right " << r.accepted_right
            << "\n";
}

nlohmann::json summary(const std::vector<SplitResult>& results) {
  std::vector<double> rank1, accept, rejection, tar, train_ms;
  double predict_us = 0;
  std::size_t predictions = 0;
  for (const auto& r : results) {
    rank1.push_back(r.rank1);
    accept.push_back(r.accepted_right);
    rejection.push_back(r.rejection);
    tar.push_back(r.tar_at_far_1pct);
    train_ms.push_back(r.train_ms);
    predict_us += r.predict_us_total;
    predictions += r.predictions;
  }
  const Stats r = stats(rank1);
  return {{"rank1", r.mean},
          {"rank1_mean", r.mean},
          {"rank1_min", r.min},
          {"rank1_std", r.std},
          {"unknown_rejection_rate", mean(rejection)},
          {"unknown_rejection_min", stats(rejection).min},
          {"known_correct_accept_rate", mean(accept)},
          {"known_correct_accept_min", stats(accept).min},
          {"tar_at_far_1pct", mean(tar)},
          {"train_ms_mean", mean(train_ms)},
          {"predict_us_mean", predict_us / static_cast<double>(std::max<std::size_t>(predictions, 1))}};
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
  params.threshold.max_stranger_accept = args.number_or("max-stranger-accept", params.threshold.max_stranger_accept);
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
  auto subjects =
      minder::eval::load_dataset(args.str("dataset"), params.normalize, detector.get(), undetected, landmarks.get());
  // With a detector some photos give no face: a subject left with too few to enrol and probe is
  // dropped (and counted) rather than failing the run; without one every photo counts.
  std::size_t dropped = 0;
  for (const auto& s : subjects)
    if (s.faces.size() <= k && !detector)
      throw minder::eval::UsageError("subject " + s.name + " has " + std::to_string(s.faces.size()) +
                                     " images, needs more than --train-per-class");
  dropped = static_cast<std::size_t>(std::erase_if(subjects, [&](const Subject& s) { return s.faces.size() <= k; }));
  if (subjects.empty()) throw minder::eval::UsageError("no subject has more than --train-per-class faces");

  std::vector<cv::Mat> strangers;
  if (args.has("strangers"))
    strangers = minder::eval::load_faces(args.str("strangers"), params.normalize, detector.get(), undetected, landmarks.get());
  // The cohort is read as the server reads it: stored crops, normalised whole.
  std::vector<rec::LabelledFace> cohort;
  if (args.has("cohort")) {
    try {
      cohort = rec::cohort_background(
          rec::read_face_cohort(args.str("cohort"), static_cast<std::size_t>(args.integer_or("cohort-first", 1000000))),
          params.normalize);
    } catch (const std::runtime_error& e) {
      throw minder::eval::UsageError(std::string("--cohort: ") + e.what());
    }
  }
  const auto seen = static_cast<std::size_t>(args.integer_or("seen-strangers", 0));

  nlohmann::json out{{"method", std::string(rec::to_string(params.method))},
                     {"dataset", args.str("dataset")},
                     {"train_per_class", k},
                     {"splits", splits},
                     {"seed", seed},
                     {"size", std::to_string(params.normalize.size.width) + "x" + std::to_string(params.normalize.size.height)},
                     {"lighting", std::string(rec::to_string(params.normalize.lighting))},
                     {"strangers", strangers.size()},
                     {"cohort", cohort.size()},
                     {"seen_strangers", seen}};
  if (detector)
    out["detect"] = {{"detector", std::string(detector->name())},
                     {"images_without_face", undetected},
                     {"subjects_with_too_few_faces", dropped},
                     {"align", align}};

  if (args.has("gallery-sizes")) {
    out["rows"] = nlohmann::json::array();
    for (const std::size_t g : parse_sizes(args.str("gallery-sizes"))) {
      if (g + seen >= subjects.size() && strangers.empty()) {
        std::cerr << "gallery size " << g << ": skipped, the dataset has no one left to be unknown\n";
        continue;
      }
      if (g + seen > subjects.size()) {
        std::cerr << "gallery size " << g << ": skipped, the dataset has only " << subjects.size() << " people\n";
        continue;
      }
      // One random stream per size: the draws depend on the seed and the size only.
      std::mt19937_64 rng(seed * 1000003u + g);
      std::vector<SplitResult> results;
      for (long long split = 0; split < splits; ++split) {
        results.push_back(run_split(params, draw_split(subjects, Roles{g, seen, false}, k, strangers, cohort, rng)));
        report_progress(split, splits, results.back(), "size " + std::to_string(g));
      }
      nlohmann::json row = summary(results);
      row["gallery_size"] = g;
      row["unknown_people"] = subjects.size() - g - seen;
      out["rows"].push_back(row);
    }
    return out;
  }

  // The classic protocol: U unknown people, everyone else enrolled.
  if (subjects.size() < unknown_classes + 2 && cohort.empty())
    throw minder::eval::UsageError("dataset has " + std::to_string(subjects.size()) +
                                   " subjects, too few for --unknown-classes " + std::to_string(unknown_classes));
  std::mt19937_64 rng(seed);
  std::vector<SplitResult> results;
  for (long long split = 0; split < splits; ++split) {
    results.push_back(run_split(params, draw_split(subjects, Roles{subjects.size() - unknown_classes, 0, true}, k,
                                                   strangers, cohort, rng)));
    report_progress(split, splits, results.back(), "");
  }
  const nlohmann::json row = summary(results);
  out["classes"] = subjects.size() - unknown_classes;
  for (const char* key : {"rank1_mean", "rank1_min", "rank1_std", "train_ms_mean", "predict_us_mean"}) out[key] = row[key];
  if (unknown_classes > 0 || !strangers.empty())
    out["open_set"] = {{"unknown_classes", unknown_classes},
                       {"unknown_rejection_rate", row["unknown_rejection_rate"]},
                       {"known_correct_accept_rate", row["known_correct_accept_rate"]},
                       {"tar_at_far_1pct", row["tar_at_far_1pct"]}};
  return out;
}

const minder::eval::Registration kRecognition{{
    "recognition",
    "--dataset DIR --train-per-class K [--splits S] [--seed N] [--method dcv|eigen|fisher|lbph] "
    "[--unknown-classes U] [--size WxH] [--lighting none|equalize|clahe|tan_triggs] "
    "[--features pixels|lbp] [--dcv-basis eigen|gram_schmidt] [--lbp-cell PX] [--lbp-stride PX] [--stranger-cost X] [--class-weight W] [--margin M] "
    "[--detect] [--align eyes|none] [--gallery-sizes G1,G2,...] [--strangers DIR] [--cohort DIR] "
    "[--cohort-first N] [--seen-strangers N] [--max-stranger-accept F]",
    {"dataset", "train-per-class", "splits", "seed", "method", "unknown-classes", "size", "lighting",
     "features", "lbp-cell", "lbp-stride", "stranger-cost", "class-weight", "margin", "dcv-basis", "align",
     "gallery-sizes", "strangers", "cohort", "cohort-first", "seen-strangers", "max-stranger-accept"},
    {"detect"},
    run,
}};

}  // namespace
