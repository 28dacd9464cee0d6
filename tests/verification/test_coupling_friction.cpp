// Friction heating at tool contacts (coupling exchange friction-heating): a block, held at its
// top, is pressed and dragged by a flat die sliding under it with Coulomb friction. In steady
// sliding the tangential work the die does on the block goes into friction (the shear energy
// stored in the block is bounded: below 1 % of that work here), so the heat that enters the
// block must be `partition` times that work. The reference is the die's tangential work,
// measured independently of the exchange from the reaction force on the die.
// Then the conservation of energy between the mechanics and the heat: on a die and between two
// bodies, a block slides to rest, and the heat is the contact forces' work less the energy the
// penalty springs hold (HeatIsTheWorkFrictionAbsorbs*).
#include <gtest/gtest.h>

#include <cstdio>
#include <functional>
#include <string>

#include "coupling/exchange.hpp"
#include "framework/simulation.hpp"
#include "run_quietly.hpp"

using namespace tlsph;

namespace {

// Integrates the die's tangential work on the block from its reaction force after each step.
class DieWorkProbe : public Exchange {
 public:
  static Schema schema() { return Schema("test-die-work-probe", "test probe"); }
  DieWorkProbe(const Input&, Scene&) {}
  std::string name() const override { return "test-die-work-probe"; }
  std::vector<std::string> reads() const override { return {}; }
  std::vector<std::string> writes() const override { return {}; }
  void initialize(Scene& scene) override { die_ = scene.tools.front().get(); }
  void afterStep(Scene&, Real dt) override {
    work += -die_->force.x() * die_->velocity().x() * dt;  // force on the block is -force
  }
  static inline Real work = 0.0;

 private:
  const Tool* die_ = nullptr;
};
TLSPH_REGISTER(ExchangeRegistry, DieWorkProbe, "test-die-work-probe")

// The steel (specific heat 500 J/(kg K)) and the block, 4 x 4 x 2 mm at 0.5 mm spacing, at
// 293.15 K, with its top layer as the set `top`: the start of every case here.
const std::string kSteelBlock =
    "materials:\n"
    "  - name: steel\n"
    "    density: 7850\n"
    "    elastic: {youngs_modulus: 200.0e+9, poisson_ratio: 0.3}\n"
    "    thermal: {conductivity: 50.0, specific_heat: 500.0}\n"
    "bodies:\n"
    "  - name: block\n"
    "    material: steel\n"
    "    geometry: {type: box, min: [0, 0, 0], max: [4.0e-3, 4.0e-3, 2.0e-3]}\n"
    "    spacing: 0.5e-3\n"
    "    initial_temperature: 293.15\n"
    "    sets: [{name: top, region: {type: box, min: [-1, -1, 1.75e-3], max: [1, 1, 1]}}]\n";

}  // namespace

