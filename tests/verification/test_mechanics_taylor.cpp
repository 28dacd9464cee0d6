// Taylor impact of an Armco iron rod (paper §8.1, method.md §5): D 7.6 mm, L 25.4 mm, 221 m/s
// onto a rigid wall, Johnson-Cook iron of reference/materials.md, 100 us.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "physics/mechanics/taylor_metrics.hpp"
#include "unit/test_mechanics_fixtures.hpp"

namespace tlsph {
namespace {

using namespace tlsph::testing;

constexpr Real kRadius = 3.8e-3, kLength = 25.4e-3, kSpeed = 221.0;

struct TaylorRun {
  TaylorMetrics metrics, envelope;  // section measure (default), centres + half spacing
  EnergyAccount energy;
  double wallSeconds = 0;
  std::size_t particles = 0;
  long steps = 0;
};

// Adiabatic heating, as the coupling layer's plastic heating does it without conduction
// (method.md §4): rho0 c dT = beta sigma_y dep J per unit reference volume, with the Armco iron
// data of reference/materials.md (c = 452 J/(kg K), beta = 0.9).
void heatAdiabatically(Body& b) {
  constexpr Real beta = 0.9, specificHeat = 452.0;
  auto& T = b.fields.require<Real>("material_temperature", "test");
  const auto& dep = b.fields.require<Real>("plastic_strain_increment", "test");
  const auto& sy = b.fields.require<Real>("flow_stress", "test");
  const auto& J = b.fields.require<Real>("jacobian", "test");
  for (std::size_t i = 0; i < b.size(); ++i)
    T[i] += beta * sy[i] * dep[i] * J[i] / (b.density() * specificHeat);
}

TaylorRun runTaylor(Real spacing, Real endTime, const std::string& options = "",
                    Real smoothingRatio = 1.2, bool adiabatic = true) {
  Scene scene;
  scene.bodies.push_back(makeBody("rod",
                                  "{type: cylinder, radius: " + std::to_string(kRadius) +
                                      ", length: " + std::to_string(kLength) + "}",
                                  spacing, armcoIron(), smoothingRatio));
  scene.tools.push_back(ToolRegistry::instance().create(
      yaml("{type: plane, name: wall, point: [0, 0, 0], normal: [0, 0, 1], friction: 0}")));
  auto mech = makeMechanics(scene, "{initial_velocity: [{body: rod, velocity: [0, 0, -221.0]}]" +
                                       (options.empty() ? "" : ", " + options) + "}");
  const auto start = std::chrono::steady_clock::now();
  mech->initialize(scene);
  Body& body = *scene.bodies[0];
  run(*mech, scene, endTime, [&] {
    if (adiabatic) heatAdiabatically(body);
  });
  TaylorRun r;
  r.wallSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const Body& rod = *scene.bodies[0];
  r.metrics = measureTaylorSpecimen(rod, Vec3::UnitZ(), kLength);
  r.envelope = measureTaylorSpecimen(rod, Vec3::UnitZ(), kLength, 0.2, TaylorExtent::HalfSpacing);
  r.energy = mech->energy();
  r.particles = rod.size();
  r.steps = mech->steps();
  const TaylorMetrics exp = TaylorMetrics::armcoIronExperiment();
  const auto& T = rod.fields.require<Real>("material_temperature", "test");
  std::printf("Taylor max temperature %.0f K\n", *std::max_element(T.begin(), T.end()));
  std::printf("Taylor dr %.3f mm (%zu particles, %s): H %.2f D %.2f W %.2f mm, error %.2f %% "
              "(envelope: H %.2f D %.2f W %.2f, %.2f %%); %ld steps, %.1f s; "
              "KE %.3g J of %.3g, plastic %.3g, balance %.2e\n",
              spacing * 1e3, r.particles, options.c_str(), r.metrics.length * 1e3,
              r.metrics.faceDiameter * 1e3, r.metrics.diameterAt * 1e3,
              100 * r.metrics.error(exp), r.envelope.length * 1e3, r.envelope.faceDiameter * 1e3,
              r.envelope.diameterAt * 1e3, 100 * r.envelope.error(exp), r.steps, r.wallSeconds,
              r.energy.kinetic, r.energy.initialKinetic, r.energy.plastic,
              r.energy.balanceError());
  return r;
}

// Requirement: the energy balance of the Taylor impact closes within 1 % (the bound).
// Reference: conservation of energy, E_kin + E_int + E_hg + E_visc + E_contact = E_kin0 (the
// wall does no work). Coarse resolution (1 mm) to stay fast; the balance is a property of the
// integrator and the accounting, not of the resolution.
TEST(MechanicsTaylorImpact, EnergyBalanceUnderOnePercent) {
  const TaylorRun r = runTaylor(1.0e-3, 60e-6);
  EXPECT_LT(r.energy.balanceError(), 0.01);
  // Most of the kinetic energy went into plastic work (Taylor: ~90 %+ at this speed).
  EXPECT_GT(r.energy.plastic, 0.7 * r.energy.initialKinetic);
}

// Requirement: the paper's resolution (8600 particles, spacing 0.51 mm) reproduces the
// experiment (H 19.8, D 13.7, W 8.8 mm) with the eq. 73 error <= 3 % (issue #3 target; paper
// 1.39 %). Slow: run with TLSPH_TAYLOR_FULL=1.
TEST(MechanicsTaylorImpact, PaperResolutionMatchesExperiment) {
  if (!std::getenv("TLSPH_TAYLOR_FULL")) GTEST_SKIP() << "set TLSPH_TAYLOR_FULL=1 to run";
  const char* opts = std::getenv("TLSPH_TAYLOR_OPTIONS");
  const char* dr = std::getenv("TLSPH_TAYLOR_SPACING");
  const char* hr = std::getenv("TLSPH_TAYLOR_SMOOTHING");
  const TaylorRun r = runTaylor(dr ? std::atof(dr) : 0.51e-3, 100e-6, opts ? opts : "",
                                hr ? std::atof(hr) : 1.2, !std::getenv("TLSPH_TAYLOR_ISOTHERMAL"));
  EXPECT_LT(r.metrics.error(TaylorMetrics::armcoIronExperiment()), 0.03);
  EXPECT_LT(r.energy.balanceError(), 0.01);
}

}  // namespace
}  // namespace tlsph
