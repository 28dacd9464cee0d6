// The stability guards of issue 7: each triggered on purpose, its message checked for step,
// body, particle, quantity and hint, and through the command line its exit code (4) and the
// summary.json it leaves (status "unstable", the diagnosis). Also: what the guards must NOT
// stop (a stable run, a body heated by a source beyond its initial range), and the automatic
// choice of the thermal integrator.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>

#include <nlohmann/json.hpp>

#include "framework/errors.hpp"
#include "physics/thermal/thermal_module.hpp"
#include "test_mechanics_fixtures.hpp"
#include "scratch_path.hpp"

namespace tlsph {
namespace {

namespace fs = std::filesystem;
using testing::makeBody;
using testing::makeMechanics;
using testing::yaml;

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// The command line on a shipped case with overrides: exit code and summary.json.
struct CliRun {
  int exitCode;
  nlohmann::json summary;
};
CliRun runCli(const std::string& caseFile, const std::string& name, const std::string& sets) {
  const fs::path out = tlsph::testing::scratchPath("guard_" + name);
  const std::string cmd = std::string(TLSPH_BINARY) + " run " + TLSPH_SOURCE_DIR +
                          "/cases/stability/" + caseFile + " -o " + out.string() +
                          " --overwrite -q " + sets + " > " + out.string() + ".log 2>&1";
  const int status = std::system(cmd.c_str());
  CliRun r{WIFEXITED(status) ? WEXITSTATUS(status) : -1, {}};
  std::ifstream in(out / "summary.json");
  if (in) r.summary = nlohmann::json::parse(in);
  return r;
}

// ---- energy growth ---------------------------------------------------------------------------

// A cube on a wall with a contact penalty 100x the default: the penalty spring is stiffer than
// the explicit step allows (dt < 2 sqrt(m/k) = 0.2 s/c, the step is 0.36 s/c), so each contact
// step creates energy.
Scene cubeOnWall() {
  Scene scene;
  scene.bodies.push_back(makeBody("cube", "{type: box, min: [0, 0, 0.1e-3], max: [2e-3, 2e-3, 2.1e-3]}",
                                  0.5e-3, testing::elasticSteel()));
  scene.tools.push_back(ToolRegistry::instance().create(
      yaml("{type: plane, name: wall, point: [0, 0, 0], normal: [0, 0, 1]}")));
  return scene;
}

// Requirement: energy created from nothing (balance error beyond the bound, default 5 % of the
// largest input, after the first 50 steps) stops the run with the step, the balance terms, the
// fastest particle (body, index, speed) and a hint naming the contact penalty and cfl.
TEST(EnergyGuard, StiffContactStopsWithTheBalance) {
  Scene scene = cubeOnWall();
  auto m = makeMechanics(scene, "{contact_penalty: 100, viscosity_alpha: 0,"
                                " initial_velocity: [{body: cube, velocity: [0, 0, -10.0]}]}");
  m->initialize(scene);
  try {
    testing::run(*m, scene, 40e-6);
    FAIL() << "no InstabilityError; balance error " << m->energy().balanceError();
  } catch (const InstabilityError& e) {
    const std::string msg = e.what();
    EXPECT_TRUE(has(msg, "step " + std::to_string(scene.step))) << msg;
    EXPECT_TRUE(has(msg, "energy balance error")) << msg;
    EXPECT_TRUE(has(msg, "> bound 0.05")) << msg;
    EXPECT_TRUE(has(msg, "body 'cube', particle")) << msg;
    EXPECT_TRUE(has(msg, "quantity speed")) << msg;
    EXPECT_TRUE(has(msg, "contact_penalty 100")) << msg;
    EXPECT_TRUE(has(msg, "Hint")) << msg;
    EXPECT_GT(m->energy().balanceError(), 0.05);
    EXPECT_GE(m->steps(), 50);  // not before the warm-up
  }
}

// Requirement: the default contact is not stopped: the same bounce closes its balance to 1 %
// (the 6^3 cube of contact_stiffness.yaml: 0.14 %), and energy_error_bound: 0 switches the guard off.
TEST(EnergyGuard, StableBounceAndSwitchOff) {
  Scene scene = cubeOnWall();
  auto m = makeMechanics(scene, "{viscosity_alpha: 0, initial_velocity: [{body: cube, velocity: [0, 0, -10.0]}]}");
  m->initialize(scene);
  EXPECT_NO_THROW(testing::run(*m, scene, 40e-6));
  EXPECT_LT(m->energy().balanceError(), 0.01);

  Scene off = cubeOnWall();
  auto unguarded = makeMechanics(off, "{contact_penalty: 100, viscosity_alpha: 0, energy_error_bound: 0,"
                                      " initial_velocity: [{body: cube, velocity: [0, 0, -10.0]}]}");
  unguarded->initialize(off);
  EXPECT_NO_THROW(testing::run(*unguarded, off, 20e-6));
  EXPECT_GT(unguarded->energy().balanceError(), 0.05);  // the energy did grow
}

// Requirement: through the command line the energy guard ends the run with exit code 4 and a
// summary.json with status "unstable" and the diagnosis.
TEST(EnergyGuard, CommandLineExitCodeAndSummary) {
  const CliRun r = runCli("contact_stiffness.yaml", "energy",
                          "--set modules.mechanics.contact_penalty=100");
  EXPECT_EQ(r.exitCode, kExitUnstable);
  ASSERT_TRUE(r.summary.is_object());
  EXPECT_EQ(r.summary["status"], "unstable");
  EXPECT_TRUE(has(r.summary["diagnosis"].get<std::string>(), "energy balance error"));
}

// ---- thermal overshoot -----------------------------------------------------------------------

std::unique_ptr<Body> thermalBox(int n, Real dr) {
  const std::string L = std::to_string(n * dr);
  return makeBody("block", "{type: box, min: [0, 0, 0], max: [" + L + ", " + L + ", " + L + "]}",
                  dr, "{name: steel, density: 7800, thermal: {conductivity: 50, specific_heat: 500}}",
                  1.2, 300.0);
}

std::unique_ptr<ThermalModule> thermalModule(Scene& scene, const std::string& text) {
  auto m = std::make_unique<ThermalModule>(yaml(text).validated(ThermalModule::schema()), scene);
  m->initialize(scene);
  return m;
}

void randomTemperatures(Body& body) {
  std::mt19937 gen(3);
  std::uniform_real_distribution<Real> u(300.0, 400.0);
  for (Real& T : *body.fields.find<Real>("temperature")) T = u(gen);
}

// Requirement: forward Euler with one step per window of 2 explicit limits (the paper's scheme
// beyond its limit) leaves the range of the data [300, 400] K; checkState names the step,
// particle, body, quantity, the range and the hint with the measured window ratio.
// (A step of 2 limits amplifies the highest mode by ~2.6: no negative temperature yet, so the
// range test, not the positivity test, is what fires.)
TEST(ThermalRangeGuard, OvershootBeyondTheDataNamesParticleAndRatio) {
  Scene probe;
  probe.bodies.push_back(thermalBox(6, 1e-3));
  const Real limit = thermalModule(probe, "{}")->stableStep(probe);
  Scene scene;
  scene.bodies.push_back(thermalBox(6, 1e-3));
  auto thermal = thermalModule(scene, "{integrator: {type: forward-euler, substep: 1.0}}");
  randomTemperatures(*scene.bodies[0]);
  thermal->advance(scene, 0.0, 2.0 * limit);
  scene.step = 3;
  try {
    thermal->checkState(scene);
    FAIL() << "no InstabilityError";
  } catch (const InstabilityError& e) {
    const std::string msg = e.what();
    EXPECT_TRUE(has(msg, "at step 3")) << msg;
    EXPECT_TRUE(has(msg, "of body 'block'")) << msg;
    EXPECT_TRUE(has(msg, "particle")) << msg;
    EXPECT_TRUE(has(msg, "quantity temperature")) << msg;
    EXPECT_TRUE(has(msg, "is outside the physical range [")) << msg;
    EXPECT_TRUE(has(msg, "initial and boundary temperatures")) << msg;
    EXPECT_TRUE(has(msg, "thermal window is 2.0x the explicit limit")) << msg;
    EXPECT_TRUE(has(msg, "use arkode-dirk")) << msg;
  }
}

// Requirement: no false alarm. (1) The implicit integrator at 1000 explicit limits stays in the
// data range (the discrete maximum principle holds up to the tolerance). (2) A source heating
// the body beyond its initial temperature is the heat put in, not an overshoot: a uniform
// q = 7.8e6 W/m^3 heats at q / (rho c) = 2 K/s, and the range widens by exactly that.
TEST(ThermalRangeGuard, NoAlarmForImplicitOrHeatedRuns) {
  Scene probe;
  probe.bodies.push_back(thermalBox(6, 1e-3));
  const Real limit = thermalModule(probe, "{}")->stableStep(probe);
  Scene scene;
  scene.bodies.push_back(thermalBox(6, 1e-3));
  auto thermal = thermalModule(scene, "{integrator: {type: arkode-dirk}}");
  randomTemperatures(*scene.bodies[0]);
  thermal->advance(scene, 0.0, 1000.0 * limit);
  EXPECT_NO_THROW(thermal->checkState(scene));

  Scene heated;
  heated.bodies.push_back(thermalBox(6, 1e-3));
  auto source = thermalModule(heated, "{integrator: {type: arkode-dirk}, overshoot_tolerance: 0.001}");
  for (int w = 0; w < 5; ++w) {
    auto& q = *heated.bodies[0]->fields.find<Real>("heat_source");
    std::fill(q.begin(), q.end(), 7.8e6);  // consumed by every window
    source->advance(heated, w * 1.0, 1.0);
    EXPECT_NO_THROW(source->checkState(heated)) << "window " << w;
  }
  nlohmann::json summary;
  source->writeSummary(summary);
  EXPECT_NEAR(summary["thermal"]["physical_range_K"][1].get<Real>(), 310.0, 1e-9);
  for (Real T : *heated.bodies[0]->fields.find<Real>("temperature")) EXPECT_NEAR(T, 310.0, 1e-6);
}

// Requirement: through the command line, the copper slab of cases/stability with forward Euler
// at one step per window of 10 explicit limits ends with exit code 4, status "unstable" and a
// diagnosis with the ratio and the hint.
TEST(ThermalRangeGuard, CommandLineExitCodeAndSummary) {
  const CliRun r = runCli("copper_slab.yaml", "thermal",
                          "--set modules.thermal.integrator.type=forward-euler "
                          "--set modules.thermal.integrator.substep=1.0 "
                          "--set coupling.window=7.27e-4");
  EXPECT_EQ(r.exitCode, kExitUnstable);
  ASSERT_TRUE(r.summary.is_object());
  EXPECT_EQ(r.summary["status"], "unstable");
  const std::string d = r.summary["diagnosis"].get<std::string>();
  EXPECT_TRUE(has(d, "thermal window is 10x the explicit limit")) << d;
  EXPECT_TRUE(has(d, "use arkode-dirk")) << d;
}

// ---- integrator: auto ------------------------------------------------------------------------

// Requirement: `integrator: {type: auto}` picks arkode-erk when the window is at most
// explicit_up_to explicit limits and arkode-dirk beyond, logs which and why, and records the
// choice, the ratio and the reason in summary.json.
TEST(AutoIntegrator, PicksFromTheStiffnessRatio) {
  Scene probe;
  probe.bodies.push_back(thermalBox(6, 1e-3));
  const Real limit = thermalModule(probe, "{}")->stableStep(probe);
  struct Case {
    Real ratio;
    const char* picked;
  } cases[] = {{5.0, "arkode-erk"}, {1000.0, "arkode-dirk"}};
  for (const Case& c : cases) {
    Scene scene;
    scene.bodies.push_back(thermalBox(6, 1e-3));
    auto thermal = thermalModule(scene, "{integrator: {type: auto}}");
    randomTemperatures(*scene.bodies[0]);
    ::testing::internal::CaptureStderr();
    thermal->advance(scene, 0.0, c.ratio * limit);
    const std::string log = ::testing::internal::GetCapturedStderr();
    EXPECT_TRUE(has(log, std::string("integrator auto picked ") + c.picked)) << log;
    EXPECT_TRUE(has(log, "explicit stability limit")) << log;
    nlohmann::json s;
    thermal->writeSummary(s);
    const auto& j = s["thermal"]["integrator"];
    EXPECT_EQ(j["type"], "auto");
    EXPECT_EQ(j["picked"], c.picked);
    EXPECT_NEAR(j["stiffness_ratio"].get<Real>(), c.ratio, 1e-6 * c.ratio);
    EXPECT_EQ(j["explicit_up_to"].get<Real>(), 300.0);
    EXPECT_TRUE(has(j["reason"].get<std::string>(), "explicit stability limit"));
    EXPECT_GT(j["steps"].get<long>(), 0);
    EXPECT_NO_THROW(thermal->checkState(scene));
  }
}

}  // namespace
}  // namespace tlsph
