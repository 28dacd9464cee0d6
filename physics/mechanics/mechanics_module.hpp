#pragma once
// The mechanics module: corrected total-Lagrangian SPH for elastic-plastic solids (method.md
// §2), explicit kick-drift-kick (velocity Verlet) time integration, rigid-tool contact,
// velocity boundary conditions and an energy balance.
//
// One step (advance), for every body it acts on:
//   1. kick   v^{n+1/2} = v^n + dt/2 f^n / m, then the prescribed velocity components;
//   2. drift  x^{n+1} = x^n + dt v^{n+1/2}; the tools move to t + dt;
//   3. F^{n+1} (corrected gradient) and Fdot^{n+1/2} = (F^{n+1} - F^n) / dt, which is the
//      gradient of v^{n+1/2} because F is linear in x; stress update (Jaumann, EOS, radial
//      return), P = J sigma F^{-T};
//   4. forces f^{n+1}: stress + hourglass + viscosity, then contact with the tools and between
//      the bodies (body_contact.hpp, for all bodies before any is kicked: it reads v^{n+1/2});
//   5. kick   v^{n+1} = v^{n+1/2} + dt/2 f^{n+1} / m, then the prescribed components;
//   6. energy account.
// On the way, steps 2, 3 and 5 check the values they make (finite x, v, sigma, J > 0) and
// steps 3 and 5 compute the stable step's first pass, which stableStep() and checkState()
// then use instead of two more passes over the particles (byproductsFresh_ below). Hence:
// after initialize(), only this module writes positions, velocity, deformation_gradient,
// cauchy_stress and jacobian; other modules, exchanges and callers read them.
//
// Fields declared on each body (the contract with the coupling layer):
//   velocity (m/s), deformation_gradient (1), cauchy_stress (Pa), plastic_strain (1),
//   plastic_strain_increment (1, dep of the last step), plastic_strain_rate (1/s),
//   flow_stress (Pa), material_temperature (K, read by the flow stress; initial = the body's
//   initial temperature; the coupling layer writes it), thermal_strain_rate (1/s, alpha dT/dt,
//   written by the coupling layer, default 0), jacobian (1), friction_power (W per particle,
//   dissipated by tool friction at the end of the last step: the friction force times the
//   sliding velocity, both at that time), body_friction_power (W per particle, its half of the
//   friction between bodies, likewise; in the frames with body contact).
// Initial velocity: the module's `initial_velocity` list, or write the velocity field after
// construction and before initialize() (the cauchy_stress field likewise for a pre-stress).
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "framework/module.hpp"
#include "framework/section_timer.hpp"
#include "framework/thread_busy.hpp"
#include "physics/mechanics/body_contact.hpp"
#include "physics/mechanics/deformation_gradient.hpp"
#include "physics/mechanics/energy_accounting.hpp"
#include "physics/mechanics/internal_force.hpp"
#include "physics/mechanics/mechanical_material.hpp"
#include "physics/mechanics/stress_update.hpp"
#include "physics/mechanics/tool_contact.hpp"
#include "physics/mechanics/velocity_bc.hpp"

namespace tlsph {

namespace field {
inline constexpr const char* kVelocity = "velocity";
inline constexpr const char* kDeformationGradient = "deformation_gradient";
inline constexpr const char* kCauchyStress = "cauchy_stress";
inline constexpr const char* kPlasticStrain = "plastic_strain";
inline constexpr const char* kPlasticStrainIncrement = "plastic_strain_increment";
inline constexpr const char* kPlasticStrainRate = "plastic_strain_rate";
inline constexpr const char* kFlowStress = "flow_stress";
inline constexpr const char* kMaterialTemperature = "material_temperature";
inline constexpr const char* kThermalStrainRate = "thermal_strain_rate";
inline constexpr const char* kJacobian = "jacobian";
inline constexpr const char* kFrictionPower = "friction_power";  // W per particle, at tools
// W per particle: its half of the friction power of its pairs with other bodies' particles.
inline constexpr const char* kBodyFrictionPower = "body_friction_power";
}  // namespace field

class MechanicsModule : public Module {
 public:
  MechanicsModule(const Input& validated, Scene& scene);
  ~MechanicsModule() override;
  static Schema schema();

  std::string name() const override { return "mechanics"; }
  void initialize(Scene& scene) override;
  Real stableStep(const Scene& scene) const override;
  std::string describeStableStep(const Scene& scene) const override;
  void advance(Scene& scene, Real t, Real dt) override;
  void checkState(const Scene& scene) const override;
  void recordHistory(const Scene& scene, HistoryRow& row) const override;
  void writeSummary(nlohmann::json& summary) const override;
  void printPlan(std::ostream& os) const override;
  // The private per-particle state of every body (stresses P and B, the forces of the last step
  // that the next kick uses, sound speeds, densities, stretches, hourglass moduli, thermal
  // Jacobians, energy densities), the energy account, the tool force sums, the counters.
  void saveState(ModuleArrays& state) const override;
  void restoreState(const ModuleArrays& state) override;

