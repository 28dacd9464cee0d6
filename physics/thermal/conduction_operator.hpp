#pragma once
// Heat conduction between the particles of one body, in the reference configuration
// (method.md §3), as a conservative, symmetric "Galerkin" operator built from the corrected
// gradient. Notation: V_i reference volumes, g_ij the raw kernel gradient, L_i^-1 the
// correction (framework/corrected_gradient.hpp), X_ij = X_j - X_i, K_i = k_i Khat_i the
// pulled-back conductivity with Khat_i = J F^-1 F^-T (exact pull-back, any anisotropy).
//
//  gradient   grad_i T = sum_j V_j L_i^-1 g_ij (T_j - T_i)          (the matrix G; exact for
//             linear T at every particle, the surface included)
//  energy     E(T) = 1/2 sum_m w_m V_m grad_m^T K_m grad_m + 1/2 sum_{pairs} kappa_ij r_ij^2
//  heat rate  Q_i = -dE/dT_i  (W into particle i)
//
// so Q = -A T with A = G^T W V K G + R^T kappa R symmetric positive semi-definite, constants in
// its null space: sum_i Q_i = 0 to round-off (heat conserved with adiabatic boundaries), PCG
// applies, and free surfaces are adiabatic in the weak (natural, FEM-like) sense. The first
// term is the negative adjoint of the gradient: Q_i = (G^T phi)_i with the flux-like vector
// phi_m = -w_m V_m K_m grad_m, which evaluates as
//   (G^T phi)_i = -V_i sum_j b_j . g_ij - b_i . S_i,   b_i = L_i^-T phi_i,  S_i = sum_j V_j g_ij
// (the same structure as the mechanics internal force).
//
// Stabilisation. G has the lattice checkerboard in its null space (its corrected gradient
// vanishes on symmetric neighbourhoods), so the pair term penalises the trapezoidal-rule
// residual r_ij = (T_j - T_i) - (grad_i T + grad_j T) . X_ij / 2, which is zero for every
// quadratic field with exact gradients (second order is kept; for linear fields it is zero
// exactly, everywhere). kappa_ij = c V_i V_j w_ij k_ij with w_ij = -W'(r)/r (the Brookshaw
// weight) and k_ij the harmonic mean of k_i e.Khat_i e and k_j e.Khat_j e (e = X_ij/|X_ij|).
// c = 1: on the checkerboard r_ij = T_j - T_i and the term is c/2 times the Brookshaw
// Laplacian (2 sum_j V_j w_ij (T_j - T_i) ~ Lap T), so the spurious mode decays at half the
// rate the standard SPH Laplacian gives it (damped on the explicit time scale), while on a
// smooth mode r_ij is O(h^4) relative (1D lattice symbol 4 sin^6(theta/2)). Measured on the
// slab (exact-in-time solution, 10/20/40 layers) the error changes by < 25 % for c in
// [0.25, 2] and the largest eigenvalue (explicit stiffness) rises 6 % from c = 0.5 to 1 and
// 54 % to c = 2: c = 1 is the compromise.
//
// Prescribed temperatures (Dirichlet). The particles of a temperature set sit ON the face.
//  1. Trapezoidal weight: in the energy, prescribed particles have w = 1/2 (free ones 1), so
//     the discrete domain ends at the face through the prescribed particles instead of half
//     a spacing beyond it (w = 1 leaves the solution first order: the effective face is
//     shifted by dr/2).
//  2. Row consistency: near a prescribed face the corrected-gradient band (2h) makes the row
//     sums sum_m w_m V_m dgrad_m/dT_i of free particles non-zero (the discrete boundary term
//     of the weak form, smeared over ~3 layers), so linear fields are not steady there and
//     the error is O(dr) locally (L2 order -> 1.5). Free particles within 4h of a prescribed
//     one get a conductance to the prescribed particles b,
//       Q_i += sum_b d_ib (T_b - T_i),  d_ib = omega_ib (X_i - X_b) . y_i,
//     y_i = M_i^-1 m_i, M_i = sum_b omega_ib (X_i - X_b)(X_i - X_b)^T, omega the Wendland
//     kernel of support 4h, and m_i = Q_galerkin(X)_i the row's response to the coordinate
//     fields (computed at each evaluation from the current k). This is the least-norm set of
//     d_ib that makes every linear field exactly steady on those rows. On a row whose kernel
//     support holds free surface particles, only the fields whose gradient lies along that
//     surface: y_i = (P M_i P)^+ P m_i with P the projector orthogonal to the normals of the
//     exposed faces of the row and of its free neighbours (none left, as at a corner: no
//     correction, counted in weakRows()). A field with a gradient across a free surface is
//     not steady there, and making it steady gave a cube held on one face, 4 or 5 spacings
//     thick, a field that never decays. P is built from the reference normals; under a
//     shearing deformation the kept fields carry an O(shear) normal flux. Off a lattice the
//     faces are the counted coordinate directions, which may remove more than the normal.
//     It changes only the
//     DIAGONAL of the free-free block (by -sum_b d_ib; the columns of prescribed particles are
//     not unknowns), so the Jacobian stays symmetric; rows whose diagonal would drop by more
//     than half are also left uncorrected (counted in weakRows()). Where the Galerkin rows are
//     consistent already (a prescribed particle inside the body) m_i = 0 and nothing changes.
// With 1 and 2 the slab converges at second order (see tests/verification/test_thermal_slab.cpp).
#include <cstdint>
#include <vector>

