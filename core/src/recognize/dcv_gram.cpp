#include "dcv_gram.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace minder::core::recognize {

namespace {

using MatrixD = Eigen::MatrixXd;
using VectorD = Eigen::VectorXd;

// Median over classes of the distance to the nearest other class (rows of `omegas`), as
// DcvClassifier::distance_scale() measures it on the model.
double nearest_class_median(const MatrixD& omegas) {
  std::vector<double> nearest;
  for (Eigen::Index i = 0; i < omegas.rows(); ++i) {
    double best = std::numeric_limits<double>::infinity();
    for (Eigen::Index j = 0; j < omegas.rows(); ++j)
      if (j != i) best = std::min(best, (omegas.row(i) - omegas.row(j)).norm());
    nearest.push_back(best);
  }
  std::nth_element(nearest.begin(), nearest.begin() + static_cast<std::ptrdiff_t>(nearest.size() / 2), nearest.end());
  const double m = nearest[nearest.size() / 2];
  return m > 0 && std::isfinite(m) ? m : 1.0;
}

}  // namespace

std::optional<DcvGram> DcvGram::build(const Eigen::MatrixXf& x, const std::vector<int>& cls, int classes,
                                      const FoldPlan* plan) {
  DcvGram g;
  g.cls_ = cls;
  g.classes_ = classes;
  if (plan) g.plan_ = *plan;
  const auto samples = static_cast<int>(cls.size());
  g.ref_.assign(static_cast<std::size_t>(classes), -1);
  for (int i = 0; i < samples; ++i)
    if (g.ref_[static_cast<std::size_t>(cls[static_cast<std::size_t>(i)])] < 0)
      g.ref_[static_cast<std::size_t>(cls[static_cast<std::size_t>(i)])] = i;
  // Coordinates fold by fold (samples never held out last), so that a fold's held-out
  // differences form one contiguous block.
  const auto fold_of = [&](int i) {
    const auto& h = plan ? plan->holding_out[static_cast<std::size_t>(i)] : std::nullopt;
    return h ? *h : std::numeric_limits<std::size_t>::max();
  };
  for (int i = 0; i < samples; ++i)
    if (g.ref_[static_cast<std::size_t>(cls[static_cast<std::size_t>(i)])] != i) g.sample_.push_back(i);
  std::stable_sort(g.sample_.begin(), g.sample_.end(), [&](int a, int b) { return fold_of(a) < fold_of(b); });
  g.coord_.assign(static_cast<std::size_t>(samples), -1);
  for (std::size_t k = 0; k < g.sample_.size(); ++k) g.coord_[static_cast<std::size_t>(g.sample_[k])] = static_cast<int>(k);
  const auto n = static_cast<Eigen::Index>(g.sample_.size());
  if (n == 0) return std::nullopt;

  g.d_.resize(x.rows(), n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const int i = g.sample_[static_cast<std::size_t>(k)];
    g.d_.col(k) = x.col(i) - x.col(g.ref_[static_cast<std::size_t>(cls[static_cast<std::size_t>(i)])]);
  }
  g.xref_.resize(x.rows(), classes);
  for (int c = 0; c < classes; ++c) g.xref_.col(c) = x.col(g.ref_[static_cast<std::size_t>(c)]).cast<double>();

  // The Gram in float (the one N²d step; float doubles the SIMD width), factored in double.
  Eigen::MatrixXf gram_f = Eigen::MatrixXf::Zero(n, n);
  gram_f.selfadjointView<Eigen::Lower>().rankUpdate(g.d_.transpose());
  const MatrixD gram = gram_f.cast<double>();
  Eigen::LLT<MatrixD> llt(gram.selfadjointView<Eigen::Lower>());
  if (llt.info() != Eigen::Success) return std::nullopt;
  // A factorisation that only just succeeded would turn float rounding into the answer.
  const VectorD diag = llt.matrixL().toDenseMatrix().diagonal();
  if (diag.minCoeff() < 1e-4 * diag.maxCoeff()) return std::nullopt;
  g.l_ = llt.matrixL();

  const MatrixD dt_xref = (g.d_.transpose() * g.xref_.cast<float>()).cast<double>();
  g.zref_ = llt.solve(dt_xref);
  g.common_gram_ = g.xref_.transpose() * g.xref_ - dt_xref.transpose() * g.zref_;
  return g;
}

