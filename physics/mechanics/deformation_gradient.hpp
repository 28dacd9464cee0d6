#pragma once
// The corrected total-Lagrangian deformation gradient (method.md §1-2):
//   F_i = sum_j V_j (x_j - x_i) (L_i^{-1} g_ij)^T = [sum_j V_j (x_j - x_i) g_ij^T] L_i^{-T},
// Fdot_i likewise with the velocities. The second form sums with the raw gradients the body
// already stores and applies the static correction once per particle, so no per-pair weights
// are stored (24 bytes per directed pair less). For x = A X the bracket is A L_i^T exactly in
// exact arithmetic, so F_i = A to round-off (the patch test).
#include <type_traits>
#include <vector>

#include "framework/body.hpp"
#include "framework/prefetch_schedule.hpp"
#include "framework/simd.hpp"

namespace tlsph {

class DeformationGradient {
 public:
  DeformationGradient() = default;
  explicit DeformationGradient(const Body& body)
      : cg_(&body.gradient()),
        V_(&body.V()),
        uniformVolume_(body.uniformVolume()),
        prefetch_(PrefetchSchedule::build(body.graph(), nullptr)) {}

  const PrefetchSchedule& prefetchSchedule() const { return prefetch_; }

  // F_i of one particle from positions x. The same sum over velocities is Fdot_i, and the
  // mechanics step takes Fdot_i = (F_i^{n+1} - F_i^n) / dt instead: F is linear in the positions
  // and the drift is x^{n+1} = x^n + dt v^{n+1/2}, so the two agree to round-off (of order
  // 1e-16 |x| / (h dt)) and the pair loop runs once, over positions only.
  void deformation(const NeighbourGraph& graph, Index i, const std::vector<Vec3>& x,
                   Mat3& F) const {
#if TLSPH_SIMD
    Mat3 A;
    const CorrectedGradient& cg = *cg_;
    const Real* V = V_->data();
    // Column c of A is sum_j [(x_j - x_i) V_j] g_ij[c]: the bracket once per pair, then three
    // FMAs of 3-vectors with g_ij[c] broadcast from memory (CompactGradients::component),
    // where Eigen's scalar code takes nine. Alternate pairs go to two sets of accumulators, so that
    // six FMA chains are in flight instead of three (an FMA's latency is four cycles).
    // The gradients' form (corrected_gradient.hpp) is chosen once per particle, not per pair.
    // A body of one volume V (a lattice fill) sums (x_j - x_i) g_ij^T and scales by V once:
    // one multiplication per pair less.
    const bool uniform = uniformVolume_ > 0.0;
    cg.withGradients([&](const auto& grad) {
      auto sum = [&](auto uniformTag) {
        constexpr bool kUniform = decltype(uniformTag)::value;
        const __m256d xi = simd::load3(x[i].data());
        // The positions the rows `lead` ahead will read and are likely not in the cache.
        for (Offset q = prefetch_.begin(i); q < prefetch_.end(i); ++q) {
          const Index j = prefetch_.particles[q];
          prefetchObject(x[j]);
          if constexpr (!kUniform) prefetchObject(V[j]);
        }
        __m256d a0 = _mm256_setzero_pd(), a1 = a0, a2 = a0, b0 = a0, b1 = a0, b2 = a0;
        auto add = [&](Offset k, __m256d& c0, __m256d& c1, __m256d& c2) {
          const Index j = graph.neighbours[k];
          __m256d dx = _mm256_sub_pd(simd::load3(x[j].data()), xi);
          if constexpr (!kUniform) dx = _mm256_mul_pd(dx, _mm256_set1_pd(V[j]));
          c0 = simd::fma(dx, _mm256_set1_pd(grad.component(k, 0)), c0);
          c1 = simd::fma(dx, _mm256_set1_pd(grad.component(k, 1)), c1);
          c2 = simd::fma(dx, _mm256_set1_pd(grad.component(k, 2)), c2);
        };
        const Offset end = graph.end(i);
        Offset k = graph.begin(i);
        for (; k + 2 <= end; k += 2) add(k, a0, a1, a2), add(k + 1, b0, b1, b2);
        if (k < end) add(k, a0, a1, a2);
        simd::store3(A.col(0).data(), _mm256_add_pd(a0, b0));
        simd::store3(A.col(1).data(), _mm256_add_pd(a1, b1));
        simd::store3(A.col(2).data(), _mm256_add_pd(a2, b2));
      };
      if (uniform)
        sum(std::true_type{});
      else
        sum(std::false_type{});
    });
    if (uniform) A *= uniformVolume_;
    F.noalias() = A * cg.Linv[i].transpose();
#else
    F = cg_->vectorGradient(i, x, *V_, graph);  // the framework's scalar form of the same sum
#endif
  }

 private:
  const CorrectedGradient* cg_ = nullptr;  // the body's raw gradients and L^{-1}
  const std::vector<Real>* V_ = nullptr;
  Real uniformVolume_ = 0.0;  // Body::uniformVolume
  PrefetchSchedule prefetch_;  // of the directed rows (framework/prefetch_schedule.hpp)
};

}  // namespace tlsph
