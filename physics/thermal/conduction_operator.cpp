#include "physics/thermal/conduction_operator.hpp"

#include <algorithm>

namespace tlsph {

void ConductionOperator::build(const Body& body) {
  const Index n = static_cast<Index>(body.size());
  const auto& X = body.X();
  const auto& V = body.V();
  const auto& graph = body.graph();
  const Kernel& kernel = body.kernel();
  base_.resize(graph.numPairs());
  direction_.resize(graph.numPairs());
  momentInverse_.resize(n);
  useFallback_.assign(n, 0);
  traceL_.assign(n, 0.0);
  B_.resize(n);
  G_.assign(graph.numPairs(), 0.0);
  long fallback = 0;
#pragma omp parallel for schedule(static) reduction(+ : fallback)
  for (Index i = 0; i < n; ++i) {
    Mat6 M = Mat6::Zero();
    Real traceL = 0.0;
    for (Offset k = graph.begin(i); k < graph.end(i); ++k) {
      const Index j = graph.neighbours[k];
      const Vec3 d = X[j] - X[i];
      const Real r = d.norm();
      const Real w = r > 0.0 ? -kernel.derivative(r) / r : 0.0;
      const Vec3 e = d / r;
      Vec6 s;
      s << e.x() * e.x(), e.y() * e.y(), e.z() * e.z(), 2 * e.x() * e.y(), 2 * e.x() * e.z(),
          2 * e.y() * e.z();
      direction_[k] = s;
      base_[k] = V[i] * V[j] * w;
      Vec6 row;  // components (xx, yy, zz, xy, xz, yz) of X_ji X_ji^T
      row << d.x() * d.x(), d.y() * d.y(), d.z() * d.z(), d.x() * d.y(), d.x() * d.z(),
          d.y() * d.z();
      M += (V[j] * w) * row * s.transpose();
      traceL += V[j] * w * r * r;
    }
    traceL_[i] = traceL;
    if (bandUsesLattice_) {
      Vec3 deficiency = Vec3::Zero();
      for (Offset k = graph.begin(i); k < graph.end(i); ++k)
        deficiency += V[graph.neighbours[k]] * body.gradient().grad[k];
      if (deficiency.norm() * kernel.h() > 1e-8) {  // near the surface: full-lattice moments
        const Real dr = std::cbrt(V[i]);
        const int R = static_cast<int>(std::ceil(kernel.support() / dr));
        M = Mat6::Zero();
        traceL = 0.0;
        for (int a = -R; a <= R; ++a)
          for (int b = -R; b <= R; ++b)
            for (int c = -R; c <= R; ++c) {
              const Vec3 d(a * dr, b * dr, c * dr);
              const Real r = d.norm();
              if (r == 0.0 || r >= kernel.support()) continue;
              const Real w = -kernel.derivative(r) / r;
              const Vec3 e = d / r;
              Vec6 s, row;
              s << e.x() * e.x(), e.y() * e.y(), e.z() * e.z(), 2 * e.x() * e.y(),
                  2 * e.x() * e.z(), 2 * e.y() * e.z();
              row << d.x() * d.x(), d.y() * d.y(), d.z() * d.z(), d.x() * d.y(), d.x() * d.z(),
                  d.y() * d.z();
              M += (V[i] * w) * row * s.transpose();
              traceL += V[i] * w * r * r;
            }
        traceL_[i] = traceL;
      }
    }
    Eigen::JacobiSVD<Mat6> svd(M);
    const auto& sv = svd.singularValues();
    if (sv(0) > 0.0 && sv(5) > 1e-3 * sv(0)) {
      momentInverse_[i] = M.inverse();
    } else {
      useFallback_[i] = 1;
      ++fallback;
    }
  }
  fallback_ = fallback;
}

void ConductionOperator::update(const Body& body, const std::vector<Mat3>* F) {
  const Index n = static_cast<Index>(body.size());
  const auto& graph = body.graph();
  const auto& X = body.X();
  const auto& V = body.V();
  std::vector<Vec6> target(n);  // 2 K0_i / k as (xx, yy, zz, xy, xz, yz)
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    Mat3 K = Mat3::Identity();  // K0 / k = J F^-1 F^-T
    if (F) {
      const Mat3& f = (*F)[i];
      const Mat3 finv = f.inverse();
      K = f.determinant() * finv * finv.transpose();
    }
    target[i] << 2 * K(0, 0), 2 * K(1, 1), 2 * K(2, 2), 2 * K(0, 1), 2 * K(0, 2), 2 * K(1, 2);
    if (useFallback_[i]) {
      const Real b = traceL_[i] > 0.0 ? K.trace() * 2.0 / traceL_[i] : 0.0;
      B_[i] << b, b, b, 0, 0, 0;
    } else {
      B_[i] = momentInverse_[i] * target[i];
    }
  }
  // The pair factor is the mean (e^T B_i e + e^T B_j e)/2, so particle i's moment condition
  //   sum_j V_j w_ij (s_ij . (B_i + B_j))/2 X_ji X_ji^T = 2 K0_i/k,  i.e.
  //   M_i B_i + sum_j N_ij B_j = 4 K0_i/k,   N_ij B_j = V_j w_ij X_ji X_ji^T (s_ij . B_j),
  // couples neighbours. Where the B_j are all equal (inside a uniform neighbourhood) the local
  // solution B_i = M_i^-1 2 K0_i satisfies it; in the band of width 2h along the surface, where
  // the neighbourhoods differ, a damped Jacobi iteration (omega = 1/2, which converges since
  // the iteration matrix I - omega (I + M^-1 N) has its spectrum in [0, 1) for these kernel
  // graphs) solves the coupled system from the local solution.
  std::vector<Vec6> next(n);
  const Real omega = 0.5;
  iterations_ = 0;
  for (int it = 0; it < maxIterations_; ++it) {
    Real change = 0.0, scale = 0.0;
#pragma omp parallel for schedule(static) reduction(max : change, scale)
    for (Index i = 0; i < n; ++i) {
      if (useFallback_[i]) {
        next[i] = B_[i];
        continue;
      }
      Vec6 coupled = Vec6::Zero();
      for (Offset k = graph.begin(i); k < graph.end(i); ++k) {
        const Index j = graph.neighbours[k];
        const Vec3 d = X[j] - X[i];
        Vec6 row;
        row << d.x() * d.x(), d.y() * d.y(), d.z() * d.z(), d.x() * d.y(), d.x() * d.z(),
            d.y() * d.z();
        coupled += (base_[k] / V[i] * direction_[k].dot(B_[j])) * row;
      }
      const Vec6 local = momentInverse_[i] * (2.0 * target[i] - coupled);
      next[i] = (1.0 - omega) * B_[i] + omega * local;
      change = std::max(change, (next[i] - B_[i]).cwiseAbs().maxCoeff());
      scale = std::max(scale, B_[i].cwiseAbs().maxCoeff());
    }
    std::swap(B_, next);
    ++iterations_;
    if (change <= tolerance_ * scale) break;
  }
  long clamped = 0;
#pragma omp parallel for schedule(static) reduction(+ : clamped)
  for (Index i = 0; i < n; ++i)
    for (Offset k = graph.begin(i); k < graph.end(i); ++k) {
      const Index j = graph.neighbours[k];
      const Real factor = 0.5 * direction_[k].dot(B_[i] + B_[j]);
      if (factor < 0.0) ++clamped;
      G_[k] = base_[k] * std::max(0.0, factor);
    }
  clamped_ = clamped / 2;  // each pair is stored twice
}

}  // namespace tlsph
