#pragma once
// The mechanical energy balance of a run (all in J, summed over the bodies):
//   E_kin + E_int + E_hg + E_visc + E_contact = E_kin0 + W_tools + W_bc
// E_int is integrated on the material side, sum V (P^n + P^{n+1})/2 : Fdot dt, and splits into
// the plastic dissipation sum sigma_y dep J V and the stored (elastic) part. The other terms are
// the work absorbed by the hourglass, viscous and contact forces (the trapezoidal work
// dt v^{n+1/2} . (f^n + f^{n+1})/2, the one that matches the kick-drift-kick update), the work
// of the tools (contact force times tool velocity) and of the velocity constraints. E_friction,
// a part of E_contact as the plastic dissipation is of E_int (not to be added to it), is the
// work the friction forces absorb, sum dt f_t^{n+1} . (v_tool - v^{n+1}) over the contacts:
// force and velocity at the same time, which is the trapezoidal work of E_contact regrouped by
// force at constant dt. It differs from the friction's share of E_contact by O(dt) where dt
// changes and by half a step's power at the ends of a run. It is the heat the friction-heating
// exchange hands on (with partition 1).
// The balance error is |E_kin + E_int + E_hg + E_visc + E_contact - E_kin0 - W_tools - W_bc|
// divided by the largest energy put in so far, max(E_kin0 + W_tools + W_bc).
// Kick-drift-kick changes the kinetic energy by exactly the trapezoidal work plus
// dt^2/8 sum (|f^{n+1}|^2 - |f^n|^2)/m per step (over the free components). That sum, the
// integration defect, is O(dt^2) and bounded (it telescopes at constant dt); it is reported
// separately, and imbalance() - integrationDefect is zero to round-off exactly when the forces
// are the derivative of the discrete energy the stress update integrates: the sharp test of
// the force/stress consistency.
// The energy guard (EnergyGuard): a stable run keeps the balance error at the level of the
// O(dt^2) integration defect (the Taylor impact: 0.3 %); an unstable one creates energy from
// nothing and the error grows without bound. The guard stops the run once the error exceeds
// `bound` (default 5 %, mechanics.energy_error_bound) after `warmupSteps` steps counted from
// the first step that put energy in: before, the scale (the largest input so far) is zero or
// round-off (a body at rest that a tool reaches at step 80 showed 8 % at the contact step,
// falling to 0.3 % as the input grew).
// Kinetic energy uses the inertial (mass-scaled) masses: with mass scaling the run conserves
// that energy, and kinetic_internal_ratio shows whether it stays small in quasi-static runs.
#include <string>

#include <nlohmann/json.hpp>

#include "framework/history.hpp"

namespace tlsph {

struct EnergyAccount {
  Real kinetic = 0.0, initialKinetic = 0.0;
  Real internal = 0.0, plastic = 0.0;
  Real hourglass = 0.0, viscous = 0.0, contact = 0.0;
  Real toolWork = 0.0, bcWork = 0.0;
  Real maxInput = 0.0;
  Real integrationDefect = 0.0;
  Real friction = 0.0;  // part of contact

  Real elastic() const { return internal - plastic; }
  Real input() const { return initialKinetic + toolWork + bcWork; }
  Real imbalance() const {
    return kinetic + internal + hourglass + viscous + contact - input();
  }
  Real balanceError() const;
  void updateMaxInput() { maxInput = std::max(maxInput, std::abs(input())); }

  void record(HistoryRow& row) const;
  nlohmann::json summary() const;
};

struct EnergyGuard {
  Real bound = 0.05;       // largest balance error of a stable run (0: no guard)
  long warmupSteps = 50;   // steps before the guard applies
  bool violated(const EnergyAccount& e, long steps) const {
    return bound > 0.0 && steps >= warmupSteps && e.balanceError() > bound;
  }
  // "energy balance error 0.31 > bound 0.05 (kinetic ... J, internal ... J, ...)" for messages.
  std::string describe(const EnergyAccount& e) const;
};

}  // namespace tlsph
