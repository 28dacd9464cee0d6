// A scene builds only the modules and exchanges it needs (issue: coupling manager), and a new
// physics object plugs in with one file and one registration line: the example exchange below
// (a volumetric heat source that follows a tool) is defined and registered in this test file
// alone, and the case file then uses it by name.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "coupling/coupling_manager.hpp"
#include "coupling/exchange.hpp"
#include "framework/simulation.hpp"
#include "run_quietly.hpp"

using namespace tlsph;

namespace {

// ---- The example plug-in: a Gaussian volumetric heat source centred on a moving tool --------
class ToolHeatSource : public Exchange {
 public:
  static Schema schema() {
    Schema s("tool-heat-source", "Gaussian volumetric heat source centred on a tool's position.");
    s.string("tool", "the tool it follows");
    s.vec3("offset", "m", "source centre relative to the tool's reference point at t = 0");
    s.real("power", "W", "total power").positive();
    s.real("radius", "m", "Gaussian radius").positive();
    return s;
  }
  ToolHeatSource(const Input& in, Scene& scene)
      : offset_(in.vec3("offset")), power_(in.real("power")), radius_(in.real("radius")) {
    for (auto& t : scene.tools)
      if (t->name() == in.string("tool")) tool_ = t.get();
    if (!tool_) in.fail("tool", "'" + in.string("tool") + "'", "the name of a tool");
  }
  std::string name() const override { return "tool-heat-source"; }
  std::vector<std::string> reads() const override { return {}; }
  std::vector<std::string> writes() const override { return {"heat_source"}; }
  void initialize(Scene& scene) override {
    body_ = scene.bodies.front().get();
    source_ = &body_->fields.require<Real>("heat_source", name());
  }
  // The source is normalised on the particles so that exactly `power` enters the body.
  void beforeWindow(Scene&, Real, Real) override {
    const Vec3 c = offset_ + tool_->displacement();
    std::vector<Real> g(body_->size());
    Real sum = 0;
    for (std::size_t i = 0; i < g.size(); ++i) {
      g[i] = std::exp(-(body_->X()[i] - c).squaredNorm() / (radius_ * radius_));
      sum += g[i] * body_->V()[i];
    }
    // heat_source is consumed by each thermal window: every source adds its part.
    std::vector<Real>& q = *source_;
    for (std::size_t i = 0; i < q.size(); ++i) q[i] += g[i] * power_ / sum;
  }

 private:
  Tool* tool_ = nullptr;
  Body* body_ = nullptr;
  std::vector<Real>* source_ = nullptr;
  Vec3 offset_;
  Real power_, radius_;
};
TLSPH_REGISTER(ExchangeRegistry, ToolHeatSource, "tool-heat-source")

const char* kMaterials =
    "materials:\n"
    "  - name: steel\n"
    "    density: 7850\n"
    "    elastic: {youngs_modulus: 200.0e+9, poisson_ratio: 0.3}\n"
    "    thermal: {conductivity: 50.0, specific_heat: 500.0, expansion: 12.0e-6}\n"
    "bodies:\n"
    "  - name: block\n"
    "    material: steel\n"
    "    geometry: {type: box, min: [0, 0, 0], max: [4.0e-3, 2.0e-3, 2.0e-3]}\n"
    "    spacing: 0.5e-3\n";

}  // namespace

TEST(CouplingScene, MechanicsOnlySceneConstructsNoThermalObject) {
  Simulation sim(Input::loadString(std::string(kMaterials) +
                                       "modules: {mechanics: {}}\n"
                                       "coupling: {exchanges: [{type: thermal-expansion}]}\n"
                                       "time: {end: 1.0e-7}\n",
                                   "mech_only.yaml"));
  ASSERT_EQ(sim.modules().size(), 1u);
  EXPECT_EQ(sim.modules()[0]->name(), "mechanics");
  const FieldStore& f = sim.scene().bodies[0]->fields;
  EXPECT_FALSE(f.has("temperature"));  // no thermal field beyond the constant material one
  EXPECT_FALSE(f.has("heat_source"));
  EXPECT_TRUE(f.has("material_temperature"));
  // Thermal expansion reads the locally heated material temperature, so it stays on, per step.
  EXPECT_EQ(sim.coupling().exchangeNames(), std::vector<std::string>{"thermal-expansion"});
  std::ostringstream plan;
  sim.printPlan(plan);
  EXPECT_NE(plan.str().find("mechanics (every step)"), std::string::npos) << plan.str();
  EXPECT_EQ(plan.str().find("thermal"), plan.str().find("thermal-expansion")) << plan.str();
}

