// The coupling's exchanges reach history.csv: a short impact of a small iron rod on a rigid
// wall writes the column `plastic_heat [J]` (plastic-heating) beside the mechanics' energy
// balance, and the column is physically right, checked by conservation, not by earlier output:
//  - the accumulated plastic heat is beta times the plastic dissipation the mechanics reports
//    (both are sums of sigma_y dep J V over the same steps), at every history row;
//  - adiabatic (no thermal module): the heat is all in the particles' temperature,
//    sum m c (T - T0) = plastic_heat (constant specific heat);
//  - with conduction (thermal module, adiabatic surfaces): the thermal module receives it all,
//    sum m c (T - T0) = plastic_heat at the end of the last window, to the integrator tolerance.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "framework/simulation.hpp"
#include "run_quietly.hpp"
#include "scratch_path.hpp"

using namespace tlsph;

namespace {

const char* kRod =
    "materials:\n"
    "  - name: iron\n"
    "    density: 7870\n"
    "    elastic: {youngs_modulus: 207.0e+9, poisson_ratio: 0.29}\n"
    "    flow_stress: {type: johnson-cook, A: 175.0e+6, B: 380.0e+6, n: 0.32, C: 0.06,\n"
    "                  reference_strain_rate: 1.0, m: 0.55, reference_temperature: 293.0,\n"
    "                  melt_temperature: 1811.0}\n"
    "    thermal: {conductivity: 80.0, specific_heat: 452.0, expansion: 12.0e-6,\n"
    "              taylor_quinney: 0.9}\n"
    "bodies:\n"
    "  - name: rod\n"
    "    material: iron\n"
    "    geometry: {type: cylinder, base: [0, 0, 0], axis: [0, 0, 1], radius: 1.5e-3,\n"
    "               length: 4.0e-3}\n"
    "    spacing: 0.5e-3\n"
    "    initial_velocity: [0, 0, -200.0]\n"
    "    initial_temperature: 293.0\n"
    "tools:\n"
    "  - {type: plane, name: wall, point: [0, 0, 0], normal: [0, 0, 1]}\n"
    "time: {end: 4.0e-6}\n"
    "output: {frames: false, checkpoint: false, history_every_steps: 5}\n";

// history.csv as columns by header name ("plastic_heat [J]").
std::map<std::string, std::vector<double>> readHistory(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::vector<std::string> names;
  std::map<std::string, std::vector<double>> cols;
  if (!std::getline(in, line)) return cols;
  std::stringstream h(line);
  for (std::string c; std::getline(h, c, ',');) names.push_back(c);
  while (std::getline(in, line)) {
    std::stringstream s(line);
    std::size_t k = 0;
    for (std::string c; std::getline(s, c, ',') && k < names.size(); ++k)
      cols[names[k]].push_back(std::strtod(c.c_str(), nullptr));
  }
  return cols;
}

std::string historyOf(const std::string& name) {
  return (tlsph::testing::scratchPath("test_" + name) / "history.csv")
      .string();
}

Real heatContent(Simulation& sim, const std::string& field) {
  const Body& b = *sim.scene().bodies[0];
  const auto& T = b.fields.require<Real>(field, "test");
  Real q = 0.0;
  for (std::size_t i = 0; i < b.size(); ++i) q += b.m()[i] * 452.0 * (T[i] - 293.0);
  return q;
}

// Every row: plastic_heat = beta * plastic_dissipation, non-decreasing; returns the last value.
Real checkColumns(const std::string& history, Real beta) {
  const auto cols = readHistory(history);
  EXPECT_EQ(cols.count("plastic_heat [J]"), 1u) << "no plastic_heat column in " << history;
  EXPECT_EQ(cols.count("plastic_dissipation [J]"), 1u);
  if (!cols.count("plastic_heat [J]") || !cols.count("plastic_dissipation [J]")) return 0.0;
  const auto& heat = cols.at("plastic_heat [J]");
  const auto& work = cols.at("plastic_dissipation [J]");
  EXPECT_EQ(heat.size(), work.size());
  EXPECT_GE(heat.size(), 3u);
  for (std::size_t r = 0; r < heat.size() && r < work.size(); ++r) {
    // Same sums in another order (OpenMP reductions): round-off only.
    EXPECT_NEAR(heat[r], beta * work[r], 1e-12 * std::abs(beta * work[r]) + 1e-300) << "row " << r;
    if (r > 0) EXPECT_GE(heat[r], heat[r - 1]) << "row " << r;
  }
  return heat.back();
}

}  // namespace

TEST(CouplingHistory, AdiabaticPlasticHeatIsBetaTimesPlasticWorkAndHeatsTheRod) {
  Simulation sim(Input::loadString(std::string(kRod) +
                                       "modules: {mechanics: {}}\n"
                                       "coupling: {exchanges: [{type: plastic-heating}]}\n",
                                   "adiabatic_rod.yaml"));
  const nlohmann::json summary = tlsph::testing::runQuietly(sim, "coupling_history_adiabatic");
  const Real heat = checkColumns(historyOf("coupling_history_adiabatic"), 0.9);
  // The impact yields the rod: a real amount of heat (1/2 m v^2 is about 3.5 J here).
  EXPECT_GT(heat, 0.05);
  EXPECT_DOUBLE_EQ(heat, summary["coupling"]["plastic_heat_J"].get<double>());
  // Adiabatic: dT = q / (rho0 c) per particle, so the heat content is the column, to round-off.
  EXPECT_NEAR(heatContent(sim, "material_temperature"), heat, 1e-10 * heat);
}

TEST(CouplingHistory, ConductionReceivesThePlasticHeat) {
  Simulation sim(Input::loadString(
      std::string(kRod) +
          "modules:\n  mechanics: {}\n"
          "  thermal: {integrator: {type: arkode-dirk, rtol: 1.0e-8}}\n"
          "coupling: {thermal_every_steps: 10, exchanges: [{type: plastic-heating, beta: 0.8}]}\n",
      "conduction_rod.yaml"));
  tlsph::testing::runQuietly(sim, "coupling_history_conduction");
  const Real heat = checkColumns(historyOf("coupling_history_conduction"), 0.8);
  EXPECT_GT(heat, 0.05);
  // Adiabatic surfaces: the thermal module holds all the heat handed over (the last window
  // closes at the end time). Tolerance: the DIRK at rtol 1e-8 on a source that is constant over
  // each window; 1e-6 relative leaves room for the error control.
  EXPECT_NEAR(heatContent(sim, "temperature"), heat, 1e-6 * heat);
}
