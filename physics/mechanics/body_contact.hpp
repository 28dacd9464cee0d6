#pragma once
// Penalty contact between the particles of different bodies, so that bodies of one mechanics
// module do not pass through each other (LS-DYNA's SPH parts and LAMMPS's smd/hertz pair style
// interact likewise). Particle i of one body and j of another touch when their centres are
// closer than R = r_i + r_j, r = gap * spacing of its body (the contact radius of
// tool_contact.hpp); they then feel the law of contact_law.hpp with
//   pen = R - |x_i - x_j|,  n = (x_i - x_j) / |x_i - x_j|,  vrel = v_i - v_j,
//   vtrial = trial_i - trial_j  (each particle's trial velocity, v + dt f / m with the internal
//            forces and its prescribed components, contact_law.hpp),
//   ms = 1 / (n_i / m_i + n_j / m_j)  (the stick mass: n_i the pairs particle i has with the
//            other body; a particle whose velocity is prescribed in full drops out, since the
//            friction cannot move it),
//   k = k_i k_j / (k_i + k_j)  (the two particles' springs k = penalty E spacing in series),
//   m = m_i m_j / (m_i + m_j)  (the reduced mass, for the damping).
// So a body pressed against its mirror image feels what it feels against a rigid plane at the
// mirror plane: the pair's penetration is twice a particle's at the wall, and k half the
// wall's. Every pair force is evaluated from both sides with the operands swapped, which
// negates it exactly (contact_law.hpp): momentum is conserved to the round-off of the sums, and
// the two sides run in parallel without sharing a write. The friction power, the
// friction-heating exchange's source, is shared half and half; it is taken after the closing
// kick (computeFrictionPower), with the velocities of the forces' time.
// Search, each step: the particles of a body within R of the other body's bounding box are the
// pair's candidates; each side's candidates are sorted by cell (cells of edge >= R) and each
// candidate looks up the other side's in its 27 cells. Interfaces are thin, so a step costs a
// pass over the positions (the bounding boxes) and work on the interface only. The buffers are
// sized when the bodies are added: compute() does not allocate.
// Self-contact (a body folding onto itself) is not detected.
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "physics/mechanics/tool_contact.hpp"

namespace tlsph {

class BodyContact {
 public:
  // One body's part: its name (for messages), positions, velocities, inertial masses and the
  // friction's trial velocities (read at each compute), the particles whose velocity is
  // prescribed in every component (1; null: none), contact radius r (m) and particle spring
  // k (N/m).
  struct Side {
    std::string name;
    const std::vector<Vec3>* x = nullptr;
    const std::vector<Vec3>* v = nullptr;
    const std::vector<Real>* mass = nullptr;
    const std::vector<Vec3>* trial = nullptr;  // trial velocities (needed with friction)
    Real radius = 0.0, stiffness = 0.0;
    const std::vector<std::uint8_t>* prescribed = nullptr;
  };
  // The touching pair whose centres are closest relative to their contact distance R.
  struct Closest {
    Real ratio = std::numeric_limits<Real>::infinity();  // |x_i - x_j| / R
    int a = -1, b = -1;                                   // the two sides
    Index i = 0, j = 0;                                   // particle of a, of b
    Real reach = 0.0;                                     // their R (m)
  };

  // Centres closer than this fraction of R in a run: the contact did not hold the bodies
  // apart. A pair pressed at p has pen / R = 2 p / (penalty E): the Taylor impact at 400 m/s a
  // rod comes to 0.75.
  static constexpr Real kOverlapRatio = 0.5;
  // At the start, closer than this: the bodies overlap, and the penalty would throw them apart
  // (two resting blocks 40 % into each other left at 680 m/s). The tolerance admits fills whose
  // end layers sit a little inside half a spacing (the Taylor rod's: 0.996).
  static constexpr Real kStartRatio = 0.99;
  // Spacings of two bodies in contact at most this far apart: the gaps of a square face of
  // the coarser body are spacing / sqrt(2) wide, and a particle of the finer one passes through
  // when contact_gap (s_fine + s_coarse) is smaller, i.e. below s_coarse / 2.4 at gap 0.5.
  static constexpr Real kSpacingRatio = 2.0;

  BodyContact(Real damping, Real friction) : damping_(damping), friction_(friction) {}
  // Returns the side's index (0, 1, ... in the order added).
  int add(Side side);

