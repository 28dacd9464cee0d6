#pragma once
// Heat conduction across the contact between two thermal bodies: a gap conductance h
// (W/(m^2 K)), as Abaqus's *GAP CONDUCTANCE on a contact pair or LS-DYNA's thermal contact.
// Each pair p of facing surface particles (i of body A, j of body B) exchanges
//   q_p = g_p (T_j - T_i),  g_p = a_p / (1/h + r_i + r_j)  (W/K),
// heat into i and the same out of j, so the exchange conserves the heat exactly and its
// operator is a symmetric graph Laplacian (the thermal module's Jacobian stays symmetric in
// the capacity inner product, and its explicit-limit estimate stays valid).
//
// r_i = t_i / (2 k_i) is the conduction resistance over half the particle's thickness
// t = J V / P normal to its patch, with k at the window's start: in series with 1/h it makes
// the exchange a finite-volume flux between the two centres, so that perfect contact (h large)
// gives the continuous solution instead of forcing the centres, half a spacing either side of
// the interface, to one temperature (the test's bars: 4.6 % of the difference without it at
// 0.25 mm, 1.96 % with). For h t / k small, as at a tool's usual conductances, g_p = h a_p.
// The pairs and their areas, from the current configuration (found once per window):
// - each surface particle presents a contact patch, a disk of area P = V^(2/3) J |F^-T N| (its
//   reference cube face across its normal N, by Nanson's formula) and radius rho = sqrt(P/pi),
//   lying half its spacing s out from its centre along its current outward normal n; for a
//   particle with one exposed cube face, N is that face's direction, the direction of its
//   missing lattice neighbour (SurfaceParticles::faceNormal: the kernel-gradient normals of
//   face particles next to a rim tilt by up to 0.13), for rims and corners the surface normal;
//   the exposed faces are counted from the missing neighbours too (framework/surface.hpp), so
//   that neither depends on how the lattice is oriented;
// - the contact plane's normal e is the normal of the one of i and j with fewer exposed cube
//   faces, Side::faces (at the rim of a face, where the normals tilt towards the side face,
//   the other body's face normal), or the mean of n_i and -n_j; they face each other when n_i
//   and -n_j are both within 60 degrees of e; the distance between their patches is
//   delta = d . e - (s_i + s_j)/2, d = x_j - x_i (negative where the mechanics' penalty lets
//   the surfaces overlap), and their patches overlap by w_p,
//   the area of the lens of the two disks at the centres' offset across e;
// - the pair conducts when -(s_i + s_j)/2 <= delta <= gap + 2 % of (s_i + s_j)/2 (the slack
//   takes the few hundredths by which normals next to a rim tilt) and w_p > 0; pairs offset
//   sideways by a spacing measure their gap along such a tilted e, so faces lifted apart by
//   2-4 % of (s_i + s_j)/2 may keep a few of them (measured in review: up to 3.95 %);
// - each particle shares its patch among its pairs in proportion to w_p, and the pair's area is
//   the smaller of the two shares, a_p = min(P_i w_p / W_i, P_j w_p / W_j) (W_i the sum of w
//   over i's pairs). So no particle conducts through more than its patch, and a patch that
//   barely reaches a pair (the other body's particles beyond the rim of a face) adds only its
//   small lens.
// Why disks and shares, not the raw overlaps: the lattices need not match, and a particle of a
// staggered lattice overlaps several patches of the other; the raw lenses of matched lattices
// sum to about 1.2 P (the side neighbours' lenses), the shares to P. On flat faces (the sums
// worked out in the plane) the contact area sum_p a_p is the face's area exactly for matched,
// shifted and nested (2:1) lattices on a wider base, and within 2.2 % on the other lattices
// tried with spacings at most 2 apart (test_body_conductance; on blocks, with their rims,
// test_thermal_contact: exact). The mechanics' contact between bodies allows no more
// (BodyContact::kSpacingRatio); beyond it the area falls short, by 7 % at 4:1.
// Each contact shares a particle's patch among its own pairs: a particle touching two other
// bodies (two entries) may conduct through up to twice its patch.
// Where a body overhangs the other's edge by less than about two spacings, rim particles face
// rims: the mean of their normals tilts e by 45 degrees, and the overlap's area comes out
// wrong (review: none below half a spacing, 1.43x at 0.7, 1.11-1.15x at 0.9-1.5, exact from 2).
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "framework/types.hpp"

