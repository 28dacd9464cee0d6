// The mechanics module's contract: schema, fields, boundary conditions, tools and guards.
#include <gtest/gtest.h>

#include <sstream>

#include <cmath>

#include "framework/output/output_manager.hpp"
#include "unit/test_mechanics_fixtures.hpp"

namespace tlsph {
namespace {

using namespace tlsph::testing;

Scene blockScene(const std::string& material = elasticSteel()) {
  Scene scene;
  scene.bodies.push_back(makeBody("blk", "{type: box, min: [0, 0, 0], max: [0.003, 0.003, 0.003]}",
                                  0.0005, material));
  return scene;
}

// Requirement: the module is registered as "mechanics" and declares the coupling fields with
// their exact names and SI units; material_temperature starts at the body's temperature.
TEST(MechanicsModule, RegisteredAndDeclaresTheFieldContract) {
  Scene scene = blockScene();
  ASSERT_TRUE(ModuleRegistry::instance().contains("mechanics"));
  auto m = ModuleRegistry::instance().create(yaml("{type: mechanics}"), scene);
  EXPECT_EQ(m->name(), "mechanics");
  const FieldStore& f = scene.bodies[0]->fields;
  const std::pair<const char*, const char*> expected[] = {
      {"velocity", "m/s"},          {"deformation_gradient", "1"},
      {"cauchy_stress", "Pa"},      {"plastic_strain", "1"},
      {"plastic_strain_increment", "1"}, {"flow_stress", "Pa"},
      {"material_temperature", "K"}, {"thermal_strain_rate", "1/s"},
      {"jacobian", "1"},            {"plastic_strain_rate", "1/s"}};
  for (const auto& [name, unit] : expected) {
    ASSERT_TRUE(f.has(name)) << name;
    EXPECT_EQ(f.info(name).unit, unit) << name;
    EXPECT_EQ(f.info(name).owner, "mechanics") << name;
  }
  EXPECT_EQ(f.require<Real>("material_temperature", "t")[0], 293.0);
}

// Requirement: schema errors point at the file position and say what is expected.
TEST(MechanicsModule, BadInputIsReportedWithPosition) {
  Scene scene = blockScene();
  auto expectError = [&](const std::string& text, const std::string& needle) {
    try {
      makeMechanics(scene, text);
      ADD_FAILURE() << "no error for " << text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("mechanics.yaml:"), std::string::npos) << e.what();
    }
  };
  expectError("{cfl: 1.5}", "cfl");
  expectError("{hourglas_coefficient: 1}", "unknown key");
  expectError("{boundary_conditions: [{body: blk, set: top, fixed: true}]}", "top");
  expectError("{boundary_conditions: [{body: nobody, fixed: true}]}", "nobody");
  expectError("{boundary_conditions: [{body: blk}]}", "exactly one of");
  // A body without elastic constants.
  Scene bare = blockScene("name: x\ndensity: 1000\n");
  EXPECT_THROW(makeMechanics(bare, "{}"), InputError);
}

// Requirement: velocity boundary conditions hold their components exactly; a fixed set stays
// put; initial_velocity sets the velocity of a set.
TEST(MechanicsModule, VelocityBoundaryConditionsHold) {
  Scene scene = blockScene();
  Body& b = *scene.bodies[0];
  std::vector<Index> bottom, top;
  for (std::size_t i = 0; i < b.size(); ++i) {
    if (b.X()[i].z() < 0.0005) bottom.push_back(static_cast<Index>(i));
    if (b.X()[i].z() > 0.0025) top.push_back(static_cast<Index>(i));
  }
  b.addSet("bottom", bottom);
  b.addSet("top", top);
  auto m = makeMechanics(scene,
                         "{boundary_conditions: [{body: blk, set: bottom, fixed: true},"
                         " {body: blk, set: top, vz: -2.0}],"
                         " initial_velocity: [{body: blk, velocity: [1.0, 0, 0]}]}");
  m->initialize(scene);
  run(*m, scene, 2e-6);
  for (Index i : bottom) {
    EXPECT_EQ(velocity(b, i), Vec3::Zero());
    EXPECT_EQ(b.x()[i], b.X()[i]);
  }
  for (Index i : top) {
    EXPECT_EQ(velocity(b, i).z(), -2.0);
    EXPECT_NEAR(b.x()[i].z() - b.X()[i].z(), -2.0 * scene.time, 1e-15);
  }
  // The constraints did work (compression) and the balance, with that work, closes.
  EXPECT_GT(m->energy().bcWork, 0.0);
  EXPECT_LT(m->energy().balanceError(), 1e-2);
}

// Requirement: a body thrown onto a rigid plane is stopped by the contact without any particle
// centre crossing the wall, the reaction force is recorded in the history, and the energy
// balance (with the contact energy) closes.
TEST(MechanicsModule, ToolContactStopsTheBodyAndRecordsTheReaction) {
  Scene scene = blockScene();
  scene.tools.push_back(ToolRegistry::instance().create(
      yaml("{type: plane, name: anvil, point: [0, 0, 0], normal: [0, 0, 1]}")));
  Body& b = *scene.bodies[0];
  auto m = makeMechanics(scene, "{initial_velocity: [{body: blk, velocity: [0, 0, -5.0]}]}");
  m->initialize(scene);
  Real mass = 0;
  for (Real mi : b.m()) mass += mi;
  run(*m, scene, 3e-6);
  HistoryRow row;
  m->recordHistory(scene, row);
  OutputManager::recordTools(scene, row);  // the tools' columns of every history row
  ASSERT_NE(row.find("anvil_force_z"), nullptr);
  ASSERT_NE(row.find("energy_balance_error"), nullptr);
  Vec3 p = Vec3::Zero();
  for (std::size_t i = 0; i < b.size(); ++i) p += b.m()[i] * velocity(b, i);
  EXPECT_GT(p.z(), -0.5 * mass * 5.0);  // the block slowed down or bounced
  Real zmin = 1;
  for (const Vec3& x : b.x()) zmin = std::min(zmin, x.z());
  EXPECT_GT(zmin, 0.0);  // no particle centre got through the wall
  EXPECT_LT(m->energy().balanceError(), 1e-2);
  nlohmann::json summary;
  m->writeSummary(summary);
  EXPECT_TRUE(summary["mechanics"].contains("energy_balance_error"));
}

// Requirement: checkState names step, body, particle and quantity for a NaN or an inverted
// particle, with a hint.
TEST(MechanicsModule, CheckStateNamesTheBadParticle) {
  Scene scene = blockScene();
  Body& b = *scene.bodies[0];
  auto m = makeMechanics(scene, "{}");
  m->initialize(scene);
  scene.step = 7;
  velocity(b, 5) = Vec3(std::nan(""), 0, 0);
  try {
    m->checkState(scene);
    FAIL() << "expected an InstabilityError";
  } catch (const InstabilityError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("step 7"), std::string::npos) << msg;
    EXPECT_NE(msg.find("'blk'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("particle 5"), std::string::npos) << msg;
    EXPECT_NE(msg.find("velocity"), std::string::npos) << msg;
    EXPECT_NE(msg.find("Hint"), std::string::npos) << msg;
  }
  velocity(b, 5).setZero();
  b.fields.require<Real>("jacobian", "t")[3] = -0.1;
  EXPECT_THROW(m->checkState(scene), InstabilityError);
}

// Requirement: a moving tool crosses at most cfl smoothing lengths of the body per step (a die
// at 1e5 m/s moved 6 mm in one step and its contact saw the particles only deep inside it);
// a fixed tool does not change the step.
TEST(MechanicsModule, StableStepLetsAToolCrossAtMostCflSmoothingLengths) {
  Scene scene = blockScene();
  auto m = makeMechanics(scene, "{cfl: 0.3}");
  const Real particles = m->stableStep(scene);
  scene.tools.push_back(ToolRegistry::instance().create(
      yaml("{type: plane, name: wall, point: [0, 0, -1.0e-3], normal: [0, 0, 1]}")));
  EXPECT_EQ(m->stableStep(scene), particles);
  scene.tools.push_back(ToolRegistry::instance().create(
      yaml("{type: plane, name: die, point: [0, 0, 1.0], normal: [0, 0, -1], "
           "velocity: [0, 0, -1.0e+5]}")));
  const Real h = scene.bodies[0]->h();
  EXPECT_DOUBLE_EQ(m->stableStep(scene), std::min(particles, 0.3 * h / 1.0e+5));
  EXPECT_LT(m->stableStep(scene), particles);  // the die's speed sets it here
}

// The step-collapse diagnosis names what set the step: the fast die, not a particle.
TEST(MechanicsModule, StepDiagnosisNamesTheToolWhoseSpeedSetsTheStep) {
  Scene scene = blockScene();
  auto m = makeMechanics(scene, "{cfl: 0.3}");
  EXPECT_NE(m->describeStableStep(scene).find("is set by body 'blk' particle"),
            std::string::npos)
      << m->describeStableStep(scene);
  scene.tools.push_back(ToolRegistry::instance().create(
      yaml("{type: plane, name: die, point: [0, 0, 1.0], normal: [0, 0, -1], "
           "velocity: [0, 0, -1.0e+5]}")));
  const std::string why = m->describeStableStep(scene);
  std::ostringstream step;
  step << "the mechanics step " << m->stableStep(scene) << " s is set by tool 'die' moving at "
       << 1.0e+5 << " m/s";
  EXPECT_NE(why.find(step.str()), std::string::npos) << why;
}

// Requirement: the stable step is the exact minimum of h sqrt(lambda_i) / (c + |v_i|) over the
// particles (lambda the smallest principal stretch), although the module solves for lambda only
// where a cheap bound could undercut the best step so far. Particle 3 has the smallest bound
// (simple shear 3: bound 2 J / |F|^2 = 0.167, exact 0.303) and particle 8 the smallest exact
// stretch (compression to 0.2: bound 0.196): the minimum must be particle 8's.
TEST(MechanicsModule, StableStepIsTheExactMinimumOverParticles) {
  Scene scene = blockScene();
  Body& b = *scene.bodies[0];
  auto m = makeMechanics(scene, "{cfl: 0.3}");
  auto& F = b.fields.require<Mat3>("deformation_gradient", "test");
  Mat3 shear = Mat3::Identity();
  shear(0, 1) = 3.0;
  F[3] = shear;
  F[8] = Vec3(1.0, 1.0, 0.2).asDiagonal();
  const Real c0 = std::sqrt((200e9 * 0.7 / (1.3 * 0.4)) / 7850.0);  // (lambda + 2 mu) / rho
  Real expect = std::numeric_limits<Real>::infinity();
  for (Index i = 0; i < static_cast<Index>(b.size()); ++i)
    expect = std::min(expect, b.h() * std::sqrt(smallestStretch(F[i])) /
                                  (c0 + velocity(b, i).norm()));
  EXPECT_NEAR(m->stableStep(scene), 0.3 * expect, 1e-12 * expect);
  EXPECT_NEAR(std::sqrt(smallestStretch(F[8])), std::sqrt(0.2), 1e-14);
  // Particle 3's step is not the minimum, though its bound is the lowest.
  EXPECT_GT(std::sqrt(smallestStretch(F[3])), std::sqrt(0.2) * 1.2);
  EXPECT_LT(2.0 / F[3].squaredNorm(), 2.0 * 0.2 / F[8].squaredNorm());
}

// Requirement: the two-pass minimum holds where the cheap bound is exact to round-off and the
// eigen solve is not: C diagonal with two nearly equal stretches (the closed-form solve is good
// to ~1e-9 there). Particle 2 has the smallest exact stretch but a bound (1, exact to round-off)
// above particle 5's exact one; without the margin it was skipped (review of 3431c4e).
// Reference: the exact step of every particle.
TEST(MechanicsModule, StableStepFindsTheMinimumWhenStretchesNearlyCoincide) {
  Scene scene = blockScene();
  Body& b = *scene.bodies[0];
  auto m = makeMechanics(scene, "{cfl: 0.3}");
  auto& F = b.fields.require<Mat3>("deformation_gradient", "test");
  F[2] = Vec3(1.0, 1.0 + 1e-10, 1.1).asDiagonal();
  F[5] = Vec3(1.0 - 1e-10, 1.1, 1.2).asDiagonal();
  const Real c0 = std::sqrt((200e9 * 0.7 / (1.3 * 0.4)) / 7850.0);
  Real expect = std::numeric_limits<Real>::infinity();
  for (Index i = 0; i < static_cast<Index>(b.size()); ++i)
    expect = std::min(expect, b.h() * std::sqrt(smallestStretch(F[i])) /
                                  (c0 + velocity(b, i).norm()));
  EXPECT_NEAR(m->stableStep(scene), 0.3 * expect, 1e-14 * expect);
}

// Requirement: the same exact minimum after initialize() (the sound speeds the module
// computed): with the minimum in the last particle (n % 4 = 2, the partial block of the
// four-lane stress phase), and at particle 102 whose particle alone moves fast, so that a
// bound computed with a neighbour's speed would drop it from the candidates (particle 40, at
// rest, then has the smallest step). Reference: the exact step of every particle.
TEST(MechanicsModule, StableStepIsTheExactMinimumInEveryLaneAndThePartialBlock) {
  Scene scene;
  scene.bodies.push_back(makeBody(
      "blk", "{type: box, min: [0, 0, 0], max: [0.0035, 0.003, 0.0025]}", 0.0005, elasticSteel()));
  Body& b = *scene.bodies[0];
  const Index n = static_cast<Index>(b.size());
  ASSERT_EQ(n % 4, 2) << n;
  auto m = makeMechanics(scene, "{cfl: 0.3}");
  m->initialize(scene);
  auto& F = b.fields.require<Mat3>("deformation_gradient", "test");
  const Real c0 = std::sqrt((200e9 * 0.7 / (1.3 * 0.4)) / 7850.0);  // (lambda + 2 mu) / rho
  for (const Index target : {n - 1, Index{102}}) {
    SCOPED_TRACE(target);
    for (Index i = 0; i < n; ++i) F[i] = Mat3::Identity(), velocity(b, i).setZero();
    F[40] = Vec3(1.0, 1.0, 0.4).asDiagonal();
    F[target] = Vec3(1.0, 0.5, 1.0).asDiagonal();
    velocity(b, target) = Vec3(0.0, 0.0, -3000.0);
    Real expect = std::numeric_limits<Real>::infinity();
    for (Index i = 0; i < n; ++i)
      expect = std::min(expect, b.h() * std::sqrt(smallestStretch(F[i])) /
                                    (c0 + velocity(b, i).norm()));
    EXPECT_NEAR(expect, b.h() * std::sqrt(0.5) / (c0 + 3000.0), 1e-9 * expect);
    EXPECT_NEAR(m->stableStep(scene), 0.3 * expect, 1e-12 * expect);
  }
}

// A block of Armco iron sheared and compressed by its initial velocity (plastic within a few
// steps, every particle's step different), after `steps` steps at the stable step.
std::unique_ptr<MechanicsModule> shearedBlock(Scene& scene, int steps) {
  scene.bodies.push_back(makeBody(
      "blk", "{type: box, min: [0, 0, 0], max: [0.0035, 0.003, 0.0025]}", 0.0005, armcoIron()));
  Body& b = *scene.bodies[0];
  auto m = makeMechanics(scene, "{cfl: 0.3}");
  for (Index i = 0; i < static_cast<Index>(b.size()); ++i)
    velocity(b, i) = Vec3(2e5 * b.X()[i].z(), 0.0, -1e5 * b.X()[i].z());
  for (int s = 0; s < steps; ++s) {
    const Real dt = m->stableStep(scene);
    m->advance(scene, scene.time, dt);
    scene.time += dt;
    ++scene.step;
    m->checkState(scene);
  }
  return m;
}

// Drops what advance() prepared (restoreState of the module's own state): the next
// stableStep() and checkState() run the full passes.
void dropByproducts(MechanicsModule& m) {
  ModuleArrays state;
  m.saveState(state);
  m.restoreState(state);
}

// The state check's definition, from the fields: the first particle whose position, velocity
// or stress is not finite, or whose J <= 0 (the body's size if none).
Index firstBadByDefinition(Body& b) {
  const Index n = static_cast<Index>(b.size());
  const auto& sigma = b.fields.require<Mat3>("cauchy_stress", "test");
  const auto& J = b.fields.require<Real>("jacobian", "test");
  for (Index i = 0; i < n; ++i)
    if (!(b.x()[i].allFinite() && velocity(b, i).allFinite() && sigma[i].allFinite() &&
          J[i] > 0.0))
      return i;
  return n;
}

// checkState()'s diagnosis ("" if it passes).
std::string stateCheckMessage(const MechanicsModule& m, const Scene& scene) {
  try {
    m.checkState(scene);
  } catch (const InstabilityError& e) {
    return e.what();
  }
  return "";
}

// Requirement: after a step the stable step comes from the bounds advance() computed on its
// way (mechanics_module.hpp, byproductsFresh_) and equals, bit for bit, the two full passes
// that a module without them runs: restoreState() drops them. Reference: the full passes,
// which the three tests above check against the exact step of every particle. (Bounds too
// low, or a wrong first candidate, would only cost exact solves: the step stays exact. Bounds
// too high, e.g. from the last step's F or c, drop the minimum: this test fails then.)
TEST(MechanicsModule, StableStepAfterAStepEqualsTheFullPasses) {
  Scene scene;
  auto m = shearedBlock(scene, 0);
  for (int s = 0; s < 40; ++s) {
    const Real dt = m->stableStep(scene);
    m->advance(scene, scene.time, dt);
    scene.time += dt;
    ++scene.step;
    const Real fromAdvance = m->stableStep(scene);
    dropByproducts(*m);
    ASSERT_EQ(m->stableStep(scene), fromAdvance) << "step " << s;
  }
  // The run deformed the block unevenly (else every particle would have one step).
  const auto& F = scene.bodies[0]->fields.require<Mat3>("deformation_gradient", "test");
  Real lo = std::numeric_limits<Real>::infinity(), hi = 0.0;
  for (const Mat3& f : F)
    lo = std::min(lo, smallestStretch(f)), hi = std::max(hi, smallestStretch(f));
  EXPECT_LT(lo, 0.999 * hi);
}

// Requirement: the step after advance() is the one advance() prepared, from the state it made
// (the contract in mechanics_module.hpp: nothing else writes the velocity): a velocity written
// afterwards shows only in the full passes, which restoreState() brings back. This is what
// makes the test above compare the two paths, not one path with itself.
TEST(MechanicsModule, StableStepAfterAStepIsTheOneAdvancePrepared) {
  Scene scene;
  auto m = shearedBlock(scene, 3);
  const Real prepared = m->stableStep(scene);
  velocity(*scene.bodies[0], 20) = Vec3(0.0, 0.0, 1e5);  // a much smaller step for particle 20
  EXPECT_EQ(m->stableStep(scene), prepared);
  dropByproducts(*m);
  EXPECT_LT(m->stableStep(scene), 0.5 * prepared);
}

// Requirement: after a step the state check reads what advance() found where it made each
// value (x in the drift, sigma and J in the stress update, v in the last kick) and names the
// same particle and quantity as the full scan. Reference: the definition (the first particle
// whose position, velocity or stress is not finite, or whose J <= 0), evaluated here from the
// fields, and the full scan's message after restoreState().
TEST(MechanicsModule, StateCheckAfterAStepNamesTheFirstBadParticle) {
  Scene scene;
  auto m = shearedBlock(scene, 5);
  Body& b = *scene.bodies[0];
  velocity(b, 57) = Vec3(std::nan(""), 0.0, 0.0);
  m->advance(scene, scene.time, 1e-9);
  const Index first = firstBadByDefinition(b);
  ASSERT_LT(first, 57) << "the NaN should reach lower-numbered neighbours through F";
  const std::string fromAdvance = stateCheckMessage(*m, scene);
  EXPECT_NE(fromAdvance.find("particle " + std::to_string(first) + " "), std::string::npos)
      << fromAdvance;
  dropByproducts(*m);
  EXPECT_EQ(stateCheckMessage(*m, scene), fromAdvance);
}

// Requirement: the same with two bodies, the bad particle in the second: the check names that
// body and its first bad particle (its own index), as the full scan does.
TEST(MechanicsModule, StateCheckAfterAStepNamesTheBodyOfTheBadParticle) {
  Scene scene;
  scene.bodies.push_back(makeBody(
      "first", "{type: box, min: [0, 0, 0], max: [0.003, 0.003, 0.003]}", 0.0005, armcoIron()));
  scene.bodies.push_back(makeBody(
      "second", "{type: box, min: [0.01, 0, 0], max: [0.013, 0.003, 0.003]}", 0.0005,
      armcoIron()));
  auto m = makeMechanics(scene, "{cfl: 0.3}");
  Body& b = *scene.bodies[1];
  m->advance(scene, 0.0, 1e-9);
  EXPECT_EQ(stateCheckMessage(*m, scene), "");
  velocity(b, 30) = Vec3(0.0, std::nan(""), 0.0);
  m->advance(scene, 1e-9, 1e-9);
  const Index first = firstBadByDefinition(b);
  ASSERT_LT(first, static_cast<Index>(b.size()));
  Body& other = *scene.bodies[0];
  EXPECT_EQ(firstBadByDefinition(other), static_cast<Index>(other.size()));  // untouched
  const std::string fromAdvance = stateCheckMessage(*m, scene);
  EXPECT_NE(fromAdvance.find("body 'second', particle " + std::to_string(first) + " "),
            std::string::npos)
      << fromAdvance;
  dropByproducts(*m);
  EXPECT_EQ(stateCheckMessage(*m, scene), fromAdvance);
}

// Requirement: a body the module does not act on keeps no mechanics fields.
TEST(MechanicsModule, BodiesSelection) {
  Scene scene = blockScene();
  scene.bodies.push_back(makeBody("other", "{type: box, min: [0.01, 0, 0], max: [0.013, 0.003, 0.003]}",
                                  0.0005, elasticSteel()));
  auto m = makeMechanics(scene, "{bodies: blk}");
  EXPECT_TRUE(scene.bodies[0]->fields.has("velocity"));
  EXPECT_FALSE(scene.bodies[1]->fields.has("velocity"));
}

}  // namespace
}  // namespace tlsph
