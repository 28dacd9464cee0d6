#pragma once
// The thermal module (method.md §3): heat conduction in the reference configuration with the
// pulled-back conductivity, volumetric sources (the "heat_source" field, written by coupling
// exchanges such as plastic heating), surface boundary conditions, integrated over each window
// by a swappable ThermalIntegrator.
//
// Fields declared on each thermal body:
//   temperature   (K)      initial: the body's initial temperature
//   heat_source   (W/m^3)  per unit reference volume; added to the right-hand side
//   surface_area  (m^2)    current surface area of the detected surface particles (0 inside)
// Fields read if another module declared them: deformation_gradient (Mat3; identity if absent).
//
// Energy balance per particle: m_i c(T_i) dT_i/dt = Q_i(T) + V_i heat_source_i + (surface
// terms), Q the symmetric conservative conduction operator of conduction_operator.hpp;
// prescribed-temperature particles have dT/dt = 0. A body contact (thermal_boundary.hpp,
// body_conductance.hpp) couples two bodies' surface particles: its diagonal part is in the
// linear coefficients with the tools' and convection's, its coupling in rhsImplicit and
// jacobianTimes. pairwiseOperator and truncatedOperator (the factorised preconditioners'
// matrices) leave the coupling out: they stay block-diagonal by body, whose pattern is fixed,
// and only the preconditioner is approximate.
#include <memory>
#include <optional>
#include <vector>

#include "framework/module.hpp"
#include "framework/surface.hpp"
#include "physics/thermal/body_conductance.hpp"
#include "physics/thermal/conduction_operator.hpp"
#include "physics/thermal/thermal_boundary.hpp"
#include "physics/thermal/thermal_integrator.hpp"
#include "physics/thermal/thermal_material.hpp"

namespace tlsph {

// Field names of the thermal module.
namespace thermal_field {
inline constexpr const char* kTemperature = "temperature";
inline constexpr const char* kHeatSource = "heat_source";
inline constexpr const char* kSurfaceArea = "surface_area";
inline constexpr const char* kDeformationGradient = "deformation_gradient";  // read only
}  // namespace thermal_field

class ThermalModule : public Module, public ThermalRhs {
 public:
  static Schema schema();
  ThermalModule(const Input& validated, Scene& scene);

  // Module
  std::string name() const override { return "thermal"; }
  // Advanced once per coupling window; its integrator takes its own steps inside it.
  ModuleRole role() const override { return ModuleRole::Windowed; }
  void initialize(Scene& scene) override;
  Real stableStep(const Scene& scene) const override;
  void advance(Scene& scene, Real t, Real dt) override;
  void checkState(const Scene& scene) const override;
  void recordHistory(const Scene& scene, HistoryRow& row) const override;
  void writeSummary(nlohmann::json& summary) const override;
  // Window count, last stable step and the integrator's state ("integrator.*").
  void saveState(ModuleArrays& state) const override;
  void restoreState(const ModuleArrays& state) override;

  const ThermalIntegrator& integrator() const { return *integrator_; }
  // Total heat content sum_i m_i c(T_i) T_i of all thermal bodies (J).
  Real heatContent() const;
  const SurfaceParticles& surface(std::size_t body) const { return bodies_[body].surface; }

  // ThermalRhs (the vector is the temperatures of all thermal bodies, concatenated).
  std::size_t size() const override { return size_; }
  void rhs(Real t, const Real* T, Real* dTdt) override;
  void rhsImplicit(Real t, const Real* T, Real* dTdt) override;
  void rhsExplicit(Real t, const Real* T, Real* dTdt) override;
  void jacobianTimes(Real t, const Real* T, const Real* v, Real* Jv) override;
  void jacobianDiagonal(Real t, const Real* T, Real* diag) override;
  void preconditionerDiagonal(Real t, const Real* T, Real* diag) override;
  void pairwiseOperator(Real t, const Real* T, Eigen::SparseMatrix<Real>& A1) override;
  void truncatedOperator(Real t, const Real* T, Eigen::SparseMatrix<Real>& A2) override;
  bool offersTruncatedOperator() const override { return true; }
  void capacity(const Real* T, Real* C) override;
  // The limit at T, from a memo of the last estimate while the window's operator holds.
  Real explicitStableStep(const Real* T) override;
  bool linear() const override { return linear_; }
  // The window's operator, boundary terms and sources are set before the integrator runs
  // (advance) and g ignores t.
  bool autonomous() const override { return true; }
  std::string describe(std::size_t i) const override;