namespace tlsph {

// The conductance (W/K) of a contact of area a (m^2) and conductance h (W/(m^2 K)) in series
// with the conduction resistance r (m^2 K / W) of the particles next to it: a / (1/h + r).
// The contact between bodies (r = r_i + r_j) and the one with a tool (r = r_i) both use it.
inline Real seriesConductance(Real h, Real a, Real r) {
  return h > 0.0 ? h * a / (1.0 + h * r) : 0.0;  // (k = 0 makes r infinite)
}

class BodyConductance {
 public:
  // One body's surface in the current configuration. Arrays are indexed by the body's particle
  // index; only the entries of `particles` are read.
  struct Side {
    const std::vector<Vec3>* x = nullptr;       // positions (m)
    const std::vector<Vec3>* normal = nullptr;  // current outward unit normals
    const std::vector<Real>* patch = nullptr;   // contact patch areas P (m^2)
    // Exposed cube faces (1 face, 2 edge, 3 corner; SurfaceParticles::faces, from the missing
    // lattice neighbours).
    const std::vector<int>* faces = nullptr;
    // Conduction resistance from the centre to the patch, (J V / P) / (2 k) (m^2 K / W).
    const std::vector<Real>* resistance = nullptr;
    const std::vector<Index>* particles = nullptr;  // the surface particles that may conduct
    Real spacing = 0.0;                          // s (m)
    std::size_t size = 0;                        // the body's particle count
  };
  struct Pair {
    Index i = 0, j = 0;  // particle of A, of B
    Real g = 0.0;        // W/K
  };

  BodyConductance(Real conductance, Real gap) : h_(conductance), gap_(gap) {}

  // Finds the pairs and their conductances at the current positions. The buffers keep their
  // capacity: once they have reached the largest interface of the run, this allocates nothing.
  void update(const Side& a, const Side& b);

  const std::vector<Pair>& pairs() const { return pairs_; }
  Real area() const { return area_; }  // sum_p a_p (m^2)
  Real conductance() const { return conductance_; }  // sum_p g_p (W/K)
  // Adds sum_p g_p to each pair member's coefficient (the diagonal part, -g T_self).
  void addDiagonal(Real* coefA, Real* coefB) const;
  // Adds the coupling to the other body, g_p T_other, to qA (A's particles) and qB (B's), W.
  void addCoupling(const Real* TA, const Real* TB, Real* qA, Real* qB) const;
  // The pairs and totals as numbers (area, conductance, then i, j, g per pair), for a
  // checkpoint: a restart inside a window must go on with the window's pairs.
  // restore checks the array against the two bodies' sizes (InputError naming `what`).
  void save(std::vector<Real>& out) const;
  void restore(const std::vector<Real>& in, std::size_t sizeA, std::size_t sizeB,
               const std::string& what);
  // The heat flowing from A into B, sum_p g_p (T_i - T_j) (W).
  Real heatRate(const Real* TA, const Real* TB) const;

 private:
  Real h_, gap_;
  std::vector<Pair> pairs_;          // with the lens areas w_p in g until shared
  std::vector<std::pair<std::uint64_t, Index>> cells_;  // B's particles, sorted by cell key
  std::vector<Real> sumA_, sumB_;    // W_i, W_j (zero outside the pairs' particles)
  Real area_ = 0.0, conductance_ = 0.0;
};

}  // namespace tlsph
