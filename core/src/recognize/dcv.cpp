#include <minder/core/recognize/dcv.hpp>
#include <minder/core/recognize/features.hpp>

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

// The paper's Gram–Schmidt alternative for the small-sample regime, without an eigen
// decomposition: one column per class is dropped from A (each class's differences sum to zero,
// so the rest span the same range of S_W), leaving A' with full column rank; then
// QQᵀx = A'(A'ᵀA')⁻¹A'ᵀx, with a Cholesky factorisation of A'ᵀA' (Q = A'R⁻¹ is exactly
// Gram–Schmidt on the columns of A'). Empty when A'ᵀA' is numerically singular (duplicate
// samples); the caller then takes the eigen route.
std::optional<MatrixD> common_by_gram_schmidt(const MatrixD& a, const std::vector<bool>& spare,
                                              const MatrixD& means) {
  std::vector<Eigen::Index> keep;
  for (Eigen::Index i = 0; i < a.cols(); ++i)
    if (!spare[static_cast<std::size_t>(i)]) keep.push_back(i);
  if (keep.empty()) return means;
  MatrixD reduced(a.rows(), static_cast<Eigen::Index>(keep.size()));
  for (std::size_t j = 0; j < keep.size(); ++j) reduced.col(static_cast<Eigen::Index>(j)) = a.col(keep[j]);
  MatrixD gram(reduced.cols(), reduced.cols());
  gram.setZero();
  gram.selfadjointView<Eigen::Lower>().rankUpdate(reduced.transpose());
  const Eigen::LLT<MatrixD> llt(gram.selfadjointView<Eigen::Lower>());
  if (llt.info() != Eigen::Success) return std::nullopt;
  // Reject a factorisation that only just succeeded: its solve would be noise.
  const VectorD diag = llt.matrixLLT().diagonal();
  if (diag.minCoeff() < 1e-6 * diag.maxCoeff()) return std::nullopt;
  return MatrixD(means - reduced * llt.solve(reduced.transpose() * means));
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

DcvClassifier::DcvClassifier(const DcvParams& p, const std::vector<LabelledFace>& faces)
    : features_{p.features, p.lbp, p.standardize} {
  if (faces.empty()) throw std::invalid_argument("dcv: no training faces");
  const cv::Size size = faces.front().face.size();
  std::map<int, std::vector<Eigen::Index>> by_label;
  for (std::size_t i = 0; i < faces.size(); ++i) {
    const cv::Mat& f = faces[i].face;
    if (f.type() != CV_8UC1 || f.size() != size)
      throw std::invalid_argument("dcv: training crops must all be 8-bit grey of one size");
    by_label[faces[i].label].push_back(static_cast<Eigen::Index>(i));
  }
  if (by_label.size() < 2) throw std::invalid_argument("dcv: needs at least two classes");
  size_ = size;
  if (feature_size(size, features_) == 0) throw std::invalid_argument("dcv: crops too small for the features");

  const Eigen::Index d = feature_size(size, features_), n = static_cast<Eigen::Index>(faces.size());
  const auto classes = static_cast<Eigen::Index>(by_label.size());
  MatrixD a(d, n);     // within-class differences, filled column by column
  MatrixD means(d, classes);
  std::vector<bool> spare(static_cast<std::size_t>(n), false);  // one column per class
  Eigen::Index c = 0;
  for (const auto& [label, members] : by_label) {
    labels_.push_back(label);
    for (Eigen::Index i : members) load_vector(faces[static_cast<std::size_t>(i)].face, features_, a.col(i));
    VectorD mean = VectorD::Zero(d);
    for (Eigen::Index i : members) mean += a.col(i);
    mean /= static_cast<double>(members.size());
    for (Eigen::Index i : members) a.col(i) -= mean;
    spare[static_cast<std::size_t>(members.back())] = true;
    means.col(c++) = mean;
  }

  // Every sample of a class has the same null-space component, so the class mean's is it.
  std::optional<MatrixD> by_gs;
  if (p.basis == DcvBasis::gram_schmidt && d > n) by_gs = common_by_gram_schmidt(a, spare, means);
  MatrixD common;
  if (by_gs) {
    common = std::move(*by_gs);
  } else {
    const MatrixD q = within_class_basis(a, classes, p, exact_);
    common = means - q * (q.transpose() * means);
  }
  const MatrixD a_com = common.colwise() - common.rowwise().mean();
  const Eigenpairs e = eigen_descending(a_com.transpose() * a_com);
  const Eigen::Index k = nonzero_count(e.values, p.null_tolerance);
  if (k == 0) throw std::invalid_argument("dcv: the classes' common vectors coincide");
  const MatrixD w = (a_com * e.vectors.leftCols(k)) *
                    e.values.head(k).cwiseSqrt().cwiseInverse().asDiagonal();
  w_ = to_cv(w);
  omegas_ = to_cv((w.transpose() * common).transpose());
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
