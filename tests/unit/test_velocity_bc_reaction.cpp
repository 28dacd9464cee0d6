// The reaction force of a velocity boundary condition (velocity_bc.hpp): R = -sum f over the
// prescribed components of the entry's particles, recorded as <name>_reaction_force_x/y/z (N).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "unit/test_mechanics_fixtures.hpp"

namespace tlsph {
namespace {

using namespace tlsph::testing;

constexpr Real kE = 200.0e9, kNu = 0.3, kS = 1.0e-3;  // elasticSteel(), spacing
constexpr int kNx = 4, kNy = 4, kNz = 12;

Scene barScene() {
  Scene scene;
  scene.bodies.push_back(makeBody(
      "bar",
      "{type: box, min: [0, 0, 0], max: [" + std::to_string(kNx * kS) + ", " +
          std::to_string(kNy * kS) + ", " + std::to_string(kNz * kS) + "]}",
      kS, elasticSteel(kNu), 1.5));
  Body& b = *scene.bodies[0];
  for (int k = 0; k < kNz; ++k) {
    std::vector<Index> layer;
    for (std::size_t i = 0; i < b.size(); ++i)
      if (std::abs(b.X()[i].z() - (k + 0.5) * kS) < 0.25 * kS) layer.push_back(static_cast<Index>(i));
    b.addSet("layer" + std::to_string(k), layer);
  }
  return scene;
}

Real historyValue(const HistoryRow& row, const std::string& name) {
  const Real* v = row.find(name);
  EXPECT_NE(v, nullptr) << name;
  return v ? *v : std::nan("");
}

// Requirement: the reactions of an elastic bar in homogeneous uniaxial compression transmit the
// analytic force E A eps across the mid-plane. Every layer k carries the vz of the homogeneous
// field, vz = -r (Z_k - Zc), and every particle starts with the homogeneous lateral field
// nu r (X - Xc) (no wave is launched). By equilibrium of the upper half, the sum of the
// reactions of the layers above the mid-plane is minus the force the lower half exerts across
// it, sigma_zz A = -E A eps, eps = -ln(1 - r t) (A = 16 mm^2 exact); likewise below. Expected
// deviation: the geometric non-linearity at eps = 1e-3 (~1e-3 relative): tolerance 0.5 %.
// (Measured: 0.05 %. The end layer alone carries 1.34 E A eps and the three layers within the
// kernel support of the end face -0.34 E A eps: the corrected-kernel nodal force of a uniform
// stress does not vanish where the support is truncated, so a die force must be read on a set
// whose free neighbours are in equilibrium, as in the forging case, not on one layer of a
// prescribed field.)
TEST(VelocityBcReaction, ElasticBarReactionsTransmitEAStrain) {
  Scene scene = barScene();
  Body& b = *scene.bodies[0];
  const Real v = 0.05, gauge = (kNz - 1) * kS, r = 2.0 * v / gauge;
  const Vec3 c(0.5 * kNx * kS, 0.5 * kNy * kS, 0.5 * kNz * kS);
  std::string bcs;
  for (int k = 0; k < kNz; ++k)
    bcs += (k ? ", " : "") + std::string("{name: layer") + std::to_string(k) +
           "_die, body: bar, set: layer" + std::to_string(k) +
           ", vz: " + std::to_string(-r * ((k + 0.5) * kS - c.z())) + "}";
  auto m = makeMechanics(scene, "{boundary_conditions: [" + bcs + "]}");
  for (std::size_t i = 0; i < b.size(); ++i) {
    const Vec3 d = b.X()[i] - c;
    velocity(b, static_cast<Index>(i)) = Vec3(kNu * r * d.x(), kNu * r * d.y(), 0.0);
  }
  m->initialize(scene);
  const Real strain = 1.0e-3, tEnd = strain / r;
  run(*m, scene, tEnd);
  HistoryRow row;
  m->recordHistory(scene, row);
  const Real eps = -std::log(1.0 - r * scene.time);
  const Real expected = kE * (kNx * kS) * (kNy * kS) * eps;
  Real upper = 0.0, lower = 0.0;
  for (int k = 0; k < kNz; ++k)
    (k < kNz / 2 ? lower : upper) +=
        historyValue(row, "layer" + std::to_string(k) + "_die_reaction_force_z");
  std::printf("E A eps %.6g N; reactions above the mid-plane %.6g N, below %.6g N; end layer "
              "alone %.6g N\n",
              expected, upper, lower, historyValue(row, "layer11_die_reaction_force_z"));
  EXPECT_NEAR(upper, -expected, 0.005 * expected);
  EXPECT_NEAR(lower, expected, 0.005 * expected);
  // Components an entry does not prescribe have no reaction.
  EXPECT_EQ(historyValue(row, "layer11_die_reaction_force_x"), 0.0);
  EXPECT_EQ(historyValue(row, "layer11_die_reaction_force_y"), 0.0);
  nlohmann::json summary;
  m->writeSummary(summary);
  EXPECT_DOUBLE_EQ(summary["mechanics"]["reaction_forces_N"]["layer11_die"][2].get<Real>(),
                   historyValue(row, "layer11_die_reaction_force_z"));
}

// Requirement (momentum balance, exact for the discrete scheme: the internal forces are
// pairwise antisymmetric): the momentum of the free components changes by the impulse of all
// the reactions, dP = dt (R^n + R^{n+1}) / 2 per kick-drift-kick step, here for a sudden,
// sticking compression (both end layers fully prescribed, waves running through the bar), with
// unnamed entries (default names <body>_<set>).
TEST(VelocityBcReaction, ReactionsBalanceTheMomentumOfTheFreeParticles) {
  Scene scene = barScene();
  Body& b = *scene.bodies[0];
  auto m = makeMechanics(scene,
                         "{boundary_conditions: [{body: bar, set: layer0, velocity: [0, 0, 2.0]},"
                         " {body: bar, set: layer" + std::to_string(kNz - 1) +
                             ", velocity: [0.5, 0, -1.0]}]}");
  m->initialize(scene);
  const std::string top = "bar_layer" + std::to_string(kNz - 1), bottom = "bar_layer0";
  auto freeMomentum = [&] {
    Vec3 p = Vec3::Zero();
    for (std::size_t i = 0; i < b.size(); ++i) {
      const Index j = static_cast<Index>(i);
      const std::uint8_t mask = std::abs(b.X()[i].z() - 0.5 * kS) < 0.25 * kS ||
                                        std::abs(b.X()[i].z() - (kNz - 0.5) * kS) < 0.25 * kS
                                    ? 7
                                    : 0;
      for (int c = 0; c < 3; ++c)
        if (!(mask & (1u << c))) p[c] += b.m()[i] * velocity(b, j)[c];
    }
    return p;
  };
  auto reactions = [&] {
    HistoryRow row;
    m->recordHistory(scene, row);
    Vec3 r;
    for (int c = 0; c < 3; ++c) {
      const std::string axis(1, "xyz"[c]);
      r[c] = historyValue(row, top + "_reaction_force_" + axis) +
             historyValue(row, bottom + "_reaction_force_" + axis);
    }
    return r;
  };
  const Vec3 p0 = freeMomentum();
  Vec3 impulse = Vec3::Zero(), r0 = reactions();
  Real peak = 0.0;
  for (int step = 0; step < 400; ++step) {
    const Real dt = m->stableStep(scene);
    m->advance(scene, scene.time, dt);
    scene.time += dt;
    m->checkState(scene);
    const Vec3 r1 = reactions();
    impulse += 0.5 * dt * (r0 + r1);
    peak = std::max(peak, r1.norm());
    r0 = r1;
  }
  const Vec3 dp = freeMomentum() - p0;
  std::printf("dP free (%.6g %.6g %.6g), impulse of the reactions (%.6g %.6g %.6g) N s\n",
              dp.x(), dp.y(), dp.z(), impulse.x(), impulse.y(), impulse.z());
  ASSERT_GT(peak, 0.0);
  // Round-off of 400 steps of sums over 192 particles: 1e-9 of the largest impulse scale.
  const Real tol = 1e-9 * peak * scene.time;
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(dp[c], impulse[c], tol) << "component " << c;
  EXPECT_GT(std::abs(impulse.z()), 1e3 * tol);  // the test is not trivially 0 = 0
}

// Requirement: two entries of one body with the same name are an input error naming the key.
TEST(VelocityBcReaction, DuplicateNamesAreRejected) {
  Scene scene = barScene();
  try {
    makeMechanics(scene, "{boundary_conditions: [{name: die, body: bar, set: layer0, fixed: true},"
                         " {name: die, body: bar, set: layer1, fixed: true}]}");
    FAIL() << "no error for a duplicate name";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'die' again"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("mechanics.yaml:"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tlsph
