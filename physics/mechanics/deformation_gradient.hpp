#pragma once
// The corrected total-Lagrangian deformation gradient (method.md §1-2):
//   F_i = sum_j V_j (x_j - x_i) (L_i^{-1} g_ij)^T = [sum_j V_j (x_j - x_i) g_ij^T] L_i^{-T},
// Fdot_i likewise with the velocities. The second form sums with the raw gradients the body
// already stores and applies the static correction once per particle, so no per-pair weights
// are stored (24 bytes per directed pair less). For x = A X the bracket is A L_i^T exactly in
// exact arithmetic, so F_i = A to round-off (the patch test).
#include <vector>

#include "framework/body.hpp"
#include "framework/simd.hpp"

namespace tlsph {

class DeformationGradient {
 public:
  DeformationGradient() = default;
  explicit DeformationGradient(const Body& body)
      : cg_(&body.gradient()), V_(&body.V()) {}

  // F_i and Fdot_i of one particle from positions x and velocities v.
  void evaluate(const NeighbourGraph& graph, Index i, const std::vector<Vec3>& x,
                const std::vector<Vec3>& v, Mat3& F, Mat3& Fdot) const {
    Mat3 A, Ad;
    const CorrectedGradient& cg = *cg_;
    const Real* V = V_->data();
#if TLSPH_SIMD
    // Column c of A is sum_j (x_j - x_i) V_j g_ij[c]: three FMAs of 3-vectors per pair for A
    // and three for Ad, where Eigen's scalar code takes 18 FMAs (bench_pair_loops,
    // BM_DeformationGradient).
    const __m256d xi = simd::load3(x[i].data()), vi = simd::load3(v[i].data());
    __m256d a0 = _mm256_setzero_pd(), a1 = a0, a2 = a0, d0 = a0, d1 = a0, d2 = a0;
    for (Offset k = graph.begin(i); k < graph.end(i); ++k) {
      const Index j = graph.neighbours[k];
      const GradientVector& g = cg.grad[k];
      const __m256d dx = _mm256_sub_pd(simd::load3(x[j].data()), xi);
      const __m256d dv = _mm256_sub_pd(simd::load3(v[j].data()), vi);
      const __m256d g0 = _mm256_set1_pd(V[j] * g[0]), g1 = _mm256_set1_pd(V[j] * g[1]),
                    g2 = _mm256_set1_pd(V[j] * g[2]);
      a0 = simd::fma(dx, g0, a0), a1 = simd::fma(dx, g1, a1), a2 = simd::fma(dx, g2, a2);
      d0 = simd::fma(dv, g0, d0), d1 = simd::fma(dv, g1, d1), d2 = simd::fma(dv, g2, d2);
    }
    simd::store3(A.col(0).data(), a0), simd::store3(A.col(1).data(), a1);
    simd::store3(A.col(2).data(), a2);
    simd::store3(Ad.col(0).data(), d0), simd::store3(Ad.col(1).data(), d1);
    simd::store3(Ad.col(2).data(), d2);
#else
    A.setZero(), Ad.setZero();
    const Vec3 xi = x[i], vi = v[i];
    for (Offset k = graph.begin(i); k < graph.end(i); ++k) {
      const Index j = graph.neighbours[k];
      const Vec3 gk = V[j] * cg.g(k);
      A.noalias() += (x[j] - xi) * gk.transpose();
      Ad.noalias() += (v[j] - vi) * gk.transpose();
    }
#endif
    const Mat3 LinvT = cg.Linv[i].transpose();
    F.noalias() = A * LinvT;
    Fdot.noalias() = Ad * LinvT;
  }
  // F_i alone (for tests and diagnostics).
  Mat3 gradient(const NeighbourGraph& graph, Index i, const std::vector<Vec3>& u) const;

 private:
  const CorrectedGradient* cg_ = nullptr;  // the body's raw gradients and L^{-1}
  const std::vector<Real>* V_ = nullptr;
};

}  // namespace tlsph
