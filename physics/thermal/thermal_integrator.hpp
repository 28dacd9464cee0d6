#pragma once
// Time integrators of the temperature ODE dT/dt = g(t, T) (method.md §3), swappable by name
// from one line of the case file, e.g. `integrator: {type: arkode-dirk, rtol: 1e-6}`.
// Only the arkode_*.cpp files include SUNDIALS: the rest of tlsph sees this interface.
#include <memory>
#include <string>
#include <vector>

#include <Eigen/SparseCore>
#include <nlohmann/json.hpp>

#include "framework/output/module_state.hpp"
#include "framework/registry.hpp"

namespace tlsph {

// The right-hand side of the temperature ODE, as the thermal module provides it. The ODE has
// the structure C dT/dt = -A T + b(t, T) with C the lumped heat capacity (diagonal, > 0), A the
// symmetric positive semi-definite conduction (+ linear surface exchange) operator and b the
// sources. Rows of prescribed-temperature particles are dT/dt = 0: their Jacobian rows AND
// columns are dropped so that the Jacobian stays symmetric in the C inner product.
class ThermalRhs {
 public:
  virtual ~ThermalRhs() = default;
  virtual std::size_t size() const = 0;
  // Full right-hand side g = gImplicit + gExplicit.
  virtual void rhs(Real t, const Real* T, Real* dTdt) = 0;
  // The stiff part (conduction, convection, radiation, contact: linear in T over a window) and
  // the rest (sources, prescribed fluxes), for IMEX splitting.
  virtual void rhsImplicit(Real t, const Real* T, Real* dTdt) = 0;
  virtual void rhsExplicit(Real t, const Real* T, Real* dTdt) = 0;
  // J v with J = d gImplicit / dT at T (properties frozen at T: exact when they are constant).
  virtual void jacobianTimes(Real t, const Real* T, const Real* v, Real* Jv) = 0;
  // The diagonal of J (<= 0).
  virtual void jacobianDiagonal(Real t, const Real* T, Real* diag) = 0;
  // The diagonal the Jacobi preconditioner uses: J's, or one computed recently, within a few
  // per cent of it. Any positive diagonal keeps the preconditioner SPD; how close it is
  // changes the Krylov iterations, hence the answer only within the linear solver's
  // tolerance (not bit for bit: see reset_every_window).
  virtual void preconditionerDiagonal(Real t, const Real* T, Real* diag) {
    jacobianDiagonal(t, T, diag);
  }
  // A sparse symmetric positive semi-definite approximation A1 of A (J = -C^-1 A), for the
  // factorised preconditioners: the pairwise conductances of ConductionOperator::
  // pairConductance plus the linear surface exchange on the diagonal, both triangles stored.
  // Rows and columns of prescribed particles are zero. The first call (A1 not n x n) sets up
  // the pattern; later calls overwrite the values in place.
  virtual void pairwiseOperator(Real t, const Real* T, Eigen::SparseMatrix<Real>& A1) = 0;
  // A closer sparse approximation A2 on the same pattern, for the `truncated` preconditioners:
  // off the diagonal, A's Galerkin part truncated to one ring of neighbours
  // (ConductionOperator::galerkinPairEntries) plus the stabilisation's pair conductances; on
  // the diagonal what makes each row's sum A's over the free particles (the second ring's
  // entries lumped there, so that A2 and A agree on a constant field). The Newton matrices
  // C + g A2 are within about [0.8, 1.25] of C + g A on the copper slab, where A1's span
  // [0.67, 2.3] (bench/README.md, twenty-fifth pass; test_thermal_units, ThermalPreconditioner,
  // on a box). Not an M-matrix, and not definite by construction (the integrator falls back to
  // A1 if its factorisation fails). Only where offersTruncatedOperator(); elsewhere it throws
  // SetupError.
  virtual void truncatedOperator(Real t, const Real* T, Eigen::SparseMatrix<Real>& A2);
  virtual bool offersTruncatedOperator() const { return false; }
  // The lumped heat capacity C_i = m_i c(T_i) (J/K): J = -C^-1 A is symmetric in the inner
  // product weighted by C, which the implicit integrators use to keep PCG applicable.
  virtual void capacity(const Real* T, Real* C) = 0;
  // The forward-Euler stability limit at T (s), 2 / lambda_max(-J) with a margin (the thermal
  // module's estimate: Lanczos, see ThermalModule::estimateStableStep).
  virtual Real explicitStableStep(const Real* T) = 0;
  // True when g is linear in T (constant properties): implicit solvers need one Newton step.
  virtual bool linear() const = 0;
  // True when g does not depend on t within one ThermalIntegrator::advance call (the
  // sources and boundary data are frozen over the window): an integrator may then reuse
  // g(T) for a state T it has evaluated before in the same call.
  virtual bool autonomous() const { return false; }
  // For error messages: which body, particle and position entry i of T is.
  virtual std::string describe(std::size_t i) const = 0;
};

struct IntegratorStats {
  long steps = 0;
  long rhsEvaluations = 0;  // as the integrator asked for them
  long rhsReused = 0;       // of those, answered from a memo (no evaluation)
  long linearIterations = 0;
  long nonlinearIterations = 0;
  long failedSteps = 0;  // error-test and convergence failures
  long resets = 0;
  // ARKODE steps whose temperature integral fell back to the trapezoid of the step's ends
  // (their stages were not all recorded: temperatureIntegral).
  long quadratureFallbacks = 0;
  nlohmann::json toJson() const;
  // As restart state ("stats.steps", ...).
  void save(StateWriter& w) const;
  void restore(const StateReader& r);
};

class ThermalIntegrator {
 public:
  static constexpr const char* category = "thermal-integrator";
  virtual ~ThermalIntegrator() = default;
  virtual std::string name() const = 0;
  // Advances T from t to t + dt. T may have been changed outside (e.g. adiabatic heating)
  // since the last call: integrators with history detect that and restart from T.
  virtual void advance(ThermalRhs& rhs, Real t, Real dt, std::vector<Real>& T) = 0;
  // The time integral of each temperature over the last advance() window, int T dt (K s),
  // from the method's own steps: the thermal module turns it into the heat each boundary
  // condition exchanged, which is linear in T over a window (its heat balance). Forward
  // Euler's sum of step x T at each step's start and the ARKODE integrators' sum over each
  // step's stages weighted by the method's b (arkode_integrators.cpp) are the integrals their
  // updates imply for a right-hand side linear in T, so with constant properties the balance
  // closes to round-off.
  virtual const std::vector<Real>& temperatureIntegral() const { return integral_; }
  // Tells the integrator that the problem itself changed (the window's sources, the
  // deformation's operator): called before every window after the first. A method that keeps
  // a right-hand side evaluated in the last window must drop it (arkode-erk restarts: ARKODE's
  // ERKStep would take the new window's first stage from the old one).
  virtual void problemChanged() {}
  virtual IntegratorStats stats() const = 0;
  virtual nlohmann::json summary() const;
  // True when the method is stable at any step on the stiff (conduction) part: the implicit
  // integrators. The thermal module's range guard words its hint by it.
  virtual bool unconditionallyStable() const { return false; }
  // True when advance() asks rhs.explicitStableStep on every window (forward Euler's
  // substeps). The thermal module then estimates the limit at the start of every window (its
  // memo serves the integrator's request); otherwise it only samples it for the report
  // (ThermalModule::advance). An error-controlled method needs none: ARKODE's ERK finds the
  // stable step itself.
  virtual bool usesExplicitLimit() const { return false; }
  // The temperature error (K) the method accepts by design at temperatures of magnitude
  // Tscale: for the error-controlled ARKODE integrators ten times their local tolerance
  // rtol Tscale + atol, a choice, not a bound (the error test bounds a weighted RMS over all
  // particles per step, so one particle may exceed it by up to sqrt(N), and steps add up;
  // measured: 1.5x on the 0.5 mm forging); 0 for forward Euler, whose error is not
  // controlled. The range guard does not call an excursion within it unstable, so a loose
  // rtol widens the guard with it (rtol 1e-3 at 673 K: 6.7 K), as the user asked for that
  // error; a growing instability still leaves it.
  virtual Real acceptedError(Real /*Tscale*/) const { return 0.0; }
  // Restart state (step size, history, statistics), saved by the thermal module under
  // "integrator."; see Module::saveState. Called between windows only.
  virtual void saveState(ModuleArrays& state) const {}
  virtual void restoreState(const ModuleArrays& state) {}

 protected:
  std::vector<Real> integral_;  // temperatureIntegral()
};

using ThermalIntegratorRegistry = Registry<ThermalIntegrator>;

}  // namespace tlsph
