// Wave propagation and finite stretching of bars.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "unit/test_mechanics_fixtures.hpp"

namespace tlsph {
namespace {

using namespace tlsph::testing;

std::vector<Index> where(const Body& b, const std::function<bool(const Vec3&)>& pred) {
  std::vector<Index> s;
  for (std::size_t i = 0; i < b.size(); ++i)
    if (pred(b.X()[i])) s.push_back(static_cast<Index>(i));
  return s;
}

// Requirement: a compressive step wave in a laterally constrained bar travels at the
// dilatational speed c_d = sqrt((K + 4G/3)/rho). Reference: that formula (5860 m/s for the
// steel); tolerance 2 % (the bound). The bar moves at -v0 onto its fixed end; the front
// passes two stations 20 spacings apart and its speed is their distance over the difference of
// the times at which they reach half of the velocity jump (the front is symmetric about that
// level, so its smearing by the viscosity and by dispersion cancels in the difference).
TEST(MechanicsWaves, ConstrainedBarWaveSpeedIsDilatational) {
  Scene scene;
  const Real dr = 0.001, L = 0.06;
  scene.bodies.push_back(makeBody("bar", "{type: box, min: [0, 0, 0], max: [0.004, 0.004, 0.06]}",
                                  dr, elasticSteel()));
  Body& b = *scene.bodies[0];
  b.addSet("end", where(b, [&](const Vec3& X) { return X.z() < dr; }));
  auto m = makeMechanics(scene,
                         "{boundary_conditions: [{body: bar, set: end, fixed: true},"
                         " {body: bar, set: all, vx: 0, vy: 0}],"
                         " initial_velocity: [{body: bar, velocity: [0, 0, -1.0]}]}");
  const Real z1 = 0.0205, z2 = 0.0405;
  const auto s1 = where(b, [&](const Vec3& X) { return std::abs(X.z() - z1) < 0.1 * dr; });
  const auto s2 = where(b, [&](const Vec3& X) { return std::abs(X.z() - z2) < 0.1 * dr; });
  ASSERT_FALSE(s1.empty());
  ASSERT_FALSE(s2.empty());
  auto meanVz = [&](const std::vector<Index>& s) {
    Real v = 0;
    for (Index i : s) v += velocity(b, i).z();
    return v / s.size();
  };
  m->initialize(scene);
  Real t1 = -1, t2 = -1, prev1 = meanVz(s1), prev2 = meanVz(s2), tPrev = 0;
  const Real cd = std::sqrt((200e9 / (3 * 0.4) + 4.0 / 3 * 200e9 / 2.6) / 7850.0);
  run(*m, scene, 1.3 * L / cd, [&] {
    const Real v1 = meanVz(s1), v2 = meanVz(s2), t = scene.time;
    if (t1 < 0 && v1 > -0.5) t1 = tPrev + (t - tPrev) * (-0.5 - prev1) / (v1 - prev1);
    if (t2 < 0 && v2 > -0.5) t2 = tPrev + (t - tPrev) * (-0.5 - prev2) / (v2 - prev2);
    prev1 = v1;
    prev2 = v2;
    tPrev = t;
  });
  ASSERT_GT(t1, 0);
  ASSERT_GT(t2, t1);
  const Real c = (z2 - z1) / (t2 - t1);
  std::printf("constrained bar: c = %.1f m/s, c_d = %.1f m/s (%.2f %%)\n", c, cd,
              100 * (c - cd) / cd);
  EXPECT_NEAR(c, cd, 0.02 * cd);
}

// Requirement: a bar pulled to 20 % engineering strain stays free of the tensile instability:
// the total Lagrangian kernel never sees the stretched configuration, so no particle clumping
// develops. Reference: homogeneous stretching. Bound: every pair keeps its distance ratio
// |x_ij|/|X_ij| within [0.85, 1.3]: a homogeneous stretch gives 1.2 along the bar and
// 1/sqrt(1.2) = 0.91 across (isochoric plastic flow), with the diagonals in between; clumping
// would drive some ratios far outside (pairs merging, < 0.5, or tearing apart, > 1.5).
// Armco iron necks only past ep = n = 0.32 (Considere), so the bar stays uniform at 20 %.
TEST(MechanicsWaves, BarPulledTo20PercentHasNoTensileInstability) {
  Scene scene;
  const Real dr = 0.0005, L = 0.01, v = 25.0;
  scene.bodies.push_back(makeBody("bar", "{type: box, min: [0, 0, 0], max: [0.002, 0.002, 0.01]}",
                                  dr, armcoIron()));
  Body& b = *scene.bodies[0];
  b.addSet("bottom", where(b, [&](const Vec3& X) { return X.z() < dr; }));
  b.addSet("top", where(b, [&](const Vec3& X) { return X.z() > L - dr; }));
  auto m = makeMechanics(scene,
                         "{boundary_conditions: [{body: bar, set: bottom, vz: -25.0},"
                         " {body: bar, set: top, vz: 25.0}]}");
  for (std::size_t i = 0; i < b.size(); ++i)
    velocity(b, i) = Vec3(0, 0, v * (2 * b.X()[i].z() / L - 1));  // no start-up shock
  m->initialize(scene);
  const Real lengthEnd = L - dr;  // distance between the end layers' centres
  run(*m, scene, 0.2 * lengthEnd / (2 * v));
  Real lo = 1e9, hi = 0;
  const NeighbourGraph& g = b.graph();
  for (Index i = 0; i < static_cast<Index>(b.size()); ++i)
    for (Offset k = g.begin(i); k < g.end(i); ++k) {
      const Index j = g.neighbours[k];
      const Real ratio = (b.x()[j] - b.x()[i]).norm() / (b.X()[j] - b.X()[i]).norm();
      lo = std::min(lo, ratio);
      hi = std::max(hi, ratio);
    }
  const auto& ep = b.fields.require<Real>("plastic_strain", "t");
  std::printf("bar at 20 %%: pair distance ratios in [%.3f, %.3f], max ep %.3f\n", lo, hi,
              *std::max_element(ep.begin(), ep.end()));
  EXPECT_GT(lo, 0.85);
  EXPECT_LT(hi, 1.3);
  Real epMid = 0;
  int nMid = 0;
  for (std::size_t i = 0; i < b.size(); ++i)
    if (std::abs(b.X()[i].z() - 0.5 * L) < L / 6) {
      epMid += ep[i];
      ++nMid;
    }
  EXPECT_GT(epMid / nMid, 0.15);  // it flowed plastically, ~ ln(1.2) = 0.18 in the middle
}

}  // namespace
}  // namespace tlsph
