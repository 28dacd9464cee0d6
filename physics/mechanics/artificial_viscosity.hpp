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

namespace tlsph {

class ArtificialViscosity {
 public:
  ArtificialViscosity() = default;
  ArtificialViscosity(const Body& body, Real alpha, Real beta);

  bool active() const { return !slope_.empty(); }

  // Force on i from its k-th pair: xij = x_i - x_j, vij = v_i - v_j; c, rho pair means.
  // Branch-free: receding pairs (about half of them, in no predictable order) get mu = 0
  // through min(); this made the whole force pass 27 % faster than a branch that returns early
  // (bench/bench_pair_loops.cpp, BM_ForceLoop/510/2).
  Vec3 pairForce(Offset k, Real mi, Real mj, const Vec3& xij, const Vec3& vij, Real c,
                 Real rho) const {
    const Real dot = std::min(vij.dot(xij), 0.0);
    const Real r2 = xij.squaredNorm();
    const Real mu = h_ * dot / (r2 + 0.01 * h_ * h_);
    const Real Pi = -alpha_ * c * mu + beta_ * mu * mu;
    return (mi * mj * Pi * slope_[k] / (rho * std::sqrt(r2))) * xij;
  }

 private:
  Real alpha_ = 0.0, beta_ = 0.0, h_ = 0.0;
  std::vector<Real> slope_;  // |dW/dr| at |X_ij| per directed pair (1/m^4)
};

}  // namespace tlsph