  const EnergyAccount& energy() const { return energy_; }
  long steps() const { return steps_; }

 private:
  struct BodyState;
  // The sound speed stableStep uses before initialize() has computed each particle's (m/s).
  Real startSoundSpeed(const BodyState& b) const;
  // The step limit of the moving tools (cfl h / |v_tool|), and the tool and body that set it
  // (null and infinity without moving tools).
  struct ToolLimit {
    Real dt = std::numeric_limits<Real>::infinity();
    const Tool* tool = nullptr;
    const BodyState* body = nullptr;
  };
  ToolLimit toolStepLimit(const Scene& scene) const;
  // The internal forces of a body (stress, hourglass, viscosity), and with friction the trial
  // velocities; `busy` gets the threads' time in the pair loop (the time loop's calls, not
  // set-up's).
  void internalForces(BodyState& b, Real dt, ThreadBusy* busy);
  // Its contact forces, after every body's internal forces (the friction's trial velocity
  // reads them) and the contact between bodies' compute; computeForces adds the total and the
  // force norm.
  void contactForces(BodyState& b, const Scene& scene, Real dt);
  void computeForces(BodyState& b, const Scene& scene, Real dt);
  // The friction power between the bodies at the current velocities, into each body's
  // body_friction_power, for the forces of the last body-contact compute; returns its total (W).
  Real bodyFrictionPower(Real dt);
  // "bodies 'a' and 'b': particle i at X = (..) m and particle j at X = (..) m, centres .. m
  // apart", for the messages about the closest pair of the last body contact compute.
  std::string describeClosestPair() const;
  // Builds the contact between the bodies; InputError (key body_contact of `in`) if two bodies'
  // spacings differ by more than BodyContact::kSpacingRatio or two bodies overlap at the start.
  void startBodyContact(const Input& in);

  Real cfl_, hourglassAlpha_;
  bool hourglassTangent_;
  Real viscosityAlpha_, viscosityBeta_, massScaling_;
  ContactParameters contact_;
  // Contact between the bodies (body_contact.hpp): with two or more bodies, unless switched off.
  std::unique_ptr<BodyContact> bodyContact_;
  Real bodyFriction_ = 0.0;
  std::vector<std::string> outsideContact_;  // the scene's bodies this module does not move
                                             // (named in the plan: no contact with them)
  // The smallest |x_i - x_j| / R of the touching pairs over the run (restart state).
  Real closestRatioMin_ = std::numeric_limits<Real>::infinity();
  std::vector<std::unique_ptr<BodyState>> bodies_;
  EnergyAccount energy_;
  EnergyGuard energyGuard_;
  std::vector<Vec3> toolSumPrev_;  // per tool: contact force on the bodies at the last step
  std::vector<Vec3> toolSumNow_;   // per tool: the same at this step
  long steps_ = 0;
  // The step at which energy was first put in (-1: not yet); the energy guard's warm-up counts
  // from it, as its scale is round-off until then (a body at rest that a tool reaches later).
  long firstInputStep_ = -1;
  Real lastDt_ = 0.0;
  // Wall time of advance() and of its two big parts, for the summary's breakdown (this
  // process only: not restart state). Slots registered here, at construction.
  SectionTimer phases_;
  const int advanceSlot_ = phases_.section("advance");
  const int stressSlot_ = phases_.section("kinematics_and_stress");
  const int forceSlot_ = phases_.section("internal_and_contact_forces");
  // Each thread's share of the two parallel phases (summary.json `timing.thread_busy`): the
  // stress loop, and the internal force pass's pair loop (its reduction over the threads'
  // accumulators and the contact forces are not in it).
  ThreadBusy stressBusy_, forceBusy_;
  bool initialized_ = false;
  // advance() leaves, for each body, the stable step's pass-1 bounds and the first particle
  // that fails the state check, computed where it makes the values (the drift, the stress
  // phase and the last kick) instead of in two more passes over the particles. True from the
  // end of an advance() to the next advance(), initialize() or restoreState(); stableStep()
  // and checkState() run the full passes while it is false. Valid because nothing else writes
  // x, v, F, sigma or J (file comment). The step is the full passes' to the last bit, though
  // the bounds may differ from theirs in the last bits (the stress phase computes the stretch
  // bound four particles at a time, stableStep one by one): the particle with the smallest
  // exact step is a candidate of pass 2 whenever its bound is below its exact step
  // (kBoundMargin), so pass 2 finds the same minimum.
  bool byproductsFresh_ = false;
};

}  // namespace tlsph
