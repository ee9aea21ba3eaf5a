// `minder-eval strangers`: how well the online stranger grouping (stranger_groups.hpp) turns a
// stream of faces nobody enrolled into anonymous people. Every image of a folder-per-subject
// dataset is fed once, all subjects interleaved in an order drawn from the seed; each image is
// one sighting. Purity: the fraction of images whose group's majority subject is their own.
// Fragmentation: groups per subject (1 is perfect). The same-person and different-person
// distances between single images are reported alongside, the distributions `max_distance` is
// set against.
#include <minder/eval/command.hpp>
#include <minder/eval/face_dataset.hpp>

#include <minder/core/detect/factory.hpp>
#include <minder/core/recognize/params.hpp>
#include <minder/core/recognize/stranger_groups.hpp>

#include <algorithm>
#include <iostream>
#include <map>
#include <numeric>
#include <random>
#include <set>
#include <sstream>

namespace {

namespace rec = minder::core::recognize;
using minder::eval::UsageError;

std::vector<double> number_list(const std::string& text, const char* option) {
  std::vector<double> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    try {
      std::size_t used = 0;
      out.push_back(std::stod(item, &used));
      if (used != item.size()) throw std::invalid_argument(item);
    } catch (const std::exception&) {
      throw UsageError(std::string("--") + option + " expects comma-separated numbers, got '" + text + "'");
    }
  }
  if (out.empty()) throw UsageError(std::string("--") + option + " is empty");
  return out;
}

struct Sample {
  rec::Descriptor descriptor;
  std::size_t subject = 0;
};

struct Grouping {
  double purity = 0;
  double fragmentation = 0;
  std::size_t groups = 0;
};

Grouping group(const std::vector<Sample>& samples, const std::vector<std::size_t>& order, double max_distance,
               std::size_t subjects) {
  rec::StrangerGroups groups({max_distance});
  std::map<std::int64_t, std::map<std::size_t, int>> members;  // group -> subject -> images
  std::int64_t next = 1;
  for (std::size_t i : order) {
    const auto& s = samples[i];
    std::int64_t id = 0;
    if (const auto m = groups.match(s.descriptor)) {
      id = m->id;
      groups.absorb(id, s.descriptor);
    } else {
      id = next++;
      groups.add(id, s.descriptor);
    }
    ++members[id][s.subject];
  }
  std::size_t majority = 0;
  std::vector<std::set<std::int64_t>> groups_of(subjects);
  for (const auto& [id, by_subject] : members) {
    int best = 0;
    for (const auto& [subject, n] : by_subject) {
      best = std::max(best, n);
      groups_of[subject].insert(id);
    }
    majority += static_cast<std::size_t>(best);
  }
  double fragments = 0;
  for (const auto& g : groups_of) fragments += static_cast<double>(g.size());
  return {static_cast<double>(majority) / static_cast<double>(samples.size()),
          fragments / static_cast<double>(subjects), members.size()};
}

double quantile(std::vector<double>& v, double q) {
  if (v.empty()) return 0;
  const auto k = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

nlohmann::json pair_distances(const std::vector<Sample>& samples) {
  std::vector<double> same, different;
  for (std::size_t i = 0; i < samples.size(); ++i)
    for (std::size_t j = i + 1; j < samples.size(); ++j)
      (samples[i].subject == samples[j].subject ? same : different)
          .push_back(rec::descriptor_distance(samples[i].descriptor, samples[j].descriptor));
  nlohmann::json out;
  for (const auto& [name, v] : {std::pair{"same_person", &same}, std::pair{"different_person", &different}})
    out[name] = {{"pairs", v->size()},
                 {"p01", quantile(*v, 0.01)},
                 {"p05", quantile(*v, 0.05)},
                 {"p50", quantile(*v, 0.50)},
                 {"p95", quantile(*v, 0.95)}};
  return out;
}

nlohmann::json run(const minder::eval::Args& args) {
  rec::NormalizeParams np;  // the recogniser's default normalisation, as the server crops
  if (args.has("lighting")) {
    const auto l = rec::parse_lighting(args.str("lighting"));
    if (!l) throw UsageError("--lighting must be none, equalize, clahe or tan_triggs");
    np.lighting = *l;
  }
  rec::LbpFeatureParams lbp;
  lbp.cell = static_cast<int>(args.integer_or("lbp-cell", lbp.cell));
  lbp.stride = static_cast<int>(args.integer_or("lbp-stride", lbp.stride));
  std::unique_ptr<minder::core::FaceDetector> detector;
  std::unique_ptr<minder::core::attention::LandmarkDetector> landmarks;
  if (args.has("detect")) {
    try {
      detector = minder::core::create_face_detector(minder::core::DetectorParams{});
      landmarks = minder::core::attention::create_landmark_detector({});
    } catch (const std::exception& e) {
      throw UsageError(std::string("--detect: ") + e.what());
    }
  }
  const auto seeds = number_list(args.str_or("seeds", "1,2,3,4,5"), "seeds");
  const auto thresholds =
      number_list(args.str_or("max-distance", std::to_string(rec::StrangerGroupParams{}.max_distance)), "max-distance");
  for (double t : thresholds)
    if (!(t > 0)) throw UsageError("--max-distance values must be > 0");

  std::size_t undetected = 0;
  const auto subjects = minder::eval::load_dataset(args.str("dataset"), np, detector.get(), undetected, landmarks.get());
  if (subjects.empty()) throw UsageError("--dataset has no faces");
  const auto describer = rec::make_lbp_describer(lbp);
  std::vector<Sample> samples;
  for (std::size_t c = 0; c < subjects.size(); ++c)
    for (const auto& face : subjects[c].faces) samples.push_back({describer->describe(face), c});
  std::cerr << samples.size() << " faces of " << subjects.size() << " people\n";

  nlohmann::json rows = nlohmann::json::array();
  for (double t : thresholds) {
    Grouping mean;
    nlohmann::json per_seed = nlohmann::json::array();
    for (double seed : seeds) {
      std::vector<std::size_t> order(samples.size());
      std::iota(order.begin(), order.end(), 0);
      std::mt19937_64 rng(static_cast<std::uint64_t>(seed));
      std::shuffle(order.begin(), order.end(), rng);
      const Grouping g = group(samples, order, t, subjects.size());
      per_seed.push_back({{"seed", seed}, {"purity", g.purity}, {"fragmentation", g.fragmentation}, {"groups", g.groups}});
      mean.purity += g.purity / static_cast<double>(seeds.size());
      mean.fragmentation += g.fragmentation / static_cast<double>(seeds.size());
    }
    rows.push_back({{"max_distance", t}, {"purity", mean.purity}, {"fragmentation", mean.fragmentation}, {"seeds", per_seed}});
  }
  nlohmann::json out{{"dataset", args.str("dataset")},
                     {"people", subjects.size()},
                     {"faces", samples.size()},
                     {"distances", pair_distances(samples)},
                     {"grouping", rows}};
  if (detector) out["detect"] = {{"detector", std::string(detector->name())}, {"images_without_face", undetected}};
  return out;
}

const minder::eval::Registration kStrangers{{
    "strangers",
    "--dataset DIR [--seeds 1,2,3,4,5] [--max-distance D[,D...]] [--lighting none|equalize|clahe|tan_triggs] "
    "[--lbp-cell PX] [--lbp-stride PX] [--detect]",
    {"dataset", "seeds", "max-distance", "lighting", "lbp-cell", "lbp-stride"},
    {"detect"},
    run,
}};

}  // namespace