  // The forces between every two sides at their current positions and velocities (dt: the step,
  // for the friction cap). Returns the number of touching particle pairs.
  long compute(Real dt);
  // The friction power of the pairs of the last compute, -f_t . (v_i - v_j) with the forces of
  // that compute and the current velocities: called once the velocities are at the forces'
  // time (the step's closing kick). The law's vrel, and so f_t, is that of compute() (its
  // velocities are kept). Returns the total over all pairs (W); nothing without friction.
  Real computeFrictionPower(Real dt);
  // Adds side k's contact forces from the last compute to `force`.
  void addTo(int k, std::vector<Vec3>& force) const;
  // Writes side k's share of the friction power from computeFrictionPower into `power` (every
  // particle: zero where it touches nothing).
  void frictionPowerTo(int k, std::vector<Real>& power) const;

  int sides() const { return static_cast<int>(sides_.size()); }
  const Side& side(int k) const { return sides_[static_cast<std::size_t>(k)]; }
  // The force on side a from side b (a < b) at the last compute (N).
  Vec3 pairForce(int a, int b) const { return pairForce_[pairIndex(a, b)]; }
  const Closest& closest() const { return closest_; }
  long touching() const { return touching_; }

 private:
  using Key = std::uint64_t;
  struct Buffers {
    std::vector<std::pair<Key, Index>> cand;  // candidates, sorted by cell
    std::vector<Vec3> force;                  // per particle (zero outside `listed`)
    std::vector<Real> power;
    std::vector<Vec3> vHalf;                  // compute()'s velocities (with friction)
    std::vector<std::uint32_t> pairs;         // touching pairs with the current other side
    std::vector<std::uint8_t> mark;           // 0 untouched, 1 touched in this pass, 2 listed
    std::vector<Index> listed;                // the particles with a force
  };
  // The law (contact_law.hpp) on particle i of side `from` against j of side `to`, at
  // d = x_i - x_j (|d| = dist > 0, their reach R and spring k) with relative velocity w.
  Vec3 pairLaw(int from, Index i, int to, Index j, const Vec3& d, Real dist, Real reach, Real k,
               const Vec3& w, Real dt, Vec3& friction) const;
  // The pairs' number of side `from`'s candidates with side `to`'s (friction's stick mass).
  void countPass(int from, int to);
  // The stick mass of particle i of side a and j of side b (the header's ms): the same bits
  // from either side.
  Real stickMass(int a, Index i, int b, Index j) const {
    auto share = [this](int k, Index p) {
      const Side& s = side(k);
      if (s.prescribed && (*s.prescribed)[p]) return 0.0;
      return buf_[static_cast<std::size_t>(k)].pairs[p] / (*s.mass)[p];
    };
    const Real inverse = share(a, i) + share(b, j);
    if (inverse > 0.0) return 1.0 / inverse;
    const Real mi = (*side(a).mass)[i], mj = (*side(b).mass)[j];  // both prescribed: any
    return mi * mj / (mi + mj);
  }
  std::size_t pairIndex(int a, int b) const {
    return static_cast<std::size_t>(a) * sides_.size() + static_cast<std::size_t>(b);
  }
  void clearForces();
  // The forces between sides a and b, or (power) their friction power.
  void contactPair(int a, int b, Real dt, bool power);
  // Forces on the candidates of side `from` by those of side `to` (both sorted); adds the
  // resultant on `from` to `sum`.
  void pass(int from, int to, Real dt, Vec3& sum, long& touching, Closest& closest);
  // The friction power of side `from`'s candidates against side `to`'s, half of each pair's.
  void powerPass(int from, int to, Real dt);

  Real damping_, friction_;
  std::vector<Side> sides_;
  std::vector<Buffers> buf_;
  std::vector<Vec3> pairForce_;                      // sides x sides, a < b used
  std::vector<std::pair<Vec3, Vec3>> box_;           // bounding boxes at this compute
  Vec3 origin_ = Vec3::Zero();                       // of the cells of the current pair
  Real cell_ = 0.0;
  Closest closest_;
  long touching_ = 0;
  Real frictionPower_ = 0.0;
  int lastCollected_ = -1;  // pairIndex of the last pair whose candidates compute() collected
};

}  // namespace tlsph