#include "framework/body.hpp"
#include "framework/surface.hpp"

namespace tlsph {

class ConductionOperator {
 public:
  static constexpr Real kDefaultStabilisation = 1.0;

  // Reference-configuration data of `body`; prescribed[i] = 1 marks prescribed temperatures.
  // stabilisation (c) > 0: the checkerboard is otherwise undamped. `surface`, the body's
  // surface particles and their exposed faces, limits the Dirichlet row correction on a free
  // surface to the fields along it (see the file comment); without it every linear field.
  void build(const Body& body, const std::vector<char>& prescribed,
             Real stabilisation = kDefaultStabilisation,
             const SurfaceParticles* surface = nullptr);
  // The pulled-back conductivity factors Khat = J F^-1 F^-T (F nullptr: identity).
  void update(const Body& body, const std::vector<Mat3>* F);

  // Q_i (W into particle i) for temperatures T and conductivities k (W/(m K)) per particle.
  // Linear in T for fixed k; no allocation. Rows of prescribed particles are computed too
  // (the caller overrides them).
  void apply(const Real* T, const Real* k, Real* Q);
  // The heat each prescribed particle b gives the body (W), the Dirichlet reaction: -Q_b, the
  // heat its row would lose to its neighbours (the rows sum to zero: the free rows receive it,
  // less what other prescribed rows take), plus the row corrections' d_ib (T_b - T_i) to the
  // free particles i that they add to those rows alone. Q is apply(T, k, Q)'s result; R is
  // written at the prescribed particles and left elsewhere. Summed over the prescribed
  // particles it is the heat the free rows receive from them, sum over free i of Q_i.
  void dirichletReactions(const Real* T, const Real* k, const Real* Q, Real* R);
  // The diagonal of A (Q = -A T + const, A_ii >= 0 normally) for fixed k: exact, including
  // the stabilisation's second-ring terms and the Dirichlet row correction.
  // Cached: recomputed after update() or when k changed.
  //   drift > 0: the cached diagonal is kept while every k_i and Khat_i (Frobenius norm) is
  //   within that fraction of the values it was computed with and the same Dirichlet rows
  //   are weak. Each term of A_ii is a conductivity times a quadratic form of Khat (or a
  //   harmonic mean of two such), so it moves by roughly the two fractions together (more
  //   for a strongly anisotropic Khat, whose smallest directional factor e.Khat e can move
  //   by up to drift |Khat|_F): for a preconditioner, which needs no more (see ThermalRhs::
  //   preconditionerDiagonal).
  void diagonal(const Real* k, Real* Aii, Real drift = 0.0);

