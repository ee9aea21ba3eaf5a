// `minder-eval people`: the laser people tracker scored with CLEAR-MOT (0.75 m gate), either on a
// folder of recorded, annotated scans (core/people/scan_log.hpp; the leg-tracker benchmarks) or
// on simulated scenes (core/people/simulated_people.hpp) for several seeds and both scanners.
//
// Protocols of the benchmarks: "general" counts only people and tracks at bearings in
// [-80, +12] deg and scores every error; "following" labels only the followed person, so false
// positives are reported but left out of MOTA. `auto` takes the protocol from the folder's name
// (person_following_* = following). Simulated scenes use "all": every bearing, every error.
// The table goes to stderr, the JSON to stdout.
#include <minder/eval/command.hpp>

#include <minder/eval/people/clear_mot.hpp>
#include <minder/core/people/person_tracker.hpp>
#include <minder/eval/people/scan_log.hpp>
#include <minder/eval/people/simulated_people.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <numbers>
#include <optional>
#include <sstream>

namespace {

namespace people = minder::core::people;
using minder::eval::UsageError;

struct Protocol {
  std::string name;
  double min_bearing_deg = -180.0, max_bearing_deg = 180.0;
  bool count_false_positives = true;
};

struct Row {
  std::string name;
  Protocol protocol;
  people::ClearMotResult r;
  long long scans = 0;
  double cpu_ms = 0.0;  // tracker time over all scans
};

// Runs the tracker over scans given by `next(k)` and scores it in the sensor frame.
template <class Next>
Row score(std::string name, const Protocol& protocol, long long n, Next&& next) {
  Row row{std::move(name), protocol, {}, n, 0.0};
  people::PersonTracker tracker;
  people::ClearMotScore clear_mot;
  const auto inside = [&](const Eigen::Vector2d& p) {
    const double b = std::atan2(p.y(), p.x()) * 180.0 / std::numbers::pi;
    return b >= protocol.min_bearing_deg && b <= protocol.max_bearing_deg;
  };
  for (long long k = 0; k < n; ++k) {
    const auto [scan, sensor, truth] = next(k);
    const auto start = std::chrono::steady_clock::now();
    tracker.update(scan, sensor);
    row.cpu_ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    std::vector<people::Labelled> gt, tracks;
    for (const auto& g : truth)
      if (inside(g.position)) gt.push_back(g);
    for (const auto& t : tracker.people())
      if (const auto p = sensor.value_or(people::Pose2{}).to_sensor(t.position); inside(p)) tracks.push_back({t.id, p});
    clear_mot.add(gt, tracks);
  }
  row.r = clear_mot.result();
  return row;
}

// Following: other pedestrians are unlabelled, so a track on one of them is no error.
double mota_of(const Row& row) {
  auto r = row.r;
  if (!row.protocol.count_false_positives) r.false_positives = 0;
  return r.mota();
}

struct Step {
  people::PlanarScan scan;
  std::optional<people::Pose2> sensor;  // odometry; none = the sensor frame is the fixed frame
  std::vector<people::Labelled> truth;
};

Protocol protocol_for(const std::string& wanted, const std::string& folder) {
  std::string p = wanted;
  if (p == "auto") p = folder.rfind("person_following", 0) == 0 ? "following" : "general";
  if (p == "general") return {"general", -80.0, 12.0, true};
  if (p == "following") return {"following", -180.0, 180.0, false};
  if (p == "all") return {"all", -180.0, 180.0, true};
  throw UsageError("--protocol must be auto, general, following or all");
}

std::vector<std::uint64_t> seeds_of(const std::string& list) {
  std::vector<std::uint64_t> out;
  std::stringstream ss(list);
  for (std::string s; std::getline(ss, s, ',');) {
    try {
      std::size_t used = 0;
      out.push_back(std::stoull(s, &used));
      if (used != s.size()) throw std::invalid_argument(s);
    } catch (const std::exception&) {
      throw UsageError("--seeds expects comma-separated integers, got '" + list + "'");
    }
  }
  if (out.empty()) throw UsageError("--seeds is empty");
  return out;
}

nlohmann::json to_json(const Row& row) {
  const auto& r = row.r;
  return {{"name", row.name},
          {"protocol", row.protocol.name},
          {"scans", row.scans},
          {"objects", r.objects},
          {"matches", r.matches},
          {"misses", r.misses},
          {"false_positives", r.false_positives},
          {"id_switches", r.id_switches},
          {"mota", mota_of(row)},
          {"motp_m", r.motp_m()},
          {"ms_per_scan", row.scans ? row.cpu_ms / static_cast<double>(row.scans) : 0.0}};
}

void print_table(const std::vector<Row>& rows) {
  std::fprintf(stderr, "%-36s %-9s %7s %7s %7s %6s %5s %8s %7s %8s\n", "set", "protocol", "objects", "matches",
               "misses", "FP", "IDsw", "MOTA%", "MOTP m", "ms/scan");
  for (const auto& row : rows) {
    const auto& r = row.r;
    std::fprintf(stderr, "%-36s %-9s %7lld %7lld %7lld %6lld %5lld %8.1f %7.3f %8.3f\n", row.name.c_str(),
                 row.protocol.name.c_str(), r.objects, r.matches, r.misses, r.false_positives, r.id_switches,
                 100.0 * mota_of(row), r.motp_m(), row.scans ? row.cpu_ms / static_cast<double>(row.scans) : 0.0);
  }
}

nlohmann::json run(const minder::eval::Args& args) {
  std::vector<Row> rows;
  if (args.has("scans") == args.has("simulate")) throw UsageError("give either --scans DIR or --simulate");
  if (args.has("scans")) {
    people::ScanLog log;
    try {
      log = people::load_scan_log(args.str("scans"));
    } catch (const std::runtime_error& e) {
      throw UsageError(std::string("--scans: ") + e.what());
    }
    const Protocol protocol = protocol_for(args.str_or("protocol", "auto"), log.name);
    std::cerr << log.name << ": " << log.scans.size() << " scans\n";
    rows.push_back(score(log.name, protocol, static_cast<long long>(log.scans.size()), [&](long long k) {
      const auto& s = log.scans[static_cast<std::size_t>(k)];
      return Step{s.scan, s.sensor, s.people};
    }));
  } else {
    const std::string which = args.str_or("laser", "both");
    std::vector<people::SimulatedLaser> lasers;
    if (which == "urg04lx" || which == "both") lasers.push_back(people::urg04lx());
    if (which == "lms200" || which == "both") lasers.push_back(people::lms200());
    if (lasers.empty()) throw UsageError("--laser must be urg04lx, lms200 or both");
    const double duration = args.number_or("duration", 60.0);
    if (!(duration > 0.0 && duration <= 3600.0)) throw UsageError("--duration must be in (0, 3600] seconds");
    const Protocol protocol = protocol_for("all", "");
    for (const auto& laser : lasers)
      for (const auto seed : seeds_of(args.str_or("seeds", "1,2,3"))) {
        people::PeopleSceneParams p;
        p.seed = seed;
        p.laser = laser;
        p.duration_s = duration;
        const people::SimulatedPeopleScene scene(p);
        rows.push_back(score("sim " + laser.name + " seed " + std::to_string(seed), protocol, scene.scans(),
                             [&](long long k) {
                               auto s = scene.scan(static_cast<int>(k));
                               return Step{std::move(s.scan), people::Pose2{}, std::move(s.people)};  // the scanner stands still
                             }));
      }
  }
  if (rows.size() > 1) {
    // The sum over the runs, as the benchmarks aggregate several bags.
    Row total{"total", rows.front().protocol, {}, 0, 0.0};
    for (const auto& row : rows) {
      total.r.objects += row.r.objects;
      total.r.matches += row.r.matches;
      total.r.misses += row.r.misses;
      total.r.false_positives += row.r.false_positives;
      total.r.id_switches += row.r.id_switches;
      total.r.distance_sum_m += row.r.distance_sum_m;
      total.r.distance_count += row.r.distance_count;
      total.scans += row.scans;
      total.cpu_ms += row.cpu_ms;
    }
    rows.push_back(total);
  }
  print_table(rows);
  nlohmann::json out = nlohmann::json::array();
  for (const auto& row : rows) out.push_back(to_json(row));
  return {{"gate_m", 0.75}, {"results", out}};
}

const minder::eval::Registration kPeople{{
    "people",
    "--scans DIR [--protocol auto|general|following|all] | --simulate [--seeds S,S,...] [--laser urg04lx|lms200|both] "
    "[--duration SECONDS]",
    {"scans", "protocol", "seeds", "laser", "duration"},
    {"simulate"},
    run,
}};

}  // namespace
