// `minder-eval detection`: detection rate, error rate, miss rate and speed of a face detector on
// a folder of images with ground-truth boxes (Fahn & Wang's definitions, Table 2):
//   detection rate = detected / faces, error rate = false detections / faces,
//   miss rate = missed / faces, precision = detected / reported.
// A detection matches an unmatched ground-truth face when IoU >= --iou, greedily by IoU.
// Speed is the CPU time of the calling thread in detect() alone (decoding excluded), with one
// OpenCV thread (--threads 1, the default) so that all the work is on that thread: the cost on
// one core (other load on the machine still slows it through shared caches). One untimed
// warm-up call comes first. ms_per_640x480 = total ms / total megapixels x 0.3072: the cost
// of a 640x480 frame, assuming cost proportional to pixels (true of the scans for a fixed
// minimum face size; the per-face verification makes busy images cost more); ms_on_640x480 =
// mean time of the same images resized to 640x480 (timed only, not scored). `--method all` runs every method (and the cascade/grouping variants)
// on the same images in the same process and returns an object keyed by variant. --grey feeds
// the images as 8UC1 (the grey-video case); --listed-only skips images the CSV never names.
// --centred-face scores folders of one-face photos without boxes (see evaluate_centred).
// --sweep N adds, per method, the same images scanned as N slices (plan_sweep) with the cost of
// the dearest slice: what one frame pays when the tracking stage spreads its full scans.
// Every result also splits the rates by face size and, when a flags file is given (--flags, or
// flags.csv beside --gt: WIDER FACE's pose/occlusion/blur/... codes), by flag value
// (detection_buckets.hpp): "by_size" and "by_flag".
#include <minder/eval/command.hpp>
#include <minder/eval/detection_buckets.hpp>

#include <minder/core/detect/factory.hpp>
#include <minder/core/detect/grouping.hpp>
#include <minder/server/config/detector_config.hpp>

#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <set>

#include <time.h>

namespace {

namespace fs = std::filesystem;
namespace mc = minder::core;
using minder::eval::split_csv;
using minder::eval::TruthFace;
using minder::eval::UsageError;

struct Sample {
  std::string name;
  std::vector<TruthFace> faces;
};

// Rows "split,image,x,y,w,h" (a header line is skipped). Returns image -> boxes, and the set of
// images named by any row of any split.
std::map<std::string, std::vector<TruthFace>> read_gt(const fs::path& file, const std::string& split,
                                                       std::set<std::string>& listed) {
  std::ifstream in(file);
  if (!in) throw UsageError("cannot read --gt " + file.string());
  std::map<std::string, std::vector<TruthFace>> gt;
  std::string line;
  int row = 0;
  while (std::getline(in, line)) {
    ++row;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto cells = split_csv(line);
    if (cells.empty() || (row == 1 && cells[0] == "split")) continue;
    if (cells.size() != 6) throw UsageError(file.string() + ":" + std::to_string(row) + ": expected 6 columns");
    listed.insert(cells[1]);
    if (!split.empty() && cells[0] != split) continue;
    try {
      gt[cells[1]].push_back({{std::stof(cells[2]), std::stof(cells[3]), std::stof(cells[4]), std::stof(cells[5])}, {}});
    } catch (const std::exception&) {
      throw UsageError(file.string() + ":" + std::to_string(row) + ": bad box");
    }
  }
  return gt;
}

bool is_image(const fs::path& p) {
  static const std::set<std::string> kExt{".jpg", ".jpeg", ".png", ".pgm", ".ppm", ".bmp", ".tif", ".tiff"};
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return kExt.count(ext) != 0;
}

// The attribute flags: --flags FILE, else a flags.csv beside the ground truth, else none.
std::optional<fs::path> flags_file(const minder::eval::Args& args) {
  if (args.has("flags")) return fs::path(args.str("flags"));
  const fs::path beside = fs::path(args.str("gt")).parent_path() / "flags.csv";
  if (fs::exists(beside)) return beside;
  return std::nullopt;
}

// With --split: the images with rows in that split. Otherwise every image in DIR (those
// without rows have no faces), or with --listed-only just the images the CSV names.
std::vector<Sample> load_samples(const minder::eval::Args& args) {
  const fs::path dir = args.str("images");
  if (!fs::is_directory(dir)) throw UsageError("--images is not a directory: " + dir.string());
  const std::string split = args.str_or("split", "");
  std::set<std::string> listed;
  auto gt = read_gt(args.str("gt"), split, listed);
  if (const auto flags = flags_file(args)) minder::eval::read_flags(*flags, gt);
  std::vector<Sample> samples;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (!entry.is_regular_file() || !is_image(entry.path())) continue;
    const std::string name = entry.path().filename().string();
    const bool in_split = gt.count(name) != 0;
    if (!split.empty() && !in_split) continue;
    if (args.has("listed-only") && listed.count(name) == 0) continue;
    samples.push_back({name, in_split ? gt[name] : std::vector<TruthFace>{}});
  }
  std::sort(samples.begin(), samples.end(), [](const Sample& a, const Sample& b) { return a.name < b.name; });
  if (samples.empty()) throw UsageError("no images to evaluate in " + dir.string());
  for (const auto& [name, boxes] : gt)
    if (!fs::exists(dir / name)) throw UsageError("ground truth names a missing image: " + name);
  return samples;
}

