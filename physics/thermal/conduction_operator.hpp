#pragma once
// Heat conduction between the particles of one body, in the reference configuration
// (method.md §3): the rate of heat into particle i is
//   Qdot_i = sum_j G_ij k_ij (T_j - T_i),      G_ij = G_ji >= 0  (m),
// with k_ij the harmonic mean of k_i, k_j (material interfaces). Pairwise antisymmetric, so the
// total heat is conserved to round-off with adiabatic boundaries.
//
// Pair conductances. With w_ij = -W'(r)/r (>= 0) and e_ij = (X_j - X_i)/r, a pair form
//   G_ij = V_i V_j w_ij (e^T B_i e + e^T B_j e) / 2
// reproduces Div_X(K0 grad_X T) exactly for quadratic T at a particle whose neighbours satisfy
//   sum_j V_j w_ij (e^T B_i e) X_ji X_ji^T = 2 K0_i / k,   K0_i / k = J F^-1 F^-T,
// six linear equations for the six components of the symmetric B_i (the fourth moments of the
// neighbourhood, built once in the reference configuration; the right side changes with F).
// This is the Brookshaw/Cleary pair Laplacian made consistent on the actual particle lattice
// and for any (anisotropic) pulled-back conductivity: with F = I and a cubic lattice B_i = b I
// and G is the classical form 2 V_i V_j k w_ij normalised by the lattice second moment, so it
// is second order on a lattice away from the boundary. The simpler pair factor
// J |X_ij|^2/|x_ij|^2 is exact only for pairs along a principal stretch: on a cubic lattice the
// diagonal pairs make it 27-33 % wrong for a 50 % uniform stretch, hence this form.
// B_i keeps the weights positive for moderate anisotropy; a negative pair factor (strong
// anisotropy) is clamped to 0 and counted, keeping A positive semi-definite.
// Where the fourth-moment matrix is ill-conditioned (too few neighbours: thin parts) the scalar
// normalisation B_i = (2 tr K0_i / k tr L_i) I is used instead.
//
// Known limitation: B_i is solved per particle, and the pair uses the mean of B_i and B_j.
// Inside a uniform neighbourhood the two agree and the operator is second-order consistent;
// within 2h of a surface they differ and the mean satisfies neither particle's moment
// condition exactly (about 5-15 % on a lattice face/edge). Together with the truncated
// neighbourhood next to a prescribed-temperature face this leaves the slab test first order
// (see tests/verification/test_thermal_slab.cpp). A jointly solved (coupled) B in the band, a
// damped Jacobi attempt of which did not converge, or mirror (ghost) particles at Dirichlet
// faces are the candidate fixes.
#include <vector>

#include "framework/body.hpp"

namespace tlsph {

class ConductionOperator {
 public:
  // Reference-configuration data of `body`: per pair V_i V_j w_ij and the pair direction, per
  // particle the inverse fourth-moment matrix.
  void build(const Body& body);
  // Pair conductances for the deformation gradient F (nullptr: F = I).
  void update(const Body& body, const std::vector<Mat3>* F);

  // G_ij per directed pair (graph order), m. Multiply by k_ij (W/(m K)).
  const std::vector<Real>& conductance() const { return G_; }
  long clampedPairs() const { return clamped_; }
  long fallbackParticles() const { return fallback_; }

 private:
  using Vec6 = Eigen::Matrix<Real, 6, 1>;
  using Mat6 = Eigen::Matrix<Real, 6, 6>;
  std::vector<Real> base_;       // V_i V_j w_ij per directed pair
  std::vector<Vec6> direction_;  // (ex^2, ey^2, ez^2, 2 ex ey, 2 ex ez, 2 ey ez) per pair
  std::vector<Mat6> momentInverse_;
  std::vector<char> useFallback_;
  std::vector<Real> traceL_;     // tr sum_j V_j w_ij X_ji X_ji^T
  std::vector<Vec6> B_;
  std::vector<Real> G_;
  long clamped_ = 0, fallback_ = 0;
  int iterations_ = 0;

  int maxIterations_ = 0;  // the coupled band solve does not converge yet: local B only
  Real tolerance_ = 1e-10;
};

}  // namespace tlsph
