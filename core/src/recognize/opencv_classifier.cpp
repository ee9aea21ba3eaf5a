// OpenCV's Eigenfaces, Fisherfaces and LBPH (opencv_contrib face module) behind Classifier,
// kept as comparison methods for DCV.
#include <minder/core/recognize/dcv.hpp>

#include <opencv2/face.hpp>

#include <algorithm>
#include <set>
#include <stdexcept>

namespace minder::core::recognize {

namespace {

cv::Ptr<cv::face::FaceRecognizer> create(Method m, const RecognizerParams& p) {
  switch (m) {
    case Method::eigen: return cv::face::EigenFaceRecognizer::create(p.eigen.components);
    case Method::fisher: return cv::face::FisherFaceRecognizer::create(p.fisher.components);
    case Method::lbph:
      return cv::face::LBPHFaceRecognizer::create(p.lbph.radius, p.lbph.neighbors, p.lbph.grid_x,
                                                  p.lbph.grid_y);
    case Method::dcv: break;
  }
  throw std::invalid_argument("not an OpenCV recognition method");
}

class OpenCvClassifier final : public Classifier {
 public:
  OpenCvClassifier(Method m, cv::Ptr<cv::face::FaceRecognizer> model)
      : method_(m), model_(std::move(model)) {}

  Method method() const override { return method_; }

  std::vector<ClassDistance> distances(const cv::Mat& face) const override {
    // StandardCollector keeps the smallest distance per label: the distance to the class.
    auto collector = cv::face::StandardCollector::create();
    model_->predict(face, collector);
    std::vector<ClassDistance> out;
    for (const auto& [label, distance] : collector->getResults(true)) out.push_back({label, distance});
    return out;
  }

  void write(cv::FileStorage& fs) const override { model_->write(fs); }

 private:
  Method method_;
  // predict() is const in OpenCV and touches no shared mutable state, so one trained model
  // serves concurrent callers.
  cv::Ptr<cv::face::FaceRecognizer> model_;
};

}  // namespace

std::unique_ptr<const Classifier> train_classifier(const RecognizerParams& p,
                                                   const std::vector<LabelledFace>& faces) {
  if (p.method == Method::dcv) return std::make_unique<DcvClassifier>(p.dcv, faces);
  std::vector<cv::Mat> images;
  std::vector<int> labels;
  std::set<int> distinct;
  for (const auto& f : faces) {
    if (f.face.type() != CV_8UC1 || f.face.size() != faces.front().face.size())
      throw std::invalid_argument("training crops must all be 8-bit grey of one size");
    images.push_back(f.face);
    labels.push_back(f.label);
    distinct.insert(f.label);
  }
  if (distinct.size() < 2) throw std::invalid_argument("recognition needs at least two classes");
  RecognizerParams q = p;
  // Fisherfaces' LDA runs after a PCA to N - C dimensions and has at most that many directions;
  // single-sample classes (a background cohort) leave fewer than C - 1, which OpenCV does not check.
  const int available = std::max(1, static_cast<int>(faces.size() - distinct.size()));
  const int classes_less_one = static_cast<int>(distinct.size()) - 1;
  if (q.fisher.components <= 0 || q.fisher.components > available)
    q.fisher.components = std::min(classes_less_one, available);
  auto model = create(p.method, q);
  model->train(images, labels);
  return std::make_unique<OpenCvClassifier>(p.method, std::move(model));
}

std::unique_ptr<const Classifier> read_classifier(Method m, const cv::FileNode& node) {
  if (m == Method::dcv) return std::make_unique<DcvClassifier>(node);
  auto model = create(m, RecognizerParams{});
  model->read(node);
  if (model->empty()) throw std::runtime_error("malformed " + std::string(to_string(m)) + " model");
  return std::make_unique<OpenCvClassifier>(m, std::move(model));
}

}  // namespace minder::core::recognize