// The frames show a temperature whatever the scene: the material temperature when no thermal
// module provides one (the Taylor impact's adiabatic heating was in no output), else only the
// thermal module's.
TEST(CouplingScene, FramesShowOneTemperature) {
  for (const bool thermal : {false, true}) {
    Simulation sim(Input::loadString(
        std::string(kMaterials) +
            (thermal ? "modules: {mechanics: {}, thermal: {}}\n" : "modules: {mechanics: {}}\n") +
            "coupling: {exchanges: [{type: plastic-heating}]}\ntime: {end: 1.0e-7}\n",
        "frames_temperature.yaml"));
    const FieldStore& f = sim.scene().bodies[0]->fields;
    EXPECT_EQ(f.info("material_temperature").output, !thermal);
    EXPECT_EQ(f.has("temperature") && f.info("temperature").output, thermal);
  }
}

TEST(CouplingScene, ThermalOnlySceneHasNoMotion) {
  Simulation sim(Input::loadString(std::string(kMaterials) +
                                       "modules: {thermal: {integrator: {type: arkode-dirk}}}\n"
                                       "coupling: {window: 1.0e-3,\n"
                                       "  exchanges: [{type: plastic-heating}]}\n"
                                       "time: {end: 1.0e-2}\n",
                                   "thermal_only.yaml"));
  ASSERT_EQ(sim.modules().size(), 1u);
  EXPECT_EQ(sim.modules()[0]->role(), ModuleRole::Windowed);
  const FieldStore& f = sim.scene().bodies[0]->fields;
  EXPECT_FALSE(f.has("velocity"));
  EXPECT_FALSE(f.has("cauchy_stress"));
  // Plastic heating has no producer (no mechanics): left out, and the plan says why.
  EXPECT_TRUE(sim.coupling().exchangeNames().empty());
  std::ostringstream plan;
  sim.printPlan(plan);
  EXPECT_NE(plan.str().find("left out: plastic-heating"), std::string::npos) << plan.str();
}

TEST(CouplingScene, ThermalOnlySceneNeedsAWindow) {
  try {
    Simulation sim(Input::loadString(std::string(kMaterials) + "modules: {thermal: {}}\n"
                                                                "time: {end: 1.0e-2}\n",
                                     "no_window.yaml"));
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("coupling.window"), std::string::npos) << e.what();
  }
}

// Each coupling key that would be ignored in the scene it is given for is refused, at its line:
// a window with mechanics (whose steps make the windows), thermal_every_steps without it.
TEST(CouplingScene, CouplingKeyTheSceneWouldIgnoreIsRefused) {
  auto expectRefused = [](const std::string& modulesAndCoupling, const std::string& name,
                          const std::vector<std::string>& parts) {
    try {
      Simulation sim(Input::loadString(std::string(kMaterials) + modulesAndCoupling +
                                           "time: {end: 1.0e-7}\n",
                                       name));
      FAIL() << "expected an InputError for " << name;
    } catch (const InputError& e) {
      for (const auto& p : parts)
        EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << p << " in " << e.what();
    }
  };
  expectRefused("modules: {mechanics: {}, thermal: {}}\ncoupling: {window: 1.0e-5}\n",
                "window_with_mechanics.yaml",
                {"window_with_mechanics.yaml:12:", "coupling.window: found 1.0e-5 s",
                 "with the stepped module 'mechanics'", "thermal_every_steps"});
  expectRefused("modules: {thermal: {}}\ncoupling: {window: 1.0e-3, thermal_every_steps: 5}\n",
                "every_steps_without_mechanics.yaml",
                {"every_steps_without_mechanics.yaml:12:", "coupling.thermal_every_steps",
                 "5 with no stepped module", "coupling.window long"});
}

