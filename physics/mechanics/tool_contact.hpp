#pragma once
// Penalty contact between the particles of a body and the rigid tools (method.md §2).
// A particle is a sphere of radius gap * spacing around its centre; with d the signed distance
// of the centre to the tool surface and n the tool's outward normal, the penetration is
// delta = gap * spacing - d > 0 and the normal force on the particle is
//   f_n = k delta (+ damping 2 zeta sqrt(k m) times the approach speed),  k = penalty E spacing.
// Stability: the contact spring of one particle has frequency sqrt(k/m) = sqrt(penalty E/rho)
// / spacing; with dt = cfl h / c_d this is omega dt ~ cfl (h/dr) sqrt(penalty) << 2 for
// penalty ~ 1, so the penalty is stable at the explicit step. Under a contact pressure p the
// penetration is p/(penalty E) spacing, below 1 % of the spacing for metals up to ~2 GPa.
// Tangential: Coulomb friction against the tangential velocity relative to the tool that the
// step would end with under the particle's internal forces (contact_law.hpp), capped by the force
// that stops that sliding within the step: the particle sticks while that force is within
// mu f_n; sticking (friction -1) applies it always, holding the tangential velocity at the
// tool's.
#include <limits>
#include <memory>
#include <vector>

#include "framework/tool.hpp"

namespace tlsph {

struct ContactParameters {
  Real penalty = 1.0;   // k = penalty * E * spacing (1)
  Real gap = 0.5;       // contact radius of a particle, in spacings (1)
  Real damping = 0.0;   // normal damping, fraction of critical (1)
};

// The tools' friction on each particle, kept from the force evaluation for its power at the
// velocities of the force's time, which the closing kick makes: `force` sums the tools'
// friction forces (N), `toolPower` each one's power against its tool's velocity (W), so the
// power dissipated at particle velocity v is -sum_t f_t . (v - v_tool) = toolPower - force . v.
// Empty when no tool has friction.
struct ToolFriction {
  std::vector<Vec3> force;
  std::vector<Real> toolPower;
  bool empty() const { return force.empty(); }
  void resize(std::size_t n) { force.assign(n, Vec3::Zero()), toolPower.assign(n, 0.0); }
  Real power(std::size_t i, const Vec3& v) const { return toolPower[i] - force[i].dot(v); }
};

class ToolContact {
 public:
  ToolContact() = default;
  ToolContact(ContactParameters p, Real youngsModulus, Real spacing)
      : p_(p), k_(p.penalty * youngsModulus * spacing), radius_(p.gap * spacing),
        screen_(radius_ + kScreenSlack * spacing) {}

  // Contact forces on the particles against all tools into fContact (overwritten); toolSum
  // (3 per tool) receives the sum of the forces each tool exerts on the particles. Returns the
  // number of contacts (a particle touching two tools counts twice). `friction` (unless empty)
  // receives the friction part of the forces, for the friction power (the source of the
  // friction-heating exchange). `deepest`, if given, receives the smallest signed distance of
  // a particle centre to a tool (m; negative inside; +infinity without tools), for the state
  // check that catches a body the contact failed to stop (MechanicsModule::checkState).
  // trial: each particle's trial velocity for the friction (contact_law.hpp; m/s), or empty
  // when no tool has friction.
  long compute(const std::vector<std::unique_ptr<Tool>>& tools, const std::vector<Vec3>& x,
               const std::vector<Vec3>& v, const std::vector<Real>& mass,
               const std::vector<Vec3>& trial, Real dt,
               std::vector<Vec3>& fContact, Real* toolSum, ToolFriction& friction,
               Real* deepest = nullptr) const;

  Real stiffness() const { return k_; }
  Real radius() const { return radius_; }

 private:
  // compute() screens with the tools' batched distances (Tool::signedDistances), which may
  // differ from signedDistance by a few ulps of the coordinates: every particle closer than
  // the contact radius plus this many spacings gets the exact test, enough for coordinates
  // up to ~10^9 spacings from the origin. In spacings, not radii: the gap may be zero.
  static constexpr Real kScreenSlack = 1e-6;
  // The force f of one tool on one particle at x with velocity v, mass m and trial velocity
  // `trial`, and its friction part; false (f, friction untouched) when the particle does not
  // touch the tool.
  bool forceOn(const Tool& tool, const Vec3& x, const Vec3& v, Real m, const Vec3& trial,
               Real dt, Vec3& f, Vec3& friction) const;

  ContactParameters p_;
  Real k_ = 0.0, radius_ = 0.0, screen_ = 0.0;
};

}  // namespace tlsph