// --centred-face: every image under DIR (recursively, in name order), each holding one face at
// its centre and no box file (the recognition sets: LFW, Yale B, AT&T crops).
std::vector<Sample> load_centred_samples(const minder::eval::Args& args) {
  const fs::path dir = args.str("images");
  if (!fs::is_directory(dir)) throw UsageError("--images is not a directory: " + dir.string());
  if (args.has("gt") || args.has("sweep")) throw UsageError("--centred-face takes no --gt and no --sweep");
  std::vector<Sample> samples;
  for (const auto& entry : fs::recursive_directory_iterator(dir))
    if (entry.is_regular_file() && is_image(entry.path()))
      samples.push_back({fs::relative(entry.path(), dir).string(), {}});
  std::sort(samples.begin(), samples.end(), [](const Sample& a, const Sample& b) { return a.name < b.name; });
  if (samples.empty()) throw UsageError("no images to evaluate in " + dir.string());
  return samples;
}

constexpr double kVgaMegapixels = 640.0 * 480.0 / 1e6;

double thread_cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) / 1e6;
}

// Which detections and which ground-truth faces were matched, greedily by descending IoU.
struct Matching {
  std::vector<bool> found, truth;
  int matched = 0;
};

Matching match(const std::vector<mc::Detection>& found, const std::vector<TruthFace>& truth, double min_iou) {
  struct Pair { float iou; std::size_t d, t; };
  std::vector<Pair> pairs;
  for (std::size_t d = 0; d < found.size(); ++d)
    for (std::size_t t = 0; t < truth.size(); ++t)
      if (const float v = mc::iou(found[d].box, truth[t].box); v >= min_iou) pairs.push_back({v, d, t});
  std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.iou > b.iou; });
  Matching m{std::vector<bool>(found.size()), std::vector<bool>(truth.size()), 0};
  for (const Pair& p : pairs) {
    if (m.found[p.d] || m.truth[p.t]) continue;
    m.found[p.d] = m.truth[p.t] = true;
    ++m.matched;
  }
  return m;
}

int count_matches(const std::vector<mc::Detection>& found, const std::vector<TruthFace>& truth, double min_iou) {
  return match(found, truth, min_iou).matched;
}

nlohmann::json evaluate(const std::string& label, mc::FaceDetector& detector,
                        const std::vector<Sample>& samples, const std::vector<cv::Mat>& images,
                        double min_iou) {
  (void)detector.detect(images.front());  // warm-up: lazy allocations, DNN graph set-up
  int faces = 0, detected = 0, reported = 0;
  double ms = 0.0, megapixels = 0.0;
  minder::eval::BucketCounts buckets;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const double t0 = thread_cpu_ms();
    const auto found = detector.detect(images[i]);
    ms += thread_cpu_ms() - t0;
    megapixels += static_cast<double>(images[i].total()) / 1e6;
    const Matching m = match(found, samples[i].faces, min_iou);
    for (std::size_t t = 0; t < samples[i].faces.size(); ++t) buckets.add_face(samples[i].faces[t], m.truth[t]);
    for (std::size_t d = 0; d < found.size(); ++d)
      if (!m.found[d]) buckets.add_false_positive(found[d].box);
    const int matched = m.matched;
    faces += static_cast<int>(samples[i].faces.size());
    detected += matched;
    reported += static_cast<int>(found.size());
    std::cerr << label << " " << samples[i].name << ": " << matched << "/" << samples[i].faces.size()
              << " found, " << found.size() - static_cast<std::size_t>(matched) << " false\n";
  }
  // The same images stretched to exactly 640x480, timed only: the frame size of the target,
  // measured instead of extrapolated.
  double vga_ms = 0.0;
  for (const cv::Mat& image : images) {
    cv::Mat vga;
    cv::resize(image, vga, {640, 480}, 0, 0, cv::INTER_LINEAR);
    const double t0 = thread_cpu_ms();
    (void)detector.detect(vga);
    vga_ms += thread_cpu_ms() - t0;
  }
  const int false_positives = reported - detected;
  const double denom = std::max(1, faces);
  nlohmann::json by_bucket = buckets.to_json();
  return {{"method", label},
          {"by_size", std::move(by_bucket["by_size"])},
          {"by_flag", std::move(by_bucket["by_flag"])},
          {"images", samples.size()},
          {"faces", faces},
          {"detected", detected},
          {"false_positives", false_positives},
          {"detection_rate", detected / denom},
          {"error_rate", false_positives / denom},
          {"miss_rate", (faces - detected) / denom},
          {"precision", reported > 0 ? static_cast<double>(detected) / reported : 0.0},
          {"ms_per_image", ms / static_cast<double>(samples.size())},
          {"ms_per_megapixel", megapixels > 0 ? ms / megapixels : 0.0},
          {"ms_per_640x480", megapixels > 0 ? ms / megapixels * kVgaMegapixels : 0.0},
          {"ms_on_640x480", vga_ms / static_cast<double>(images.size())}};
}