 private:
  struct ThermalBody {
    Body* body = nullptr;
    ThermalMaterial material;
    std::vector<Real>* temperature = nullptr;
    std::vector<Real>* heatSource = nullptr;
    std::vector<Real>* surfaceArea = nullptr;
    std::vector<Real> faceArea;       // current areas of surface.faceArea's faces (m^2)
    const std::vector<Mat3>* F = nullptr;
    SurfaceParticles surface;
    ConductionOperator conduction;
    std::size_t offset = 0;           // first entry in the ODE vector
    std::vector<char> prescribed;     // 1: temperature prescribed
    std::vector<Real> prescribedValue;
    // The boundary terms linear in T: sums of h a over convection, radiation (its linear
    // form over the window), tool contact and the body contacts' diagonal (W/K), and of
    // h a T_target (W).
    std::vector<Real> linearCoefficient;
    std::vector<Real> linearTarget;
    std::vector<Real> flux;               // prescribed heat inflow (W)
    std::vector<Real> k;                  // conductivity at the current evaluation (scratch)
    std::vector<Real> Q, v;               // conduction heat rates, masked vector (scratch)
    // pairPattern: value index of pair p (pairwiseOperator and truncatedOperator)
    std::vector<std::ptrdiff_t> pairwiseEntry;
    std::vector<Real> galerkinPair;  // truncatedOperator's Galerkin entries per pair (scratch)
    // Only in a contact (with a tool or a body): the current outward normals (of
    // surface.faceNormal), contact patches and half-particle resistances of the surface
    // particles (body_conductance.hpp); in a body contact also the coupling heat rates sum
    // g T_other (W, scratch).
    std::vector<Vec3> normalNow;
    std::vector<Real> patch, resistance;
    std::vector<Real> coupling;
    // The heat balance since the first window (J): the enthalpy change of the free particles,
    // sum_i m_i int c dT (ThermalMaterial::enthalpyChange), and the heat heat_source put in
    // (plastic, friction, user exchanges). With a temperature condition, the Dirichlet
    // reactions of the last window (W per prescribed particle, scratch).
    Real enthalpyChange = 0.0, sourceHeat = 0.0;
    std::vector<Real> reaction;
    // The temperature condition (index into bcs_) each held particle's reaction is counted
    // for: the first that holds it (two may, at one value). -1: not held.
    std::vector<int> heldBy;
  };
  // What boundary condition bcs_[c] exchanged, heats_[c]: its window terms at the particles of
  // its set, rate = target - coefficient T (W; flux and source in target alone), and the heat
  // they put into its body (> 0 heating), from the integrator's time integral of T. A body
  // contact also keeps the heat into its other body.
  struct ConditionHeat {
    std::string label;              // <type>_<body>_<set>[_<other_body>_<other_set>][_k]
    std::string heatColumn, rateColumn;  // heat_<label>, heat_rate_<label> (history.csv)
    std::vector<Real> coefficient, target;  // W/K, W per bc.particles entry
    Real heat = 0.0, otherHeat = 0.0;       // J since the first window
    Real rate = 0.0, otherRate = 0.0;       // W, the mean over the last window
  };
  enum Part : int { kImplicit = 1, kExplicit = 2, kAll = 3 };
  void evaluate(const Real* T, Real* dTdt, int parts);
  // The current surface areas (and the contacts' normals, patches and resistances), the body
  // contacts' pairs, and the linear and flux terms of the boundary conditions.
  void updateBoundaryTerms(const Scene& scene);
  // A contact's conductance at particle i of tb for h (W/(m^2 K)): its patch in series with
  // the half-particle resistance, P / (1/h + r) (body_conductance.hpp), in W/K.
  static Real patchConductance(const ThermalBody& tb, Index i, Real h) {
    return seriesConductance(h, tb.patch[i], tb.resistance[i]);
  }
  void updateConduction(ThermalBody& tb);
  // After a window of length dt: each condition's heat and each body's enthalpy change and
  // source heat, from windowStart_, state_ and the integrator's temperatureIntegral().
  void accountHeat(Real dt);
  // The labels of heats_: <type>_<body>_<set> (a body contact: also _<other_body>_<other_set>),
  // numbered _2, _3, ... where two conditions would share one.
  void labelConditions();
  // summary.json thermal.heat_balance: each condition's heat, each body's balance.
  void writeHeatBalance(nlohmann::json& j) const;
  // The checkpoint array of a body contact's pairs: body_contact.<body>.<other_body>.
  std::string contactStateName(const ThermalBoundaryCondition& bc) const;
  static BodyConductance::Side conductanceSide(const ThermalBody& tb,
                                               const std::vector<Index>& particles);
  // Every body's coupling = the body contacts' sum g T_other, with T the ODE vector, or (masked)
  // each body's masked vector tb.v.
  void couple(const Real* T, bool masked);
  void gather(std::vector<Real>& T) const;
  void scatter(const std::vector<Real>& T);
  Real paperStableStep() const;
  void updatePhysicalRange(Real window);
  Real estimateStableStep(const Real* T);  // Lanczos, see the .cpp
  // J's diagonal with the conduction part from ConductionOperator::diagonal(k, Aii, drift).
  void diagonalOfJ(const Real* T, Real* diag, Real drift);
  // How far the conductivities and pulled-back conductivity factors may move before the
  // preconditioner's diagonal is recomputed.
  static constexpr Real kPreconditionerDrift = 0.02;

