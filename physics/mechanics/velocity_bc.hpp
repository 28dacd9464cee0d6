#pragma once
// Prescribed-velocity boundary conditions on particle sets: each entry of the module's
// `boundary_conditions` list names a body and a particle set and prescribes some velocity
// components (vx, vy, vz), the whole vector (velocity) or all zero (fixed: true). The
// constrained components are set after every kick, so the particles move exactly with the
// prescribed velocity; the reaction force of the constraint is minus the other forces on those
// components, and its work is the BC work of the energy balance.
//
// Reaction force of an entry (what a die holding the set applies to the body, N): over the
// particles and components the entry prescribes, R = sum_i (m_i dv_i/dt - f_i), f_i the total
// force of the step (stress, hourglass, viscosity, contact). The prescribed velocities are
// constant in time, so m dv/dt of a prescribed component is zero and R = -sum f_i. A component
// prescribed by two entries belongs to the later one (its value is the one imposed).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "framework/body.hpp"

namespace tlsph {

class VelocityConstraints {
 public:
  VelocityConstraints() = default;
  explicit VelocityConstraints(std::size_t n) : mask_(n, 0), value_(n, Vec3::Zero()) {}

  // Schema of one entry of `boundary_conditions`.
  static Schema schema();
  // Adds a validated entry whose body is `body` (the caller matched the body name).
  void add(const Body& body, const Input& entry);

  bool empty() const { return count_ == 0; }
  // Bit c of mask(i) is set when component c of particle i is prescribed.
  std::uint8_t mask(Index i) const { return mask_[i]; }
  const Vec3& value(Index i) const { return value_[i]; }

  // Imposes the prescribed components on v (once, at set-up: the time loop imposes them per
  // particle inside its own loops, with impose).
  void apply(std::vector<Vec3>& v) const;
  // The same for particle i alone.
  void impose(Index i, Vec3& vi) const {
    for (int c = 0; c < 3; ++c)
      if (mask_[i] & (1u << c)) vi[c] = value_[i][c];
  }
  // Power of the constraint reaction of particle i: the sum over its constrained components of
  // v_c * (-f_c) (W).
  Real reactionPower(Index i, const Vec3& vi, const Vec3& fi) const {
    Real p = 0.0;
    for (int c = 0; c < 3; ++c)
      if (mask_[i] & (1u << c)) p -= vi[c] * fi[c];
    return p;
  }

  // The entries in the order they were added, with their names (the entry's `name`, or
  // <body>_<set>) and reaction forces from the total forces of the step (N; zero on the
  // components an entry does not prescribe).
  std::size_t entries() const { return names_.size(); }
  const std::string& entryName(std::size_t e) const { return names_[e]; }
  Vec3 reaction(std::size_t e, const std::vector<Vec3>& force) const;

 private:
  std::vector<std::uint8_t> mask_;
  std::vector<Vec3> value_;
  std::vector<std::array<int, 3>> owner_;  // per particle and component: the entry, or -1
  std::vector<Index> constrained_;  // particles with any prescribed component
  std::vector<std::string> names_;          // per entry
  std::size_t count_ = 0;
};

}  // namespace tlsph
