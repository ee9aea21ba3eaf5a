#include <minder/core/recognize/recognizer.hpp>

#include <minder/core/recognize/dcv.hpp>

#include <algorithm>
#include <stdexcept>

namespace minder::core::recognize {

Recognizer::Recognizer(Method method, NormalizeParams normalize,
                       std::unique_ptr<const Classifier> classifier, std::map<int, double> thresholds,
                       std::set<int> background)
    : method_(method),
      normalize_(normalize),
      classifier_(std::move(classifier)),
      thresholds_(std::move(thresholds)),
      background_(std::move(background)) {}

namespace {

// The background with labels below every enrolled one, one per person, so the classifier can
// train both as classes and predict() can tell them apart.
std::vector<LabelledFace> relabelled_background(const std::vector<LabelledFace>& faces,
                                                const std::vector<LabelledFace>& background, std::set<int>& labels) {
  int next = 0;
  for (const auto& f : faces) next = std::min(next, f.label);
  std::map<int, int> relabel;
  std::vector<LabelledFace> out;
  for (const auto& b : background) {
    const auto [it, added] = relabel.try_emplace(b.label, next - 1);
    if (added) labels.insert(--next);
    out.push_back({b.face, it->second});
  }
  return out;
}

std::shared_ptr<const Recognizer> train_with_background(const RecognizerParams& params,
                                                        const std::vector<LabelledFace>& faces,
                                                        const std::vector<LabelledFace>& background) {
  if (faces.empty()) throw std::invalid_argument("recognition needs samples of at least one person");
  std::set<int> labels;
  const auto relabelled = relabelled_background(faces, background, labels);
  std::vector<LabelledFace> all = faces;
  all.insert(all.end(), relabelled.begin(), relabelled.end());
  auto classifier = train_classifier(params, all);
  auto thresholds = thresholds_with_background(params, faces, relabelled, classifier->distance_scale());
  return std::make_shared<const Recognizer>(params.method, params.normalize, std::move(classifier),
                                            std::move(thresholds), std::move(labels));
}

}  // namespace

std::shared_ptr<const Recognizer> Recognizer::train(const RecognizerParams& params,
                                                    const std::vector<LabelledFace>& faces,
                                                    const std::vector<LabelledFace>& background) {
  if (!background.empty()) return train_with_background(params, faces, background);
  const FoldPlan plan = plan_folds(faces, params.threshold.max_folds);
  std::unique_ptr<const Classifier> classifier;
  std::vector<HeldOutDistance> held_out;
  if (params.method == Method::dcv) {
    // One Gram matrix serves the model and every calibration fold.
    auto dcv = train_dcv(params.dcv, faces, &plan);
    classifier = std::move(dcv.classifier);
    held_out = dcv.held_out_derived ? std::move(dcv.held_out) : held_out_by_retraining(params, faces, plan);
  } else {
    classifier = train_classifier(params, faces);
    held_out = held_out_by_retraining(params, faces, plan);
  }
  auto thresholds = thresholds_from(params, faces, held_out, classifier->distance_scale());
  return std::make_shared<const Recognizer>(params.method, params.normalize, std::move(classifier),
                                            std::move(thresholds));
}

Match Recognizer::predict(const cv::Mat& face) const {
  const auto ds = classifier_->distances(face);
  if (ds.empty()) throw std::logic_error("recogniser has no classes");
  Match m;
  bool enrolled_seen = false;
  for (const auto& d : ds) {
    if (background_.count(d.label)) {
      if (!m.background_distance) m.background_distance = d.distance;
    } else if (!enrolled_seen) {
      m.nearest = d.label;
      m.distance = d.distance;
      enrolled_seen = true;
    } else if (!m.next_distance) {
      m.next_distance = d.distance;
    }
  }
  if (!enrolled_seen) throw std::logic_error("recogniser has no enrolled class");
  const auto t = thresholds_.find(m.nearest);
  m.threshold = t == thresholds_.end() ? 0.0 : t->second;
  if (m.distance <= m.threshold && !m.nearer_background()) m.label = m.nearest;
  return m;
}

// The blob is an OpenCV FileStorage document (YAML, matrices base64): self-describing, and
// the OpenCV recognisers already know how to write themselves into one.
std::string Recognizer::serialize() const {
  cv::FileStorage fs(".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY | cv::FileStorage::BASE64);
  fs << "format" << 1 << "method" << std::string(to_string(method_));
  fs << "normalize" << "{" << "width" << normalize_.size.width << "height" << normalize_.size.height
     << "lighting" << std::string(to_string(normalize_.lighting)) << "clahe_clip" << normalize_.clahe_clip
     << "clahe_tiles" << normalize_.clahe_tiles << "eye_row" << normalize_.eye_row
     << "eye_distance" << normalize_.eye_distance << "align_eyes" << static_cast<int>(normalize_.align_eyes) << "}";
  std::vector<int> labels;
  std::vector<double> values;
  for (const auto& [label, t] : thresholds_) {
    labels.push_back(label);
    values.push_back(t);
  }
  fs << "threshold_labels" << labels << "thresholds" << values;
  // Written only when there is one: OpenCV's base64 writer rejects an empty sequence.
  if (!background_.empty()) fs << "background_labels" << std::vector<int>(background_.begin(), background_.end());
  fs << "classifier" << "{";
  classifier_->write(fs);
  fs << "}";
  return fs.releaseAndGetString();
}

std::shared_ptr<const Recognizer> Recognizer::deserialize(std::string_view blob) {
  try {
    cv::FileStorage fs(std::string(blob), cv::FileStorage::READ | cv::FileStorage::MEMORY);
    if (!fs.isOpened() || static_cast<int>(fs["format"]) != 1)
      throw std::runtime_error("not a minder recognition model");
    const auto method = parse_method(static_cast<std::string>(fs["method"]));
    if (!method) throw std::runtime_error("unknown recognition method in model");
    const cv::FileNode n = fs["normalize"];
    NormalizeParams np;
    np.size = {static_cast<int>(n["width"]), static_cast<int>(n["height"])};
    const auto lighting = parse_lighting(static_cast<std::string>(n["lighting"]));
    if (!lighting || np.size.area() <= 0) throw std::runtime_error("bad normalisation in model");
    np.lighting = *lighting;
    np.clahe_clip = static_cast<double>(n["clahe_clip"]);
    np.clahe_tiles = static_cast<int>(n["clahe_tiles"]);
    np.eye_row = static_cast<double>(n["eye_row"]);
    np.eye_distance = static_cast<double>(n["eye_distance"]);
    np.align_eyes = !n["align_eyes"].empty() && static_cast<int>(n["align_eyes"]) != 0;  // absent without a background
    std::vector<int> labels;
    std::vector<double> values;
    fs["threshold_labels"] >> labels;
    fs["thresholds"] >> values;
    if (labels.size() != values.size()) throw std::runtime_error("bad thresholds in model");
    std::map<int, double> thresholds;
    for (std::size_t i = 0; i < labels.size(); ++i) thresholds[labels[i]] = values[i];
    std::vector<int> background;
    if (!fs["background_labels"].empty()) fs["background_labels"] >> background;  // absent without a background
    if (thresholds.empty()) throw std::runtime_error("model has no enrolled class");
    return std::make_shared<const Recognizer>(*method, np, read_classifier(*method, fs["classifier"]),
                                              std::move(thresholds), std::set<int>(background.begin(), background.end()));
  } catch (const cv::Exception& e) {
    throw std::runtime_error(std::string("malformed recognition model: ") + e.what());
  }
}

}  // namespace minder::core::recognize