  // The pairwise approximation of A for the sparse preconditioners of the implicit
  // integrators: A1 = sum over pairs of g_ij (e_i - e_j)(e_i - e_j)^T, with the conductance of
  // directed pair p = (i, j) (symmetric: the same for (j, i))
  //   g_ij = (1 + c/2) V_i V_j w_ij k_ij,   k_ij as in the stabilisation.
  // Why this scale: B = 2 V V w k is the Brookshaw SPH Laplacian, which A matches on smooth
  // fields (both consistent) while on the checkerboard A = (c/2) B (G vanishes there, the
  // stabilisation is left); A1 = (1 + c/2)/2 B sits in the middle, so the spectrum of A1^-1 A
  // lies in about [2c/(2+c), 4/(2+c)] ([0.67, 1.33] for c = 1, a condition number of 2). A1 is
  // an M-matrix with one ring of neighbours (A has two), so it factorises cheaply. Measured
  // on an 8^3 box with its surfaces (test_thermal_units, ThermalPreconditioner): Rayleigh
  // quotients v.A v / v.A1 v of 1.53 (smooth), 0.80 (checkerboard), 0.92 (random); on the
  // copper slab the PCG iterations change by under 10 % for 0.67 to 1.33 times this scale.
  // (Evaluated here rather than read from pairKappas: the caller fills A1 in a parallel
  // loop, where filling that cache would race.)
  Real pairConductance(Offset p, Index i, Index j, const Real* k) const {
    return (1.0 / c_ + 0.5) * pairKappa(p, i, j, k);
  }

  // The Galerkin part of A, G^T W V K G, on the graph's pairs: out[p] = its entry (i, j) for
  // each directed pair p = (i, j) (the same value for (j, i)), for conductivities k;
  // its second-ring entries (i, j two rings apart) are left out. Plus the stabilisation's own
  // pair conductances (stabilisationConductance) it is the "truncated" preconditioners'
  // matrix (ThermalRhs::truncatedOperator): on the checkerboard, which G does not see, A is
  // the stabilisation's term alone, and its pair part is the one-ring share of that term.
  // O(deg^2) per particle, like the exact diagonal; the first call after build() makes the
  // reverse pair index, and each thread keeps a dense row of n values.
  void galerkinPairEntries(const Real* k, Real* out);
  // kappa_ij of directed pair p = (i, j), the stabilisation's conductance (file comment):
  // evaluated, not cached, as pairConductance.
  Real stabilisationConductance(Offset p, Index i, Index j, const Real* k) const {
    return pairKappa(p, i, j, k);
  }

  std::size_t size() const { return n_; }
  long correctedRows() const { return static_cast<long>(corrRow_.size()); }
  // Rows next to prescribed particles left uncorrected: weak ones and those with no tangential
  // direction left.
  long weakRows() const { return weakRows_ + skippedRows_; }
  Real stabilisation() const { return c_; }

