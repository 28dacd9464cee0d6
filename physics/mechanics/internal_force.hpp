#pragma once
// The particle forces of one body, in one pass over each particle's row of the neighbour graph
// (no atomics: the graph stores every pair in both directions):
//  - stress, from the discrete energy (method.md §2):
//      f_i = sum_j V_i V_j (P_i L_i^{-1} + P_j L_j^{-1}) g_ij
//          = B_i S_i + V_i sum_j B_j g_ij,   B_i = V_i P_i L_i^{-1},  S_i = sum_j V_j g_ij,
//    (S_i is static); the pair term is antisymmetric (g_ji = -g_ij), so linear momentum is
//    conserved to round-off, and sum_i x_i x f_i = 0 because F_i P_i^T = J sigma is symmetric;
//  - hourglass control (hourglass_control.hpp) and artificial viscosity
//    (artificial_viscosity.hpp), both central pair forces.
#include <vector>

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
};

class InternalForce {
 public:
  InternalForce() = default;
  InternalForce(const Body& body, HourglassControl hourglass, ArtificialViscosity viscosity);

  void compute(const Body& body, const ForceState& s, ParticleForces& out) const;

  const HourglassControl& hourglass() const { return hourglass_; }
  const ArtificialViscosity& viscosity() const { return viscosity_; }

 private:
  std::vector<Vec3> S_;  // sum_j V_j g_ij per particle
  HourglassControl hourglass_;
  ArtificialViscosity viscosity_;
};

}  // namespace tlsph
