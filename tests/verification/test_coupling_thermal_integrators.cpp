// The same coupled case (compression with plastic heating, conduction, temperature-dependent
// yield and thermal expansion) run with each of the four thermal integrators gives the same
// answer within their tolerances. The reference is the same case with arkode-dirk at a tight
// tolerance (rtol 1e-9): the question is whether swapping the integrator by one line of the
// case file changes the physics beyond the integrator's own error.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "framework/simulation.hpp"
#include "run_quietly.hpp"

using namespace tlsph;

namespace {

std::string compressionCase(const std::string& integrator) {
  return "materials:\n"
         "  - name: steel\n"
         "    density: 7850\n"
         "    elastic: {youngs_modulus: 200.0e+9, poisson_ratio: 0.3}\n"
         "    flow_stress: {type: johnson-cook, A: 300.0e+6, B: 400.0e+6, n: 0.3, C: 0.0,\n"
         "                  m: 1.0, reference_temperature: 293.15, melt_temperature: 1800.0}\n"
         "    thermal: {conductivity: 50.0, specific_heat: 500.0, expansion: 12.0e-6}\n"
         "bodies:\n"
         "  - name: billet\n"
         "    material: steel\n"
         "    geometry: {type: box, min: [0, 0, 0], max: [3.0e-3, 3.0e-3, 4.5e-3]}\n"
         "    spacing: 0.5e-3\n"
         "    initial_temperature: 293.15\n"
         "    sets:\n"
         "      - {name: bottom, region: {type: box, min: [-1, -1, -1], max: [1, 1, 0.5e-3]}}\n"
         "      - {name: top, region: {type: box, min: [-1, -1, 4.0e-3], max: [1, 1, 1]}}\n"
         "modules:\n"
         "  mechanics:\n"
         "    mass_scaling: 1.0e+6\n"
         "    boundary_conditions:\n"
         "      - {body: billet, set: bottom, vz: 6.75e-3}\n"
         "      - {body: billet, set: top, vz: -6.75e-3}\n"
         "  thermal: {integrator: " + integrator + "}\n"
         "coupling:\n"
         "  thermal_every_steps: 10\n"
         "  exchanges: [{type: plastic-heating}, {type: temperature-dependent-yield},\n"
         "              {type: thermal-expansion}]\n"
         "time: {end: 0.1}\n"
         "output: {frames: false, checkpoint: false, history_every_steps: 0}\n";
}

struct Result {
  std::vector<Real> T, seq;  // temperature, von Mises stress
};

Result run(const std::string& integrator, const std::string& name) {
  Simulation sim(Input::loadString(compressionCase(integrator), name + ".yaml"));
  tlsph::testing::runQuietly(sim, "tlsph_integrators_" + name);
  const Body& b = *sim.scene().bodies[0];
  Result r;
  r.T = b.fields.require<Real>("temperature", "test");
  for (const Mat3& s : b.fields.require<Mat3>("cauchy_stress", "test")) {
    const Mat3 dev = s - s.trace() / 3 * Mat3::Identity();
    r.seq.push_back(std::sqrt(1.5 * (dev.array() * dev.array()).sum()));
  }
  return r;
}

// Largest difference relative to a scale.
Real worst(const std::vector<Real>& a, const std::vector<Real>& b, Real scale) {
  Real w = 0;
  for (std::size_t i = 0; i < a.size(); ++i) w = std::max(w, std::abs(a[i] - b[i]) / scale);
  return w;
}

}  // namespace

TEST(CouplingThermalIntegrators, AllFourAgreeWithinTheirTolerances) {
  const Result ref = run("{type: arkode-dirk, rtol: 1.0e-9, atol: 1.0e-9}", "reference");
  Real rise = 0, stress = 0;
  for (std::size_t i = 0; i < ref.T.size(); ++i) {
    rise = std::max(rise, ref.T[i] - 293.15);
    stress = std::max(stress, ref.seq[i]);
  }
  ASSERT_GT(rise, 5.0) << "the case must heat noticeably for the comparison to mean anything";
  struct Case {
    const char* name;
    const char* integrator;
    Real tolerance;  // on T relative to the rise, and on stress relative to its maximum
  };
  // ARKODE at rtol 1e-6: local errors ~1e-6 of T (~3e-4 K) accumulate over ~200 windows to a
  // few 1e-2 K at most: 1e-3 of a rise of tens of K. Forward Euler is first order in its
  // substep (the explicit limit, ~1e-3 s here, one to a few per window): its error is of order
  // substep/(heating time) ~ 1e-2 of the rise; tolerance 2e-2.
  const Case cases[] = {
      {"dirk", "{type: arkode-dirk, rtol: 1.0e-6, atol: 1.0e-6}", 1e-3},
      {"imex", "{type: arkode-imex, rtol: 1.0e-6, atol: 1.0e-6}", 1e-3},
      {"erk", "{type: arkode-erk, rtol: 1.0e-6, atol: 1.0e-6}", 1e-3},
      {"euler", "{type: forward-euler}", 2e-2},
  };
  for (const auto& c : cases) {
    const Result r = run(c.integrator, c.name);
    const Real dT = worst(r.T, ref.T, rise), dS = worst(r.seq, ref.seq, stress);
    std::printf("%-6s temperature %.3g of the rise (%.1f K), stress %.3g of the maximum\n", c.name,
                dT, rise, dS);
    EXPECT_LT(dT, c.tolerance) << c.name;
    EXPECT_LT(dS, c.tolerance) << c.name;
  }
}