 private:
  static Real harmonic(Real a, Real b) { return a + b > 0.0 ? 2.0 * a * b / (a + b) : 0.0; }
  // kappa_p = beta_p k_ij of directed pair p = (i, j), the stabilisation's pair conductance.
  Real pairKappa(Offset p, Index i, Index j, const Real* k) const {
    return beta_[p] * harmonic(k[i] * ai_[p], k[j] * aj_[p]);
  }
  void gradients(const Real* T);
  // kappa: pairKappas(k)
  Real diagonalEntry(Index i, const Real* k, const Real* kappa, std::vector<Offset>& pos,
                     std::vector<Vec3>& c) const;
  // The diagonal entry the correction of row r adds, for its y = (P M_r P)^+ P m_r.
  Real correctionDiagonal(std::size_t r, const Vec3& y) const;
  // m_i = Q_galerkin(X)_i of corrected row r for conductivities k.
  Vec3 rowMoment(std::size_t r, const Real* k) const;
  // y_r = (P M_r P)^+ P m_r of corrected row r for conductivities k.
  Vec3 rowCorrection(std::size_t r, const Real* k) const { return corrMinv_[r] * rowMoment(r, k); }
  // rowCorrection of every corrected row for conductivities k, cached like the diagonal:
  // a row's moment is a second pass over its neighbours, and the rows do not change while
  // the operator and k do not (every right-hand side of a window).
  const std::vector<Vec3>& rowCorrections(const Real* k);
  // pairKappa of every directed pair, cached the same way: a division per pair per operator
  // and k instead of per right-hand side (and per second-ring term of the diagonal).
  const std::vector<Real>& pairKappas(const Real* k);
  // Makes k the conductivities of those two caches, dropping both when it differs from the
  // ones they hold.
  void keyConductivities(const Real* k);

  std::size_t n_ = 0;
  Real c_ = kDefaultStabilisation;
  const Body* body_ = nullptr;
  // per particle
  std::vector<Mat3> Linv_, Khat_, P_;   // P_j = w_j V_j Khat_j L_j^-1
  std::vector<Vec3> S_;                 // sum_j V_j g_ij
  std::vector<Real> w_;                 // energy weight (1, or 1/2 at prescribed particles)
  std::vector<char> prescribed_;
  // per directed pair (graph order)
  std::vector<Vec3> cg_;                // V_j L_i^-1 g_ij
  std::vector<Vec3> dX_;                // X_j - X_i
  std::vector<Real> beta_;              // c V_i V_j w_ij
  std::vector<Real> ai_, aj_;           // e.Khat_i e, e.Khat_j e
  // Dirichlet row correction: rows, their prescribed partners (CSR), omega (X_i - X_b)
  std::vector<Index> corrRow_;
  std::vector<Offset> corrOffset_;
  std::vector<Index> corrPartner_;
  std::vector<Vec3> corrC_;
  std::vector<Mat3> corrMinv_;  // (P M_r P)^+ P per corrected row
  std::vector<char> weakRow_;
  long weakRows_ = 0;
  long skippedRows_ = 0;  // (build) rows near held particles with P = 0
  std::vector<Real> cacheK_;  // the conductivities of the k-keyed caches (keyConductivities)
  bool cacheKSet_ = false;
  std::vector<Vec3> corrY_;   // rowCorrections() for cacheK_
  bool corrValid_ = false;
  std::vector<Real> kappa_;   // pairKappas() for cacheK_
  bool kappaValid_ = false;
  // work arrays (no allocation per call)
  std::vector<Vec3> grad_, b_;
  std::vector<Real> diag_, diagK_;
  std::vector<Mat3> diagKhat_;  // Khat_ when diag_ was computed
  std::vector<char> diagWeak_;  // weakRow_ when diag_ was computed
  bool diagValid_ = false;      // diag_ is A's diagonal for diagK_ and diagKhat_
  bool diagCurrent_ = false;    // ... and no update() has run since
  bool diagonalHolds(const Real* k, Real drift) const;
  // diagonalEntry's work per thread (a particle's position in the row, -1 elsewhere; the
  // row's c_ji), kept so that refreshing the diagonal every window does not allocate.
  std::vector<std::vector<Offset>> rowPos_;
  std::vector<std::vector<Vec3>> rowC_;
  // galerkinPairEntries' work per thread: a dense row, zero between rows.
  std::vector<std::vector<Real>> rowDense_;
  // galerkinPairEntries' reverse pairs: for p = (i, j), i's place in row j (from its start).
  std::vector<std::int32_t> reverse_;
  std::vector<Real> unit_;  // unit conductivities, for the weak-row test of update()
  Offset longestRow_ = 0;   // the most neighbours of any particle
  void reserveRowWork();
};

}  // namespace tlsph
