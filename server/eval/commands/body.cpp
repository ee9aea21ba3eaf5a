// `minder-eval body`: re-identification by body appearance on the simulated household — torsos
// learned under the faces, then found with everyone turned away (eval/body/body_reid.hpp). Prints
// one row per scenario and seed and the totals over them (docs/body-appearance.md).
#include <minder/eval/command.hpp>

#include <algorithm>
#include <iostream>

#include <minder/eval/body/body_reid.hpp>
#include <minder/server/sim/scenarios.hpp>
#include <minder/server/sim/sim_frame_source.hpp>

namespace {

using minder::eval::UsageError;
namespace sim = minder::server::sim;

std::vector<unsigned> seeds_of(const std::string& s) {
  std::vector<unsigned> out;
  for (const auto& item : minder::eval::split_list(s)) {
    try {
      std::size_t used = 0;
      const long long v = std::stoll(item, &used);
      if (used == item.size() && v >= 0 && v <= 4294967295LL) {
        out.push_back(static_cast<unsigned>(v));
        continue;
      }
    } catch (const std::exception&) {
    }
    throw UsageError("--seeds expects comma-separated integers in [0, 4294967295], got '" + item + "'");
  }
  if (out.empty()) throw UsageError("--seeds is empty");
  return out;
}

nlohmann::json run(const minder::eval::Args& args) {
  const auto scenarios = minder::eval::split_list(args.str_or("scenarios", "follow,crowd,household"));
  for (const auto& s : scenarios)
    if (std::find(sim::kScenarios.begin(), sim::kScenarios.end(), s) == sim::kScenarios.end())
      throw UsageError("--scenarios: unknown scenario '" + s + "'");
  if (scenarios.empty()) throw UsageError("--scenarios is empty");
  const auto seeds = seeds_of(args.str_or("seeds", "1,2,3"));
  minder::eval::BodyReidOptions o;
  o.duration_s = args.number_or("duration", o.duration_s);
  o.learn_s = args.number_or("learn", o.learn_s);
  if (!(o.duration_s > 0 && o.duration_s <= 3600)) throw UsageError("--duration must be in (0, 3600] seconds");
  if (!(o.learn_s > 0 && o.learn_s < o.duration_s)) throw UsageError("--learn must be in (0, duration) seconds");
  o.search.min_similarity = args.number_or("min-similarity", o.search.min_similarity);
  if (!(o.search.min_similarity > 0 && o.search.min_similarity < 1)) throw UsageError("--min-similarity must be in (0, 1)");
  o.identify.min_similarity = args.number_or("confirm-similarity", o.identify.min_similarity);
  o.identify.margin = args.number_or("margin", o.identify.margin);
  if (!(o.identify.min_similarity > 0 && o.identify.min_similarity < 1))
    throw UsageError("--confirm-similarity must be in (0, 1)");
  if (!(o.identify.margin >= 0 && o.identify.margin < 1)) throw UsageError("--margin must be in [0, 1)");
  const auto faces = sim::load_face_crops(args.str_or("faces", sim::kDefaultFaceDir));

  nlohmann::json rows = nlohmann::json::array();
  minder::eval::BodyReidCounts total;
  for (const auto& scenario : scenarios)
    for (const unsigned seed : seeds) {
      o.scenario = scenario, o.seed = seed;
      std::cerr << "body: " << scenario << " seed " << seed << "\n";
      const auto c = minder::eval::run_body_reid(o, faces);
      nlohmann::json row = c.summary();
      row["scenario"] = scenario, row["seed"] = seed;
      rows.push_back(row);
      total.add(c);
    }
  return {{"runs", rows},
          {"total", total.summary()},
          {"duration_s", o.duration_s},
          {"learn_s", o.learn_s},
          {"min_similarity", o.search.min_similarity},
          {"confirm_similarity", o.identify.min_similarity},
          {"margin", o.identify.margin}};
}

const minder::eval::Registration kBody{
    {"body",
     "[--scenarios follow,crowd,household] [--seeds 1,2,3] [--duration S] [--learn S] [--min-similarity X] [--confirm-similarity X] "
     "[--margin X] [--faces DIR]",
     {"scenarios", "seeds", "duration", "learn", "min-similarity", "confirm-similarity", "margin", "faces"},
     {},
     run}};

}  // namespace
