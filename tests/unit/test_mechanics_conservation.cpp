// Conservation properties of the mechanics module in free flight.
#include <gtest/gtest.h>

#include <cmath>

#include "unit/test_mechanics_fixtures.hpp"

namespace tlsph {
namespace {

using namespace tlsph::testing;

// Requirement: a free body conserves linear momentum to round-off and angular momentum to 1e-8
// relative, while it spins, translates and vibrates under a non-equilibrium pre-stress with
// plasticity, hourglass control and viscosity on. Reference: exact conservation laws. The
// stress, hourglass and viscous pair forces are antisymmetric (linear momentum exact) and the
// torque vanishes because F_i P_i^T = J sigma_i is symmetric and the other forces are central;
// kick-drift-kick then conserves both exactly up to round-off. Tolerances: linear 1e-12 of the
// momentum scale (sum m |v|) over 300 steps; angular 1e-8 (the bound).
TEST(MechanicsConservation, SpinningPrestressedBodyConservesMomenta) {
  Scene scene;
  scene.bodies.push_back(makeBody("rod", "{type: box, min: [0, 0, 0], max: [0.004, 0.003, 0.006]}",
                                  0.0005, armcoIron()));
  Body& b = *scene.bodies[0];
  auto mech = makeMechanics(scene, "{hourglass_coefficient: 10, viscosity_alpha: 1}");
  const Vec3 omega(2000.0, -1000.0, 3000.0), v0(50.0, -20.0, 10.0), c(0.002, 0.0015, 0.003);
  auto& sigma = b.fields.require<Mat3>("cauchy_stress", "test");
  Mat3 s0;
  s0 << 400e6, 50e6, 0, 50e6, -100e6, 20e6, 0, 20e6, 150e6;  // beyond yield: plastic flow
  for (std::size_t i = 0; i < b.size(); ++i) {
    velocity(b, i) = v0 + omega.cross(b.x()[i] - c);
    sigma[i] = s0 * (1.0 + 0.3 * std::sin(3000.0 * b.X()[i].z()));  // non-uniform
  }
  mech->initialize(scene);
  const Momenta start = momenta(b);
  const Real scale = start.linearScale, scaleL = start.angularScale;
  for (int s = 0; s < 300; ++s) {
    const Real dt = mech->stableStep(scene);
    mech->advance(scene, scene.time, dt);
    scene.time += dt;
    ++scene.step;
  }
  mech->checkState(scene);
  const Momenta end = momenta(b);
  EXPECT_LT((end.linear - start.linear).norm() / scale, 1e-12);
  EXPECT_LT((end.angular - start.angular).norm() / start.angular.norm(), 1e-8);
  EXPECT_LT((end.angular - start.angular).norm() / scaleL, 1e-8);
  // It did deform plastically (the test exercises the return mapping).
  const auto& ep = b.fields.require<Real>("plastic_strain", "test");
  EXPECT_GT(*std::max_element(ep.begin(), ep.end()), 1e-4);
}

// Requirement: the energy balance closes in free vibration (no tools, no BCs): kinetic +
// internal + hourglass + viscous = initial kinetic. Reference: energy conservation. Two
// tolerances: (1) the balance as reported within 1 %, the kick-drift-kick defect
// dt^2/8 sum (|f^{n+1}|^2 - |f^n|^2)/m being O((omega dt)^2) of the high-frequency energy;
// (2) with that defect taken out, the balance is an identity of the discrete scheme (the
// material-side work sum V P:Fdot equals the work of the stress forces only if the forces are
// the exact derivative of the discrete energy, transposes included): 1e-9, round-off over a few
// hundred steps.
TEST(MechanicsConservation, EnergyBalanceClosesInFreeVibration) {
  Scene scene;
  scene.bodies.push_back(makeBody("blk", "{type: box, min: [0, 0, 0], max: [0.004, 0.004, 0.004]}",
                                  0.0005, elasticSteel()));
  Body& b = *scene.bodies[0];
  auto mech = makeMechanics(scene, "{}");
  for (std::size_t i = 0; i < b.size(); ++i)
    velocity(b, i) = Vec3(0, 0, 20.0 * (b.X()[i].z() - 0.002) / 0.002);  // stretching mode
  mech->initialize(scene);
  run(*mech, scene, 4e-6);
  const EnergyAccount& e = mech->energy();
  EXPECT_LT(e.balanceError(), 1e-2) << "kinetic " << e.kinetic << " internal " << e.internal;
  EXPECT_LT(std::abs(e.imbalance() - e.integrationDefect) / e.initialKinetic, 1e-9)
      << "imbalance " << e.imbalance() << " defect " << e.integrationDefect;
  EXPECT_GT(e.internal, 0.1 * e.initialKinetic);  // energy did go into strain
  EXPECT_EQ(e.plastic, 0.0);
}

}  // namespace
}  // namespace tlsph
