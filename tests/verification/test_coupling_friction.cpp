// Friction heating at tool contacts (coupling exchange friction-heating): a block, held at its
// top, is pressed and dragged by a flat die sliding under it with Coulomb friction. In steady
// sliding the tangential work the die does on the block goes into friction (the shear energy
// stored in the block is bounded: below 1 % of that work here), so the heat that enters the
// block must be `partition` times that work. The reference is the die's tangential work,
// measured independently of the exchange from the reaction force on the die.
#include <gtest/gtest.h>

#include <cstdio>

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

}  // namespace

TEST(CouplingFriction, HeatEqualsPartitionTimesFrictionWork) {
  const std::string c =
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
      "    sets: [{name: top, region: {type: box, min: [-1, -1, 1.75e-3], max: [1, 1, 1]}}]\n"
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
  // Tolerance 2 %: stored shear energy (< 1 %, see above) and the half-step offset between the
  // sliding velocity the friction power uses and the die's velocity.
  EXPECT_NEAR(heat, 0.5 * work, 0.02 * 0.5 * work);
  EXPECT_NEAR(summary["coupling"]["friction_heat_J"].get<double>(), heat, 1e-9 * heat);
  EXPECT_EQ(above, 0.0) << "friction heat must enter only the contacting layer (adiabatic)";
}