TEST(CouplingFriction, HeatEqualsPartitionTimesFrictionWork) {
  const std::string c =
      kSteelBlock +
      "tools:\n"
      "  - {type: plane, name: die, point: [0, 0, 0], normal: [0, 0, 1],\n"
      "     velocity: [1.0, 0, 0.02], friction: 0.3}\n"
      "modules:\n"
      "  mechanics:\n"
      "    contact_damping: 0.5\n"
      "    boundary_conditions: [{body: block, set: top, fixed: true}]\n"
      "coupling:\n"
      "  exchanges: [{type: friction-heating, partition: 0.5}, {type: test-die-work-probe}]\n"
      "time: {end: 1.0e-4}\n"
      "output: {frames: false, checkpoint: false, history_every_steps: 0}\n";
  DieWorkProbe::work = 0.0;
  Simulation sim(Input::loadString(c, "friction.yaml"));
  const auto summary = tlsph::testing::runQuietly(sim, "friction");
  const Body& b = *sim.scene().bodies[0];
  const auto& T = b.fields.require<Real>("material_temperature", "test");
  Real heat = 0, above = 0;
  for (std::size_t i = 0; i < b.size(); ++i) {
    const Real q = b.m()[i] * 500.0 * (T[i] - 293.15);
    heat += q;
    if (b.X()[i].z() > 0.5e-3) above += q;  // not in the contact layer
  }
  const Real work = DieWorkProbe::work;
  std::printf("friction: heat %.6g J, 0.5 x die tangential work %.6g J, exchange total %.6g J\n",
              heat, 0.5 * work, summary["coupling"]["friction_heat_J"].get<double>());
  ASSERT_GT(work, 0.0);
  // Tolerance 2 %: the shear and kinetic energy the die's work leaves in the block (measured
  // 1.3 % together; HeatIsTheWorkFrictionAbsorbs* below have no such remainder).
  EXPECT_NEAR(heat, 0.5 * work, 0.02 * 0.5 * work);
  EXPECT_NEAR(summary["coupling"]["friction_heat_J"].get<double>(), heat, 1e-9 * heat);
  EXPECT_EQ(above, 0.0) << "friction heat must enter only the contacting layer (adiabatic)";
}

namespace {

// The heat against the work friction absorbs, relative: the midpoint form of the work (the
// heat) and the trapezoidal one (the account) differ by the changes of dt from step to step
// and by half a step's power at the ends of the run (none here: the block ends at rest), and
// the springs' work is not exactly their energy in a step where a contact starts or ends.
// Measured 6.1e-7 on the die and 2.5e-7 between the bodies; the power at the half-step
// velocity (before session 25, and the friction law of then) was 9.1e-3 and 5.8e-3 off.
constexpr Real kTolerance = 1e-4;

// A steel block 4 x 4 x 2 mm at 0.5 mm spacing, sliding at 1 m/s along x over `below` (a die or
// a second block, exactly touching), while its top layer is pressed down at 0.03 m/s: the
// normal force grows, friction 0.3 stops the sliding within about 7 us, and the block then
// sticks. No contact damping; friction heating with partition 1, adiabatic.
// `mechanics`: more keys of the mechanics module; `constraint`: one more boundary condition.
std::string slidingBlockCase(const std::string& below, const std::string& mechanics,
                             const std::string& constraint) {
  return kSteelBlock +
         "    initial_velocity: [1.0, 0, 0]\n" +
         below +
         "modules:\n"
         "  mechanics:\n"
         "    contact_penalty: 1.0\n"
         "    contact_gap: 0.5\n"
         "    contact_damping: 0.0\n" +
         mechanics +
         "    boundary_conditions:\n"
         "      - {body: block, set: top, vz: -0.03}\n" +
         constraint +
         "coupling:\n"
         "  exchanges: [{type: friction-heating, partition: 1.0}]\n"
         "time: {end: 2.0e-5}\n"
         "output: {frames: false, checkpoint: false, history_every_steps: 0}\n";
}

// The heat in the bodies, sum m c (T - T0) (J).
Real heatContent(const Scene& scene) {
  Real heat = 0.0;
  for (const auto& b : scene.bodies) {
    const auto& T = b->fields.require<Real>("material_temperature", "test");
    for (std::size_t i = 0; i < b->size(); ++i) heat += b->m()[i] * 500.0 * (T[i] - 293.15);
  }
  return heat;
}

// Runs the case; checks that the heat is the contact work less the springs' energy. Returns the
// heat.
Real checkFrictionHeatIsFrictionWork(const std::string& c, const std::string& name,
                                     const std::function<Real(const Scene&)>& springEnergy) {
  Simulation sim(Input::loadString(c, name + ".yaml"));
  const auto summary = tlsph::testing::runQuietly(sim, name);
  const auto& e = summary["mechanics"]["energy"];
  const Real heat = heatContent(sim.scene());
  const Real contact = e["contact_energy_J"].get<Real>();
  const Real springs = springEnergy(sim.scene());
  const Real kinetic0 = e["initial_kinetic_energy_J"].get<Real>();
  std::printf("%s: heat %.8g J, contact work %.8g J - springs %.8g J = %.8g J (relative "
              "difference %.2g; initial kinetic %.6g J, now %.6g J; balance error %.2g)\n",
              name.c_str(), heat, contact, springs, contact - springs,
              (heat - (contact - springs)) / heat, kinetic0, e["kinetic_energy_J"].get<Real>(),
              e["balance_error"].get<Real>());
  EXPECT_GT(heat, 0.5 * kinetic0) << "the sliding's energy goes into friction";
  EXPECT_NEAR(heat, contact - springs, kTolerance * heat);
  // Bookkeeping (the same powers summed twice), not verification: the account's friction term
  // and the exchange's total are the heat the bodies hold.
  EXPECT_NEAR(e["friction_dissipation_J"].get<Real>(), heat, 1e-9 * heat);
  EXPECT_NEAR(summary["coupling"]["friction_heat_J"].get<Real>(), heat, 1e-9 * heat);
  return heat;
}

}  // namespace