// --centred-face: the share of images with a reported box that contains the image's centre (the
// face), and the other boxes (other faces in the photo, or false detections; not told apart).
nlohmann::json evaluate_centred(const std::string& label, mc::FaceDetector& detector,
                                const std::vector<Sample>& samples, const std::vector<cv::Mat>& images) {
  (void)detector.detect(images.front());
  int centred = 0, others = 0;
  double ms = 0.0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const double t0 = thread_cpu_ms();
    const auto found = detector.detect(images[i]);
    ms += thread_cpu_ms() - t0;
    const cv::Point2f centre(images[i].cols / 2.f, images[i].rows / 2.f);
    const auto hit = std::find_if(found.begin(), found.end(), [&](const mc::Detection& d) { return d.box.contains(centre); });
    if (hit == found.end()) std::cerr << label << " " << samples[i].name << ": no centred face\n";
    centred += hit != found.end() ? 1 : 0;
    others += static_cast<int>(found.size()) - (hit != found.end() ? 1 : 0);
  }
  const auto n = static_cast<double>(samples.size());
  return {{"method", label},          {"images", samples.size()},  {"with_centred_face", centred},
          {"centred_rate", centred / n}, {"other_boxes", others}, {"ms_per_image", ms / n}};
}

// The same images scanned as a sweep of `pieces` slices (FaceDetector::plan_sweep, as the
// tracking stage spreads a full scan over frames): the union of the slices' faces is scored,
// and each slice is timed on the 640x480 copies, since its cost is what one frame pays.
nlohmann::json evaluate_sweep(mc::FaceDetector& detector, const std::vector<Sample>& samples,
                              const std::vector<cv::Mat>& images, int pieces, double min_iou) {
  int faces = 0, detected = 0, reported = 0;
  std::size_t slices = 0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    std::vector<mc::Detection> found;
    const auto plan = detector.plan_sweep(images[i].size(), pieces);
    slices = std::max(slices, plan.size());
    for (const mc::ScanSlice& slice : plan) {
      auto part = detector.detect(images[i], std::vector<mc::ScanSlice>{slice});
      found.insert(found.end(), part.begin(), part.end());
    }
    // A face on a slice border can be found by two slices: counted once.
    found = mc::suppress_overlaps(std::move(found), 0.5f);
    faces += static_cast<int>(samples[i].faces.size());
    detected += count_matches(found, samples[i].faces, min_iou);
    reported += static_cast<int>(found.size());
  }
  double worst = 0.0, total = 0.0;
  std::size_t timed = 0;
  for (const cv::Mat& image : images) {
    cv::Mat vga;
    cv::resize(image, vga, {640, 480}, 0, 0, cv::INTER_LINEAR);
    for (const mc::ScanSlice& slice : detector.plan_sweep(vga.size(), pieces)) {
      const double t0 = thread_cpu_ms();
      (void)detector.detect(vga, std::vector<mc::ScanSlice>{slice});
      const double ms = thread_cpu_ms() - t0;
      worst = std::max(worst, ms);
      total += ms;
      ++timed;
    }
  }
  const double denom = std::max(1, faces);
  return {{"pieces", pieces},
          {"slices", slices},
          {"detected", detected},
          {"false_positives", reported - detected},
          {"detection_rate", detected / denom},
          {"error_rate", (reported - detected) / denom},
          {"slice_ms_on_640x480_max", worst},
          {"slice_ms_on_640x480_mean", timed > 0 ? total / static_cast<double>(timed) : 0.0},
          {"sweep_ms_on_640x480", total / static_cast<double>(images.size())}};
}

mc::DetectorParams base_params(const minder::eval::Args& args) {
  mc::DetectorParams params;
  if (args.has("config")) {
    std::ifstream in(args.str("config"));
    if (!in) throw UsageError("cannot read --config " + args.str("config"));
    nlohmann::json doc;
    try {
      doc = nlohmann::json::parse(in);
    } catch (const nlohmann::json::parse_error& e) {
      throw UsageError("--config is not JSON: " + std::string(e.what()));
    }
    params = minder::server::detector_params_from_json(doc.contains("detector") ? doc["detector"] : doc);
  }
  if (args.has("dnn-model")) params.dnn.model = args.str("dnn-model");
  if (args.has("cascade")) params.haar.cascade = args.str("cascade");
  if (args.has("grouping")) {
    const auto g = mc::haar_grouping_from_string(args.str("grouping"));
    if (!g) throw UsageError("--grouping must be opencv or paper");
    params.haar.grouping = *g;
  }
  return params;
}

