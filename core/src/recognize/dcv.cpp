#include <minder/core/recognize/dcv.hpp>
#include <minder/core/recognize/features.hpp>

#include "dcv_gram.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <stdexcept>

namespace minder::core::recognize {

namespace {

using MatrixD = Eigen::MatrixXd;
using VectorD = Eigen::VectorXd;
using RowMatrixF = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// The crop as a d-vector of the configured features; with `standardize`, zero mean and unit
// norm.
template <class Vector>
void load_vector(const cv::Mat& face, const DcvFeatures& f, Vector&& out) {
  const cv::Mat c = face.isContinuous() ? face : face.clone();
  if (f.kind == FeatureKind::lbp) {
    thread_local std::vector<float> buffer;
    buffer.resize(static_cast<std::size_t>(out.size()));
    lbp_features(c, f.lbp, buffer.data());
    for (Eigen::Index i = 0; i < out.size(); ++i) out[i] = buffer[static_cast<std::size_t>(i)];
  } else {
    for (Eigen::Index i = 0; i < out.size(); ++i) out[i] = c.data[i];
  }
  if (f.standardize) {
    out.array() -= out.mean();
    const auto n = out.norm();
    if (n > 0) out /= n;
  }
}

Eigen::Index feature_size(cv::Size face, const DcvFeatures& f) {
  return static_cast<Eigen::Index>(f.kind == FeatureKind::lbp ? lbp_feature_size(face, f.lbp)
                                                              : static_cast<std::size_t>(face.area()));
}

// Eigenpairs of a symmetric matrix, largest eigenvalue first.
struct Eigenpairs {
  VectorD values;
  MatrixD vectors;
};

Eigenpairs eigen_descending(const MatrixD& m) {
  Eigen::SelfAdjointEigenSolver<MatrixD> es(m);
  if (es.info() != Eigen::Success) throw std::runtime_error("dcv: eigen decomposition failed");
  return {es.eigenvalues().reverse(), es.eigenvectors().rowwise().reverse()};
}

// Number of leading eigenvalues above tolerance x the largest.
Eigen::Index nonzero_count(const VectorD& values, double tolerance) {
  if (values.size() == 0 || values[0] <= 0) return 0;
  const double cut = tolerance * values[0];
  return static_cast<Eigen::Index>(std::count_if(values.begin(), values.end(),
                                                 [cut](double v) { return v > cut; }));
}

// Orthonormal basis of the within-class directions DCV removes (columns of Q); sets `exact`
// to false when it had to fall back to the approximate null space.
MatrixD within_class_basis(const MatrixD& a, Eigen::Index classes, const DcvParams& p,
                           bool& exact) {
  const Eigen::Index d = a.rows(), n = a.cols();
  exact = true;
  if (d > n) {
    // Small-sample regime: eigenvectors v_k of the N x N matrix AᵀA, α_k = A v_k / sqrt(λ_k).
    const Eigenpairs e = eigen_descending(a.transpose() * a);
    const Eigen::Index r = nonzero_count(e.values, p.null_tolerance);
    return (a * e.vectors.leftCols(r)) *
           e.values.head(r).cwiseSqrt().cwiseInverse().asDiagonal();
  }
  const Eigenpairs e = eigen_descending(a * a.transpose());
  const Eigen::Index r = nonzero_count(e.values, p.null_tolerance);
  if (d - r >= classes - 1) return e.vectors.leftCols(r);
  // Large-sample regime: keep as null space the smallest eigen-directions of S_W holding at
  // most null_energy of the trace, and C - 1 more than the exact null space (directions in
  // which no sample varies at all, e.g. the mean that standardisation removes, separate
  // nothing) so that W has full rank.
  exact = false;
  const double budget = p.null_energy * e.values.sum();
  Eigen::Index null_dims = 0;
  double energy = 0;
  while (null_dims < d && energy + e.values[d - 1 - null_dims] <= budget)
    energy += e.values[d - 1 - null_dims++];
  null_dims = std::clamp<Eigen::Index>(null_dims, d - r + classes - 1, d);
  return e.vectors.leftCols(d - null_dims);
}

cv::Mat to_cv(const MatrixD& m) {
  cv::Mat out(static_cast<int>(m.rows()), static_cast<int>(m.cols()), CV_32F);
  Eigen::Map<RowMatrixF>(out.ptr<float>(), m.rows(), m.cols()) = m.cast<float>();
  return out;
}

double nearest_class_median(const cv::Mat& omegas) {
  std::vector<double> nearest;
  for (int i = 0; i < omegas.rows; ++i) {
    double best = std::numeric_limits<double>::infinity();
    for (int j = 0; j < omegas.rows; ++j)
      if (j != i) best = std::min(best, cv::norm(omegas.row(i), omegas.row(j), cv::NORM_L2));
    nearest.push_back(best);
  }
  std::nth_element(nearest.begin(), nearest.begin() + static_cast<std::ptrdiff_t>(nearest.size() / 2), nearest.end());
  const double m = nearest[nearest.size() / 2];
  return m > 0 && std::isfinite(m) ? m : 1.0;
}

}  // namespace

DcvTraining train_dcv(const DcvParams& p, const std::vector<LabelledFace>& faces, const FoldPlan* plan) {
  if (faces.empty()) throw std::invalid_argument("dcv: no training faces");
  const cv::Size size = faces.front().face.size();
  std::map<int, int> class_of;  // label -> class index, in label order
  for (const auto& f : faces) {
    if (f.face.type() != CV_8UC1 || f.face.size() != size)
      throw std::invalid_argument("dcv: training crops must all be 8-bit grey of one size");
    class_of.emplace(f.label, 0);
  }
  if (class_of.size() < 2) throw std::invalid_argument("dcv: needs at least two classes");
  const DcvFeatures features{p.features, p.lbp, p.standardize};
  const Eigen::Index d = feature_size(size, features), n = static_cast<Eigen::Index>(faces.size());
  if (d == 0) throw std::invalid_argument("dcv: crops too small for the features");
  std::vector<int> labels;
  for (auto& [label, index] : class_of) {
    index = static_cast<int>(labels.size());
    labels.push_back(label);
  }
  const auto classes = static_cast<Eigen::Index>(labels.size());
  Eigen::MatrixXf x(d, n);
  std::vector<int> cls(faces.size());
  for (std::size_t i = 0; i < faces.size(); ++i) {
    load_vector(faces[i].face, features, x.col(static_cast<Eigen::Index>(i)));
    cls[i] = class_of.at(faces[i].label);
  }

  // Every sample of a class has the same null-space component, so the class mean's is it.
  std::optional<DcvGram> gram;
  if (p.basis == DcvBasis::gram_schmidt && d > n) gram = DcvGram::build(x, cls, static_cast<int>(classes), plan);
  bool exact = true;
  MatrixD common;
  if (gram) {
    common = gram->common_vectors();
  } else {
    MatrixD a(d, n), means = MatrixD::Zero(d, classes);
    std::vector<double> counts(static_cast<std::size_t>(classes), 0.0);
    for (Eigen::Index i = 0; i < n; ++i) {
      means.col(cls[static_cast<std::size_t>(i)]) += x.col(i).cast<double>();
      ++counts[static_cast<std::size_t>(cls[static_cast<std::size_t>(i)])];
    }
    for (Eigen::Index c = 0; c < classes; ++c) means.col(c) /= counts[static_cast<std::size_t>(c)];
    for (Eigen::Index i = 0; i < n; ++i) a.col(i) = x.col(i).cast<double>() - means.col(cls[static_cast<std::size_t>(i)]);
    const MatrixD q = within_class_basis(a, classes, p, exact);
    common = means - q * (q.transpose() * means);
  }
  const MatrixD a_com = common.colwise() - common.rowwise().mean();
  const Eigenpairs e = eigen_descending(a_com.transpose() * a_com);
  const Eigen::Index k = nonzero_count(e.values, p.null_tolerance);
  if (k == 0) throw std::invalid_argument("dcv: the classes' common vectors coincide");
  const MatrixD w = (a_com * e.vectors.leftCols(k)) *
                    e.values.head(k).cwiseSqrt().cwiseInverse().asDiagonal();
  DcvTraining out;
  out.classifier = std::make_unique<DcvClassifier>(features, size, exact, to_cv(w),
                                                         to_cv((w.transpose() * common).transpose()), labels);
  if (gram && plan) out.held_out_derived = gram->held_out(labels, p.null_tolerance, out.held_out);
  return out;
}

DcvClassifier::DcvClassifier(const DcvParams& p, const std::vector<LabelledFace>& faces)
    : DcvClassifier(std::move(*train_dcv(p, faces).classifier)) {}

DcvClassifier::DcvClassifier(DcvFeatures features, cv::Size size, bool exact, cv::Mat w, cv::Mat omegas,
                             std::vector<int> labels)
    : features_(features),
      size_(size),
      exact_(exact),
      w_(std::move(w)),
      omegas_(std::move(omegas)),
      labels_(std::move(labels)) {
  scale_ = nearest_class_median(omegas_);
}

DcvClassifier::DcvClassifier(const cv::FileNode& node) {
  int standardize = 0, exact = 0, lbp = 0;
  node["standardize"] >> standardize;
  node["exact"] >> exact;
  node["lbp"] >> lbp;
  node["lbp_cell"] >> features_.lbp.cell;
  node["lbp_stride"] >> features_.lbp.stride;
  node["width"] >> size_.width;
  node["height"] >> size_.height;
  features_.kind = lbp != 0 ? FeatureKind::lbp : FeatureKind::pixels;
  node["w"] >> w_;
  node["omegas"] >> omegas_;
  node["labels"] >> labels_;
  features_.standardize = standardize != 0;
  exact_ = exact != 0;
  if (!omegas_.empty()) scale_ = nearest_class_median(omegas_);
  if (w_.type() != CV_32F || feature_size(size_, features_) != w_.rows || omegas_.type() != CV_32F || w_.cols != omegas_.cols ||
      static_cast<std::size_t>(omegas_.rows) != labels_.size() || labels_.empty())
    throw std::runtime_error("dcv: malformed model");
}

cv::Mat DcvClassifier::project(const cv::Mat& face) const {
  if (face.type() != CV_8UC1 || face.size() != size_)
    throw std::invalid_argument("dcv: probe crop has the wrong size or type");
  Eigen::VectorXf x(w_.rows);
  load_vector(face, features_, x);
  cv::Mat out(1, w_.cols, CV_32F);
  Eigen::Map<Eigen::RowVectorXf>(out.ptr<float>(), w_.cols) =
      x.transpose() * Eigen::Map<const RowMatrixF>(w_.ptr<float>(), w_.rows, w_.cols);
  return out;
}

std::vector<ClassDistance> DcvClassifier::distances(const cv::Mat& face) const {
  const cv::Mat omega = project(face);
  std::vector<ClassDistance> out;
  out.reserve(labels_.size());
  for (int c = 0; c < omegas_.rows; ++c)
    out.push_back({labels_[static_cast<std::size_t>(c)], cv::norm(omega, omegas_.row(c), cv::NORM_L2)});
  std::sort(out.begin(), out.end(),
            [](const ClassDistance& x, const ClassDistance& y) { return x.distance < y.distance; });
  return out;
}

void DcvClassifier::write(cv::FileStorage& fs) const {
  fs << "standardize" << static_cast<int>(features_.standardize) << "exact" << static_cast<int>(exact_)
     << "lbp" << static_cast<int>(features_.kind == FeatureKind::lbp) << "lbp_cell" << features_.lbp.cell
     << "lbp_stride" << features_.lbp.stride << "width" << size_.width << "height" << size_.height
     << "w" << w_ << "omegas" << omegas_ << "labels" << labels_;
}

}  // namespace minder::core::recognize
