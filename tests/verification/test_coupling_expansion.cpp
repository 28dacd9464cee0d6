// Thermal expansion through the coupled loop (mechanics + thermal + thermal-expansion exchange),
// against the analytic thermoelastic solutions:
//  - a free block heated uniformly by 300 K expands by the log strain alpha dT, stress-free;
//  - a fully constrained block develops the hydrostatic stress -E alpha dT / (1 - 2 nu).
// The block is heated by a uniform volumetric source (thermal boundary condition `source`), so
// the temperature rises linearly and the thermal module (ARKODE DIRK) integrates it exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "framework/simulation.hpp"
#include "run_quietly.hpp"

using namespace tlsph;

namespace {

constexpr Real kE = 200e9, kNu = 0.3, kAlpha = 12e-6, kRho = 7850, kC = 500, kT0 = 293.15;
constexpr Real kRise = 300.0, kEnd = 200e-6;

// The block is heated by a uniform volumetric source of rho c dT / t_end (W/m^3).
std::string expansionCase(const std::string& bc) {
  const std::string source = std::to_string(kRho * kC * kRise / kEnd);
  return "materials:\n"
         "  - name: steel\n"
         "    density: 7850\n"
         "    elastic: {youngs_modulus: 200.0e+9, poisson_ratio: 0.3}\n"
         "    thermal: {conductivity: 50.0, specific_heat: 500.0, expansion: 12.0e-6}\n"
         "bodies:\n"
         "  - name: block\n"
         "    material: steel\n"
         "    geometry: {type: box, min: [0, 0, 0], max: [4.0e-3, 4.0e-3, 4.0e-3]}\n"
         "    spacing: 0.5e-3\n"
         "    initial_temperature: 293.15\n"
         "modules:\n"
         "  mechanics: {" + bc + "}\n"
         "  thermal:\n"
         "    integrator: {type: arkode-dirk, rtol: 1.0e-8, atol: 1.0e-8}\n"
         "    boundary_conditions: [{type: source, set: all, value: " + source + "}]\n"
         "coupling: {thermal_every_steps: 5, exchanges: [{type: thermal-expansion}]}\n"
         "time: {end: 2.0e-4}\n"
         "output: {frames: false, checkpoint: false, history_every_steps: 0}\n";
}

Simulation& runHeated(Simulation& sim, const std::string& name) {
  tlsph::testing::runQuietly(sim, "expansion_" + name);
  return sim;
}

}  // namespace

// Reference: free thermal expansion of an isotropic solid, ln(stretch) = alpha (T - T0) in every
// direction and zero stress. Tolerance 0.5 % (the bound): the staggered coupling applies
// each window's thermal strain in the next window (5 steps of ~1400, 0.4 % of the rise at most
// before the last windows catch up) and the ramped heating excites elastic vibrations of
// relative size ~ (period / heating time) ~ 1e-3.
TEST(CouplingExpansion, FreeBlockExpandsByAlphaDeltaTStressFree) {
  Simulation sim(Input::loadString(expansionCase(""), "free_expansion.yaml"));
  runHeated(sim, "free");
  const Body& b = *sim.scene().bodies[0];
  const auto& T = b.fields.require<Real>("temperature", "test");
  const auto& F = b.fields.require<Mat3>("deformation_gradient", "test");
  const auto& sigma = b.fields.require<Mat3>("cauchy_stress", "test");
  Real worstStrain = 0, worstStress = 0;
  for (std::size_t i = 0; i < b.size(); ++i) {
    const Real expected = kAlpha * (T[i] - kT0);
    ASSERT_NEAR(T[i] - kT0, kRise, 1e-3 * kRise);  // the source heated it as intended
    for (int d = 0; d < 3; ++d)
      worstStrain = std::max(worstStrain, std::abs(std::log(F[i](d, d)) - expected) / expected);
    worstStress = std::max(worstStress, sigma[i].cwiseAbs().maxCoeff());
  }
  std::printf("free expansion: worst strain error %.3g, worst stress %.3g Pa\n", worstStrain,
              worstStress);
  EXPECT_LT(worstStrain, 0.005) << "worst relative error of the thermal strain";
  // Stress-free: below 1 % of the stress the same strain would cause if constrained.
  EXPECT_LT(worstStress, 0.01 * kE * kAlpha * kRise / (1 - 2 * kNu));
}

// Reference: a body held at zero displacement everywhere and heated uniformly carries the
// hydrostatic stress sigma = -3 K alpha dT = -E alpha dT / (1 - 2 nu). Tolerance 1 % (issue);
// the lag of the staggered coupling is one window of the last 5 steps (< 0.4 %).
TEST(CouplingExpansion, ConstrainedBlockStressIsMinusEAlphaDeltaTOverOneMinusTwoNu) {
  Simulation sim(Input::loadString(
      expansionCase("boundary_conditions: [{body: block, set: all, fixed: true}]"),
      "constrained_expansion.yaml"));
  runHeated(sim, "constrained");
  const Body& b = *sim.scene().bodies[0];
  const auto& T = b.fields.require<Real>("temperature", "test");
  const auto& sigma = b.fields.require<Mat3>("cauchy_stress", "test");
  Real worst = 0;
  for (std::size_t i = 0; i < b.size(); ++i) {
    const Real expected = -kE * kAlpha * (T[i] - kT0) / (1 - 2 * kNu);
    for (int d = 0; d < 3; ++d)
      worst = std::max(worst, std::abs(sigma[i](d, d) - expected) / std::abs(expected));
    EXPECT_LT(std::abs(sigma[i](0, 1)) + std::abs(sigma[i](1, 2)) + std::abs(sigma[i](0, 2)),
              1e-6 * std::abs(expected));
  }
  std::printf("constrained expansion: worst stress error %.3g\n", worst);
  EXPECT_LT(worst, 0.01) << "worst relative error of the hydrostatic thermal stress";
}