// The plug-in heats the body with exactly its power: the heat content after time t is P t
// (adiabatic surfaces), an energy balance independent of how the source is distributed.
TEST(CouplingScene, PluggedInHeatSourceDeliversItsPower) {
  const std::string c = std::string(kMaterials) +
                        "tools:\n  - {type: plane, name: torch, point: [0, 0, 3.0e-3], normal: "
                        "[0, 0, -1], velocity: [1.0, 0, 0]}\n"
                        "modules: {thermal: {integrator: {type: arkode-dirk, rtol: 1.0e-8}}}\n"
                        "coupling: {window: 1.0e-4, exchanges: [{type: tool-heat-source, tool: "
                        "torch, offset: [0, 1.0e-3, 1.0e-3], power: 10.0, radius: 1.0e-3}]}\n"
                        "time: {end: 2.0e-3}\n"
                        "output: {frames: false, checkpoint: false}\n";
  Simulation sim(Input::loadString(c, "plugin.yaml"));
  EXPECT_EQ(sim.coupling().exchangeNames(), std::vector<std::string>{"tool-heat-source"});
  tlsph::testing::runQuietly(sim, "coupling_scene_plugin");
  const Body& b = *sim.scene().bodies[0];
  const auto& T = b.fields.require<Real>("temperature", "test");
  Real heat = 0;
  for (std::size_t i = 0; i < b.size(); ++i) heat += b.m()[i] * 500.0 * (T[i] - 293.15);
  // Tolerance: the DIRK integrator at rtol 1e-8 integrates a constant source exactly up to its
  // tolerance; 1e-6 relative leaves room for the error control.
  EXPECT_NEAR(heat, 10.0 * 2.0e-3, 1e-6 * 10.0 * 2.0e-3);
  // The source followed the tool: the centroid of the heat is the mean over the windows of the
  // centroid of the (boundary-truncated) Gaussian, centred at the tool's position at the end of
  // each window (tools move before the window). Conduction moves the heat centroid only by
  // k (T(0) - T(L)) t / (rho c ...), under 1 % here; tolerance 2 %.
  Real expected = 0;
  const int windows = 20;
  for (int k = 1; k <= windows; ++k) {
    const Vec3 c(k * 1.0e-4 * 1.0, 1.0e-3, 1.0e-3);
    Real w = 0, wx = 0;
    for (std::size_t i = 0; i < b.size(); ++i) {
      const Real g = std::exp(-(b.X()[i] - c).squaredNorm() / 1.0e-6) * b.V()[i];
      w += g;
      wx += g * b.X()[i].x();
    }
    expected += wx / w / windows;
  }
  Real q = 0, qx = 0;
  for (std::size_t i = 0; i < b.size(); ++i) {
    q += b.m()[i] * (T[i] - 293.15);
    qx += b.m()[i] * (T[i] - 293.15) * b.X()[i].x();
  }
  EXPECT_NEAR(qx / q, expected, 0.02 * expected);
  EXPECT_GT(expected, 0.8e-3);  // it did move: a tool at rest would give about 0.4 mm
}

// A volumetric source from the case file (thermal boundary condition `source`): the heat
// content after time t is value * volume * t exactly (adiabatic surfaces, energy balance).
TEST(CouplingScene, VolumetricSourceFromTheCaseFile) {
  const std::string c = std::string(kMaterials) +
                        "modules:\n  thermal:\n    integrator: {type: arkode-dirk, rtol: 1.0e-8}\n"
                        "    boundary_conditions: [{type: source, set: all, value: 1.0e+9}]\n"
                        "coupling: {window: 1.0e-3}\n"
                        "time: {end: 1.0e-2}\n"
                        "output: {frames: false, checkpoint: false}\n";
  Simulation sim(Input::loadString(c, "source.yaml"));
  tlsph::testing::runQuietly(sim, "coupling_scene_source");
  const Body& b = *sim.scene().bodies[0];
  const auto& T = b.fields.require<Real>("temperature", "test");
  Real heat = 0;
  for (std::size_t i = 0; i < b.size(); ++i) heat += b.m()[i] * 500.0 * (T[i] - 293.15);
  const Real expected = 1.0e9 * 4.0e-3 * 2.0e-3 * 2.0e-3 * 1.0e-2;  // W/m^3 * m^3 * s
  EXPECT_NEAR(heat, expected, 1e-6 * expected);
}