// Every method once, plus each Debian frontal cascade under both groupings.
std::vector<std::pair<std::string, mc::DetectorParams>> all_variants(const mc::DetectorParams& base) {
  const std::string dir = "/usr/share/opencv4/";
  const std::vector<std::pair<std::string, std::string>> cascades{
      {"default", dir + "haarcascades/haarcascade_frontalface_default.xml"},
      {"alt", dir + "haarcascades/haarcascade_frontalface_alt.xml"},
      {"alt2", dir + "haarcascades/haarcascade_frontalface_alt2.xml"},
      {"lbp", dir + "lbpcascades/lbpcascade_frontalface_improved.xml"}};
  std::vector<std::pair<std::string, mc::DetectorParams>> out;
  for (const auto& [name, path] : cascades)
    for (mc::HaarGrouping g : {mc::HaarGrouping::opencv, mc::HaarGrouping::paper}) {
      mc::DetectorParams p = base;
      p.method = mc::DetectorMethod::haar;
      p.haar.cascade = path;
      p.haar.grouping = g;
      out.emplace_back("haar_" + name + "_" + std::string(mc::to_string(g)), p);
    }
  for (mc::DetectorMethod m : {mc::DetectorMethod::skin, mc::DetectorMethod::hog,
                               mc::DetectorMethod::dnn, mc::DetectorMethod::fused}) {
    if (m == mc::DetectorMethod::dnn && base.dnn.model.empty()) continue;
    mc::DetectorParams p = base;
    p.method = m;
    out.emplace_back(std::string(mc::to_string(m)), p);
  }
  return out;
}

nlohmann::json run(const minder::eval::Args& args) {
  const bool centred = args.has("centred-face");
  const std::vector<Sample> samples = centred ? load_centred_samples(args) : load_samples(args);
  std::vector<cv::Mat> images;
  for (const Sample& s : samples) {
    images.push_back(cv::imread((fs::path(args.str("images")) / s.name).string(),
                                args.has("grey") ? cv::IMREAD_GRAYSCALE : cv::IMREAD_COLOR));
    if (images.back().empty()) throw UsageError("cannot decode " + s.name);
  }
  const double min_iou = args.number_or("iou", 0.3);
  if (min_iou <= 0.0 || min_iou > 1.0) throw UsageError("--iou must be in (0, 1]");
  cv::setNumThreads(static_cast<int>(args.integer_or("threads", 1)));
  mc::DetectorParams params = base_params(args);
  const std::string method = args.str_or("method", std::string(mc::to_string(params.method)));
  const auto sweep = static_cast<int>(args.integer_or("sweep", 1));
  if (sweep < 1 || sweep > 1000) throw UsageError("--sweep must be in 1..1000");
  auto build = [](const mc::DetectorParams& p) {
    try {
      return mc::create_face_detector(p);
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    }
  };
  if (method != "all") {
    const auto m = mc::detector_method_from_string(method);
    if (!m) throw UsageError("--method must be haar, skin, dnn, hog, fused or all, got '" + method + "'");
    params.method = *m;
    auto detector = build(params);
    if (centred) return evaluate_centred(method, *detector, samples, images);
    auto result = evaluate(method, *detector, samples, images, min_iou);
    if (sweep > 1) result["sweep"] = evaluate_sweep(*detector, samples, images, sweep, min_iou);
    return result;
  }
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [label, p] : all_variants(params)) {
    auto detector = build(p);
    if (centred) {
      out[label] = evaluate_centred(label, *detector, samples, images);
      continue;
    }
    out[label] = evaluate(label, *detector, samples, images, min_iou);
    if (sweep > 1) out[label]["sweep"] = evaluate_sweep(*detector, samples, images, sweep, min_iou);
  }
  return out;
}

const minder::eval::Registration kDetection{{
    "detection",
    "--images DIR (--gt FILE [--split NAME] | --centred-face) [--method haar|skin|dnn|hog|fused|all] [--iou 0.3] "
    "[--listed-only] [--grey] [--config FILE] [--dnn-model PB] [--cascade XML] [--grouping opencv|paper] "
    "[--threads 1] [--sweep N] [--flags FILE]",
    {"images", "gt", "split", "method", "iou", "config", "dnn-model", "cascade", "grouping", "threads", "sweep",
     "flags"},
    {"listed-only", "grey", "centred-face"},
    run,
}};

}  // namespace
