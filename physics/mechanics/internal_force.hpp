#pragma once
// The particle forces of one body, in one pass over the undirected pairs of the neighbour graph
// (framework/undirected_pairs.hpp): each pair is evaluated once and applied to both particles,
// f_i += f_ij, f_j -= f_ij:
//  - stress, from the discrete energy (method.md §2):
//      f_ij = V_i V_j (P_i L_i^{-1} + P_j L_j^{-1}) g_ij = (V_j B_i + V_i B_j) g_ij,
//    B_i = V_i P_i L_i^{-1}; it is antisymmetric (g_ji = -g_ij), so linear momentum is conserved
//    to round-off, and sum_i x_i x f_i = 0 because F_i P_i^T = J sigma is symmetric;
//  - hourglass control (hourglass_control.hpp) and artificial viscosity
//    (artificial_viscosity.hpp), both central pair forces.
// Threads: each thread takes a contiguous block of rows of about equal work and accumulates
// into one shared array per quantity (the output itself in the general loop; padded slots,
// read out into it, in the vectorised one), writing only its own rows there; the pairs that
// reach past them go to the thread's compact spill, added once all threads are done
// (framework/row_blocks.hpp). The result does not depend on scheduling for a given team.
#include <vector>

#include "framework/prefetch_schedule.hpp"
#include "framework/row_blocks.hpp"
#include "framework/simd.hpp"
#include "framework/thread_busy.hpp"
#include "framework/undirected_pairs.hpp"
#include "physics/mechanics/artificial_viscosity.hpp"
#include "physics/mechanics/hourglass_control.hpp"

namespace tlsph {

struct ParticleForces {
  std::vector<Vec3> total;      // stress + hourglass + viscosity (N)
  std::vector<Vec3> hourglass;  // hourglass part, for its work (N)
  std::vector<Vec3> viscous;    // viscous part, for its dissipation (N)
  void resize(std::size_t n) {
    total.assign(n, Vec3::Zero());
    hourglass.assign(n, Vec3::Zero());
    viscous.assign(n, Vec3::Zero());
  }
};

// The current per-particle state the forces depend on.
struct ForceState {
  const std::vector<Vec3>& x;     // positions (m)
  const std::vector<Vec3>& v;     // velocities (m/s)
  const std::vector<Mat3>& F;     // deformation gradients
  const std::vector<Mat3>& B;     // V_i P_i L_i^{-1} (N m)
  const std::vector<Real>& mass;  // inertial (possibly scaled) masses (kg)
  const std::vector<Real>& c;     // sound speeds (m/s)
  const std::vector<Real>& rho;   // current densities (kg/m^3)
  const std::vector<Real>& hourglassModulus;  // M_i of hourglass_control.hpp (Pa)
  Real uniformMass;  // commonValue(mass): the mass of every particle, or 0 if they differ (kg)
};

class InternalForce {
 public:
  InternalForce() = default;
  InternalForce(const Body& body, HourglassControl hourglass, ArtificialViscosity viscosity);

  // Not reentrant: uses this object's accumulators and spills. `body` is the constructor's.
  // With `busy`, each thread's time in the pair loop (up to the barrier before the spills are
  // added) is added to it.
  void compute(const Body& body, const ForceState& s, ParticleForces& out,
               ThreadBusy* busy = nullptr) const;

  const HourglassControl& hourglass() const { return hourglass_; }
  const PrefetchSchedule& prefetchSchedule() const { return prefetch_; }
  const ArtificialViscosity& viscosity() const { return viscosity_; }

 private:
  UndirectedPairs pairs_;
  PrefetchSchedule prefetch_;  // of the undirected rows: built from pairs_, declared after it
  // The split of the rows over the current team and, per thread, its spill (row_blocks.hpp):
  // rebuilt when the team changes (the graph is static), so the time loop does not allocate.
  mutable RowBlocks blocks_;
  mutable std::vector<ParticleForces> spill_;  // of the general loop
  // The vectorised two-phase loop for stress and viscosity without hourglass control
  // (internal_force.cpp; machines without AVX2 run the general loop). Per thread: the
  // viscosity coefficients of the current row, sized to the longest row on the first call.
  mutable std::vector<std::vector<Real>> rowCoefficients_;
  // Its stress and viscous accumulators, in 32-byte slots for one aligned load and store per
  // update: one slot per particle, and the threads' spills.
  struct PaddedForces {
    Vec4Array stress, viscous;
    void resize(std::size_t n) { stress.assign(n, Vec4Slot{}), viscous.assign(n, Vec4Slot{}); }
  };
  mutable PaddedForces shared_;
  mutable std::vector<PaddedForces> paddedSpill_;
  // Splits the rows over `team` threads and sizes `spill` (of the loop that runs) for them, if
  // not done yet. Called by one thread of the team.
  template <class Spill>
  void splitRows(const NeighbourGraph& graph, int team, std::vector<Spill>& spill) const;
  void computeStressAndViscosity(const Body& body, const ForceState& s, ParticleForces& out,
                                 ThreadBusy* busy) const;
  HourglassControl hourglass_;
  ArtificialViscosity viscosity_;
};

}  // namespace tlsph