MatrixD DcvGram::common_vectors() const { return xref_ - d_.cast<double>() * zref_; }

bool DcvGram::held_out(const std::vector<int>& labels, double null_tolerance,
                       std::vector<HeldOutDistance>& out) const {
  out.clear();
  if (!plan_) return false;
  const FoldPlan& plan = *plan_;
  const auto n = static_cast<Eigen::Index>(sample_.size());
  const auto cls_of = [&](int i) { return cls_[static_cast<std::size_t>(i)]; };
  const auto coord_of = [&](int i) { return coord_[static_cast<std::size_t>(i)]; };

  // Ind: n×C indicator of each class's coordinates; V = G⁻¹ Ind; IV = Indᵀ V; IZ = Indᵀ Zref.
  MatrixD ind = MatrixD::Zero(n, classes_);
  for (Eigen::Index k = 0; k < n; ++k) ind(k, cls_of(sample_[static_cast<std::size_t>(k)])) = 1.0;
  const auto lower = l_.triangularView<Eigen::Lower>();
  MatrixD v = lower.solve(ind);
  lower.transpose().solveInPlace(v);
  const MatrixD iv = ind.transpose() * v;
  const MatrixD iz = ind.transpose() * zref_;

  for (std::size_t f = 0; f < plan.folds; ++f) {
    std::vector<int> held;
    for (std::size_t i = 0; i < plan.holding_out.size(); ++i)
      if (plan.holding_out[i] == f) held.push_back(static_cast<int>(i));
    if (held.empty()) continue;
    // This fold's block of coordinates [s, s + b) and the classes whose reference it holds out.
    Eigen::Index s = n, b = 0;
    std::vector<int> ref_held;
    for (const int i : held) {
      if (coord_of(i) < 0) {
        ref_held.push_back(cls_of(i));
      } else {
        s = std::min<Eigen::Index>(s, coord_of(i));
        ++b;
      }
    }
    const auto r = static_cast<Eigen::Index>(ref_held.size());
    const auto in_block = [&](int i) { return coord_of(i) >= s && coord_of(i) < s + b; };

    // (G⁻¹)_HH from columns s.. of L⁻¹, which vanish above row s.
    MatrixD gi_hh(b, b);
    if (b > 0) {
      const Eigen::Index m = n - s;
      const MatrixD linv = l_.bottomRightCorner(m, m).triangularView<Eigen::Lower>().solve(MatrixD::Identity(m, b));
      gi_hh = linv.transpose() * linv;
    }
    // K = E_H Mh + [0 | Ind_R]: Mh = [I_b | −1_{H_c} per class c in R].
    MatrixD mh = MatrixD::Zero(b, b + r);
    mh.leftCols(b).setIdentity();
    MatrixD nf = MatrixD::Zero(b, b + r);  // E_Hᵀ [0 | V_R]
    for (Eigen::Index j = 0; j < r; ++j) {
      const int c = ref_held[static_cast<std::size_t>(j)];
      for (Eigen::Index k = 0; k < b; ++k)
        if (cls_of(sample_[static_cast<std::size_t>(s + k)]) == c) mh(k, b + j) = -1.0;
      nf.col(b + j) = v.block(s, c, b, 1);
    }
    MatrixD kgk = mh.transpose() * gi_hh * mh + mh.transpose() * nf + nf.transpose() * mh;
    for (Eigen::Index a = 0; a < r; ++a)
      for (Eigen::Index c = 0; c < r; ++c)
        kgk(b + a, b + c) += iv(ref_held[static_cast<std::size_t>(a)], ref_held[static_cast<std::size_t>(c)]);

    // The samples whose fold projections are needed: one training sample per class (its
    // residual is the fold's common vector), then the held-out ones.
    std::vector<int> probes;
    for (int c = 0; c < classes_; ++c) {
      int t = ref_[static_cast<std::size_t>(c)];
      if (plan.holding_out[static_cast<std::size_t>(t)] == f)
        for (std::size_t i = 0; i < cls_.size(); ++i)
          if (cls_[i] == c && plan.holding_out[i] != f) {
            t = static_cast<int>(i);
            break;
          }
      probes.push_back(t);
    }
    probes.insert(probes.end(), held.begin(), held.end());
    const auto m = static_cast<Eigen::Index>(probes.size());
    // q_u = Kᵀ G⁻¹ Dᵀ u, with G⁻¹ Dᵀ x_i = Zref_c + e_coord(i).
    MatrixD zh(b, m), q(b + r, m);
    MatrixD zi(r, m);
    for (Eigen::Index j = 0; j < m; ++j) {
      const int u = probes[static_cast<std::size_t>(j)];
      const int c = cls_of(u);
      zh.col(j) = zref_.block(s, c, b, 1);
      if (in_block(u)) zh(coord_of(u) - s, j) += 1.0;
      for (Eigen::Index a = 0; a < r; ++a) {
        const int rc = ref_held[static_cast<std::size_t>(a)];
        zi(a, j) = iz(rc, c) + (coord_of(u) >= 0 && c == rc ? 1.0 : 0.0);
      }
    }
    q = mh.transpose() * zh;
    q.bottomRows(r) += zi;
    const MatrixD correction = q.transpose() * kgk.ldlt().solve(q);

    // The fold's common-vector Gram and the held-out samples' products with the common vectors.
    MatrixD cc(classes_, classes_), bh(classes_, m - classes_);
    for (int a = 0; a < classes_; ++a) {
      for (int c = 0; c < classes_; ++c) cc(a, c) = common_gram_(a, c) + correction(a, c);
      for (Eigen::Index h = classes_; h < m; ++h)
        bh(a, h - classes_) = common_gram_(a, cls_of(probes[static_cast<std::size_t>(h)])) + correction(a, h);
    }
    // As in training: W spans the centred common vectors; Ω = Λ^-½ Vᵀ Jb for b = (products).
    const MatrixD centre = MatrixD::Identity(classes_, classes_) - MatrixD::Constant(classes_, classes_, 1.0 / classes_);
    const Eigen::SelfAdjointEigenSolver<MatrixD> es(centre * cc * centre);
    if (es.info() != Eigen::Success) return false;
    const VectorD values = es.eigenvalues().reverse();
    const MatrixD vectors = es.eigenvectors().rowwise().reverse();
    if (values.size() == 0 || values[0] <= 0) return false;
    const Eigen::Index k =
        std::count_if(values.begin(), values.end(), [&](double x) { return x > null_tolerance * values[0]; });
    const MatrixD proj = values.head(k).cwiseSqrt().cwiseInverse().asDiagonal() * vectors.leftCols(k).transpose() * centre;
    const MatrixD omegas = (proj * cc).transpose();   // C×k
    const MatrixD probes_omega = (proj * bh).transpose();  // held×k
    const double unit = nearest_class_median(omegas);
    for (Eigen::Index h = 0; h < probes_omega.rows(); ++h) {
      const int own = cls_of(probes[static_cast<std::size_t>(classes_ + h)]);
      HeldOutDistance d{labels[static_cast<std::size_t>(own)], 0.0, std::nullopt};
      for (int c = 0; c < classes_; ++c) {
        const double dist = (probes_omega.row(h) - omegas.row(c)).norm() / unit;
        if (c == own) d.genuine = dist;
        else if (!d.stranger || dist < d.stranger->distance) d.stranger = ClassDistance{labels[static_cast<std::size_t>(c)], dist};
      }
      out.push_back(d);
    }
  }
  return true;
}

}  // namespace minder::core::recognize
