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
  // The pair factor is the mean (e^T B_i e + e^T B_j e)/2 (symmetric, so conservative). Where
  // B_i = B_j (uniform neighbourhoods) each particle's moment condition holds exactly; in the
  // band of width 2h along a surface the neighbours' B differ and it holds only approximately
  // (see the known limitation in the header).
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
