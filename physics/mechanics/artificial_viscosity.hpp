#pragma once
// Monaghan-type artificial bulk viscosity on approaching pairs, in the current configuration
// (method.md §2). For x_ij = x_i - x_j, v_ij = v_i - v_j with v_ij . x_ij < 0:
//   mu_ij = h v_ij . x_ij / (|x_ij|^2 + 0.01 h^2),
//   Pi_ij = (-alpha c_ij mu_ij + beta mu_ij^2) / rho_ij,
//   f_i   = m_i m_j Pi_ij |dW/dr(|X_ij|)| x_ij / |x_ij|,   f_j = -f_i,
// with c_ij, rho_ij the pair means of the current sound speed and density (rho0 / J). The kernel
// slope is the reference one (total Lagrangian). The force is central and antisymmetric, so it
// conserves linear and angular momentum, and it only dissipates (f . v_ij <= 0).
//
// Defaults alpha = 0.1, beta = 0. The fluid value alpha = 1 is far too strong for a metal
// flowing plastically at 1e5 /s: its viscous stress ~ alpha rho c h |div v| reaches GPa, several
// times the flow stress. In the Taylor impact (0.51 mm, hourglass 10) alpha = 1 dissipates ~25 %
// of the impact energy and shrinks the impact face diameter by ~20 %; alpha = 0.1 still damps
// the ringing behind the elastic precursor and changes the final shape by < 1 % relative to no
// viscosity. The quadratic term matters for strong gas-dynamic shocks, not for metal impact at a
// few hundred m/s.
#include <algorithm>
#include <cmath>
#include <vector>

#include "framework/body.hpp"
#include "framework/simd.hpp"

namespace tlsph {

class ArtificialViscosity {
 public:
  ArtificialViscosity() = default;
  ArtificialViscosity(const Body& body, Real alpha, Real beta);

  bool active() const { return !slope_.empty(); }

  // The pair's denominator (|x_ij|^2 + 0.01 h^2) rho |x_ij| with r = |x_ij|; the force loop
  // inverts it together with the hourglass term's |x_ij|^2 in one division (a division's latency
  // was a quarter of the force pass, bench/README.md).
  Real denominator(Real r2, Real r, Real rho) const { return (r2 + 0.01 * h_ * h_) * rho * r; }

  // Force on i from the undirected pair p = (i, j) (the force on j is its negative):
  // xij = x_i - x_j, vij = v_i - v_j; c, rho pair means; r = |x_ij|; invDen = 1 / denominator
  // (0 for coincident particles: no force). Pi / (rho r) = q (beta mu - alpha c) with
  // q = mu / (rho r) = h (v_ij . x_ij) invDen.
  // Branch-free: receding pairs (about half of them, in no predictable order) get mu = 0
  // through min(); this made the whole force pass 27 % faster than a branch that returns early
  // (bench/bench_pair_loops.cpp, BM_ForceLoop/510/2).
  Vec3 pairForce(Offset p, Real mi, Real mj, const Vec3& xij, const Vec3& vij, Real c, Real rho,
                 Real r, Real invDen) const {
    return pairCoefficient(p, mi, mj, xij, vij, c, rho, r, invDen) * xij;
  }
  // The same force as a multiple s of x_ij (f_i = s x_ij), for loops that compute the
  // coefficients of a row first and apply them after (InternalForce).
  Real pairCoefficient(Offset p, Real mi, Real mj, const Vec3& xij, const Vec3& vij, Real c,
                       Real rho, Real r, Real invDen) const {
    const Real q = h_ * std::min(vij.dot(xij), 0.0) * invDen;
    const Real mu = q * rho * r;
    return mi * mj * slope_[p] * q * (beta_ * mu - alpha_ * c);
  }
#if TLSPH_SIMD
  // pairCoefficient of the four consecutive pairs p .. p + 3, one per lane, from mimj = m_i m_j,
  // dot = v_ij . x_ij and r2 = |x_ij|^2 (the same formula; coincident particles give 0). Four
  // square roots and divisions in one instruction each: the scalar chain of one pair was most
  // of the force pass.
  __m256d pairCoefficients(Offset p, __m256d mimj, __m256d dot, __m256d r2, __m256d c,
                           __m256d rho) const {
    const __m256d zero = _mm256_setzero_pd();
    const __m256d r = _mm256_sqrt_pd(r2);
    const __m256d soft = _mm256_add_pd(r2, _mm256_set1_pd(0.01 * h_ * h_));
    const __m256d den = _mm256_mul_pd(_mm256_mul_pd(soft, rho), r);
    // 0 / 0 for coincident particles is masked to 0 by the and.
    const __m256d q = _mm256_and_pd(
        _mm256_cmp_pd(r2, zero, _CMP_GT_OQ),
        _mm256_div_pd(_mm256_mul_pd(_mm256_set1_pd(h_), _mm256_min_pd(dot, zero)), den));
    const __m256d mu = _mm256_mul_pd(_mm256_mul_pd(q, rho), r);
    const __m256d slope = _mm256_cvtps_pd(_mm_loadu_ps(slope_.data() + p));
    const __m256d bracket = _mm256_fmsub_pd(_mm256_set1_pd(beta_), mu,
                                            _mm256_mul_pd(_mm256_set1_pd(alpha_), c));
    return _mm256_mul_pd(_mm256_mul_pd(mimj, slope), _mm256_mul_pd(q, bracket));
  }
  // Without the quadratic term (beta = 0, the default) the same coefficients from the pair
  // sums cSum = c_i + c_j and rhoSum = rho_i + rho_j, whose halves cancel in c / rho, and
  // k = -alpha h m_i m_j (one constant for a body of one mass):
  //   s = k |dW/dr| min(v_ij . x_ij, 0) cSum / ((|x_ij|^2 + 0.01 h^2) rhoSum |x_ij|),
  // five instructions for four pairs fewer than pairCoefficients, and none for the pair means
  // and m_i m_j at the call site (for a body of one mass, no gather of the masses either).
  bool linear() const { return beta_ == 0.0; }
  Real linearFactor() const { return -alpha_ * h_; }  // k / (m_i m_j)
  __m256d linearPairCoefficients(Offset p, __m256d k, __m256d dot, __m256d r2, __m256d cSum,
                                 __m256d rhoSum) const {
    const __m256d zero = _mm256_setzero_pd();
    const __m256d r = _mm256_sqrt_pd(r2);
    const __m256d soft = _mm256_add_pd(r2, _mm256_set1_pd(0.01 * h_ * h_));
    const __m256d den = _mm256_mul_pd(_mm256_mul_pd(soft, rhoSum), r);
    const __m256d slope = _mm256_cvtps_pd(_mm_loadu_ps(slope_.data() + p));
    const __m256d num = _mm256_mul_pd(_mm256_mul_pd(k, slope), _mm256_mul_pd(_mm256_min_pd(dot, zero), cSum));
    // 0 / 0 for coincident particles is masked to 0 by the and.
    return _mm256_and_pd(_mm256_cmp_pd(r2, zero, _CMP_GT_OQ), _mm256_div_pd(num, den));
  }
#endif

 private:
  Real alpha_ = 0.0, beta_ = 0.0, h_ = 0.0;
  std::vector<float> slope_;  // |dW/dr| at |X_ij| per undirected pair (1/m^4), single precision
};

}  // namespace tlsph
