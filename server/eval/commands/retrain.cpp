// `minder-eval retrain`: the cost of one retraining (model + threshold calibration, what the
// gallery's Retrainer runs after every change) and of one prediction, for P people x S samples.
// Faces come from folder-per-subject datasets (--datasets A,B: subjects of A first, then B),
// topped up to S per person with mirror images and then one-pixel shifts of what is there;
// without --datasets, from generated faces (a random pattern per person plus noise). The
// per-fold retraining the derived calibration replaced is timed too, and both sets of
// thresholds compared.
#include <minder/eval/command.hpp>
#include <minder/eval/face_dataset.hpp>

#include <minder/core/recognize/recognizer.hpp>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <random>

#include <time.h>

namespace {

namespace rec = minder::core::recognize;
using Clock = std::chrono::steady_clock;
using minder::eval::split_list;
using minder::eval::UsageError;

double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

// CPU time of this thread: the one-core cost even when other processes share the machine
// (training and prediction are single-threaded).
double thread_cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) / 1e6;
}

// The crop moved by (dx, dy) pixels, edges replicated.
cv::Mat shifted(const cv::Mat& face, int dx, int dy) {
  cv::Mat m = (cv::Mat_<double>(2, 3) << 1, 0, dx, 0, 1, dy), out;
  cv::warpAffine(face, out, m, face.size(), cv::INTER_NEAREST, cv::BORDER_REPLICATE);
  return out;
}

std::vector<cv::Mat> top_up(std::vector<cv::Mat> faces, std::size_t want) {
  const std::size_t original = faces.size();
  for (std::size_t i = 0; faces.size() < want && i < original; ++i) {
    cv::Mat m;
    cv::flip(faces[i], m, 1);
    faces.push_back(m);
  }
  const int shifts[][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {-1, -1}};
  for (const auto& s : shifts)
    for (std::size_t i = 0; faces.size() < want && i < 2 * original; ++i) faces.push_back(shifted(faces[i], s[0], s[1]));
  faces.resize(std::min(faces.size(), want));
  return faces;
}

std::vector<rec::LabelledFace> generated(std::size_t people, std::size_t samples, cv::Size size, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<rec::LabelledFace> out;
  for (std::size_t p = 0; p < people; ++p) {
    cv::Mat base(size, CV_32F);
    cv::theRNG().state = rng();
    cv::randu(base, 40, 215);
    for (std::size_t s = 0; s < samples; ++s) {
      cv::Mat noise(size, CV_32F), face;
      cv::theRNG().state = rng();
      cv::randn(noise, 0, 20);
      cv::Mat(base + noise).convertTo(face, CV_8U);
      out.push_back({face, static_cast<int>(p)});
    }
  }
  return out;
}

nlohmann::json run(const minder::eval::Args& args) {
  const auto people = static_cast<std::size_t>(args.integer_or("people", 50));
  const auto samples = static_cast<std::size_t>(args.integer_or("samples", 20));
  const auto repeats = static_cast<int>(args.integer_or("repeats", 5));
  if (people < 2 || samples < 2 || repeats < 1) throw UsageError("--people and --samples must be >= 2, --repeats >= 1");
  rec::RecognizerParams params;

  std::vector<rec::LabelledFace> faces;
  std::string source = "generated";
  if (args.has("datasets")) {
    source = args.str("datasets");
    for (const auto& dir : split_list(source)) {
      std::size_t undetected = 0;
      for (auto& s : minder::eval::load_dataset(dir, params.normalize, nullptr, undetected)) {
        const int label = static_cast<int>(faces.empty() ? 0 : faces.back().label + 1);
        if (static_cast<std::size_t>(label) >= people) break;
        for (auto& f : top_up(std::move(s.faces), samples)) faces.push_back({f, label});
      }
    }
    const std::size_t have = faces.empty() ? 0 : static_cast<std::size_t>(faces.back().label + 1);
    if (have < people)
      throw UsageError("--datasets hold " + std::to_string(have) + " subjects, --people asks for " + std::to_string(people));
  } else {
    faces = generated(people, samples, params.normalize.size, static_cast<std::uint64_t>(args.integer_or("seed", 1)));
  }

  std::vector<double> retrain_ms, retrain_cpu_ms;
  std::shared_ptr<const rec::Recognizer> model;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = Clock::now();
    const double c0 = thread_cpu_ms();
    model = rec::Recognizer::train(params, faces);
    retrain_cpu_ms.push_back(thread_cpu_ms() - c0);
    retrain_ms.push_back(ms_since(t0));
    std::cerr << "retrain " << r + 1 << "/" << repeats << ": " << retrain_ms.back() << " ms (CPU "
              << retrain_cpu_ms.back() << " ms)\n";
  }

  // One prediction per face, several rounds, after a warm-up round.
  for (const auto& f : faces) (void)model->predict(f.face);
  const auto t0 = Clock::now();
  const double c0 = thread_cpu_ms();
  std::size_t predictions = 0, correct = 0;
  for (int r = 0; r < 5; ++r)
    for (const auto& f : faces) {
      correct += model->predict(f.face).label == f.label ? 1 : 0;
      ++predictions;
    }
  const double predict_us = ms_since(t0) * 1000.0 / static_cast<double>(predictions);
  const double predict_cpu_us = (thread_cpu_ms() - c0) * 1000.0 / static_cast<double>(predictions);

  // The calibration it replaced: one model per fold.
  const double c1 = thread_cpu_ms();
  const auto classifier = rec::train_classifier(params, faces);
  const auto plan = rec::plan_folds(faces, params.threshold.max_folds);
  const auto by_retraining = rec::thresholds_from(params, faces, rec::held_out_by_retraining(params, faces, plan),
                                                  classifier->distance_scale());
  const double per_fold_cpu_ms = thread_cpu_ms() - c1;
  double max_rel = 0;
  for (const auto& [label, t] : model->thresholds())
    max_rel = std::max(max_rel, std::abs(t - by_retraining.at(label)) / by_retraining.at(label));

  std::sort(retrain_ms.begin(), retrain_ms.end());
  std::sort(retrain_cpu_ms.begin(), retrain_cpu_ms.end());
  return {{"people", people},
          {"samples_per_person", samples},
          {"source", source},
          {"retrain_ms_median", retrain_ms[retrain_ms.size() / 2]},
          {"retrain_ms_min", retrain_ms.front()},
          {"retrain_cpu_ms_median", retrain_cpu_ms[retrain_cpu_ms.size() / 2]},
          {"predict_us_mean", predict_us},
          {"predict_cpu_us_mean", predict_cpu_us},
          {"training_set_accepted_right", static_cast<double>(correct) / static_cast<double>(predictions)},
          {"retrain_per_fold_cpu_ms", per_fold_cpu_ms},
          {"thresholds_max_relative_difference", max_rel}};
}

const minder::eval::Registration kRetrain{{
    "retrain",
    "[--people 50] [--samples 20] [--datasets DIR[,DIR...]] [--repeats 5] [--seed 1]",
    {"people", "samples", "datasets", "repeats", "seed"},
    {},
    run,
}};

}  // namespace