// Requirement: the heat of friction is the work the friction forces absorb. Without contact
// damping, the work the contact forces absorb (the energy account's contact term: the
// trapezoidal work of the forces along the particles' and the tools' paths, measured apart
// from the friction power) is the energy of the penalty springs at the end plus what friction
// dissipated. So the heat (adiabatic, partition 1, measured as sum m c dT) must be the contact
// work less the springs' energy sum k pen^2 / 2 from the final positions: the conservation of
// energy across the mechanics and the heat. The friction cap binds as the block stops and
// while it sticks; there the power f_t |v_t| at the half-step velocity counted up to twice the
// work done.
TEST(CouplingFriction, HeatIsTheWorkFrictionAbsorbsOnADie) {
  const std::string die =
      "tools:\n"
      "  - {type: plane, name: die, point: [0, 0, 0], normal: [0, 0, 1], friction: 0.3}\n";
  const Real k = 1.0 * 200e9 * 0.5e-3, radius = 0.25e-3;  // penalty E spacing, gap spacing
  checkFrictionHeatIsFrictionWork(slidingBlockCase(die, "", ""), "die", [&](const Scene& s) {
    Real v = 0.0;
    for (const Vec3& x : s.bodies[0]->x())
      if (x.z() < radius) v += 0.5 * k * (radius - x.z()) * (radius - x.z());
    return v;
  });
}

// The same between two bodies: the block slides over a second block whose bottom layer is
// fixed. A pair's spring is the two particles' in series, k / 2, over the reach 2 r.
TEST(CouplingFriction, HeatIsTheWorkFrictionAbsorbsBetweenBodies) {
  const std::string base =
      "  - name: base\n"
      "    material: steel\n"
      "    geometry: {type: box, min: [0, 0, -2.0e-3], max: [4.0e-3, 4.0e-3, 0]}\n"
      "    spacing: 0.5e-3\n"
      "    initial_temperature: 293.15\n"
      "    sets: [{name: bottom, region: {type: box, min: [-1, -1, -1], max: [1, 1, -1.75e-3]}}]\n";
  const std::string c = slidingBlockCase(base, "    body_friction: 0.3\n",
                                         "      - {body: base, set: bottom, fixed: true}\n");
  const Real k = 0.5 * 1.0 * 200e9 * 0.5e-3, reach = 0.5e-3;
  checkFrictionHeatIsFrictionWork(c, "bodies", [&](const Scene& s) {
    Real v = 0.0;
    for (const Vec3& xi : s.bodies[0]->x())
      for (const Vec3& xj : s.bodies[1]->x()) {
        const Real d = (xi - xj).norm();
        if (d < reach) v += 0.5 * k * (reach - d) * (reach - d);
      }
    return v;
  });
}