  // The physical range guard (checkState): every temperature must stay within the range of
  // the data (initial, prescribed, ambient and tool temperatures, the range at the first
  // window) widened by the heat put in since: per window, max_i (source power)_i / (m_i c_min)
  // times the window, up (heating) and down (cooling flux), a comparison-principle bound of the
  // conduction equation. The conduction operator is second order and not an M-matrix, so a
  // stable run may overshoot slightly (measured: none on the slab with a step start); the
  // tolerance overshoot_tolerance * range allows for that. An explicit integrator beyond its
  // limit grows geometrically, so the tolerance only decides how many windows early it stops.
  // The material table range is not used: tables are held constant beyond their ends by
  // design (thermal_material.hpp), and leaving them is a modelling matter, not an instability.
  struct PhysicalRange {
    bool set = false;
    Real dataLow = 0.0, dataHigh = 0.0;  // K: the data at the first window
    Real rise = 0.0, drop = 0.0;         // K: widening by the heat put in (taken out) so far
    Real low() const { return dataLow - drop; }
    Real high() const { return dataHigh + rise; }
    // fraction of the range, or the integrator's accepted error (acceptedError) if larger:
    // early in a coupled run the range is a few hundredths of a kelvin (measured: 0.02 K at
    // 673 K), less than ARKODE's own error at rtol 1e-6 (about 7e-4 K), which is no instability.
    Real tolerance(Real fraction, Real accepted) const {
      return std::max(fraction * (high() - low()), accepted) + 1e-9 * std::abs(high());
    }
  };

  Real rangeTolerance() const;
  std::vector<ThermalBody> bodies_;
  std::vector<Input> bcInputs_;
  std::vector<ThermalBoundaryCondition> bcs_;
  // The body contacts' pairs (ThermalBoundaryCondition::pair).
  std::vector<BodyConductance> contacts_;
  std::vector<ConditionHeat> heats_;
  std::vector<Real> windowStart_, meanT_;  // accountHeat's start state and mean temperatures
  std::unique_ptr<ThermalIntegrator> integrator_;
  std::size_t size_ = 0;
  bool linear_ = true;
  std::vector<Real> state_;
  // estimateStableStep's Lanczos vectors, kept: it runs in the time loop.
  struct LanczosWork {
    std::vector<Real> C, d, q, qPrev, z, Jz;
    std::vector<char> free;
  } lanczos_;
  // The pattern of pairwiseOperator and truncatedOperator (the diagonal and every graph pair
  // of each body), set up on the first call; the values zeroed.
  void pairPattern(Eigen::SparseMatrix<Real>& A1);
  std::vector<std::ptrdiff_t> pairwiseDiagonal_;  // pairPattern: value index of (i, i)
  long windows_ = 0;
  // Unless the integrator uses it (usesExplicitLimit), the explicit limit is estimated every
  // this many windows (advance()).
  static constexpr long kReportLimitEvery = 16;
  long limitEstimates_ = 0;    // explicit limit estimates this process made (memo misses)
  bool limitCached_ = false;   // limitCache_ is the limit at limitT_ under the current operator
  Real limitCache_ = 0.0;
  std::vector<Real> limitT_;
  Real lastStableStep_ = 0.0;
  Real lastWindow_ = 0.0;
  Real maxRatio_ = 0.0;  // largest window / explicit limit so far
  double integrationTime_ = 0.0;  // s of wall time in integrator_->advance (this process)
  Real initialHeat_ = 0.0;  // heat content at the start of the first window (J)
  Real overshootTolerance_ = 0.05;
  PhysicalRange range_;
};

}  // namespace tlsph
