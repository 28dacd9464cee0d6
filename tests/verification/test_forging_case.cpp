// The hot-forging cases end to end, run by the command line at the coarse spacing of 1.5 mm
// (350 particles for the upsetting, 490 for the block), each in well under a minute on one core:
//  1. isothermal upsetting against the FEM reference (../shared/reference/forging_fem,
//     iso_stick_*): stress-strain discrepancy;
//  2. coupled upsetting against the FEM reference (ctd_stick_adiab_heat_*): stress-strain and
//     centre temperature-rise discrepancies;
//  3. the block between two rigid bars (no reference): the balances.
// Discrepancy = RMS over the FEM points of (SPH - FEM) / FEM peak (reference_curve.hpp, README).
//
// Tolerances at 1.5 mm, from the committed studies (cases/hot_forging/studies/): resolution
// (coupled) and resolution_isothermal give, at 1.5 mm, 6.29 % (isothermal stress-strain),
// 5.68 % (coupled stress-strain) and 1.38 % (coupled temperature rise; the case's integrator is
// auto, which picks arkode-erk, the same to 1e-4 points as arkode-dirk); mass_scaling
// moves them by 0.09 and 0.01 points between the factors 1e6 and 1e7 (the case's 1e7 is
// quasi-static; 1e8 would add 1.2 points to the stress-strain discrepancy). Each
// tolerance is the measured value plus 10 % of it, which covers that spread and the rounding
// differences of another compiler or thread count (the runs are deterministic on one build)
// while a regression of a tenth of the discrepancy still fails. The studies show the
// discrepancies falling with the spacing (README), so these are not the case's accuracy, only
// what holds at this resolution.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "history_column.hpp"

namespace fs = std::filesystem;
using tlsph::testing::historyColumn;

namespace {

const std::string kCoarse =
    " --set bodies[0].spacing=1.5e-3 --set bodies[0].geometry.base=[0,0,-0.75e-3]"
    " --set bodies[0].geometry.length=16.5e-3";

nlohmann::json runCase(const std::string& name, const std::string& file, const std::string& sets,
                       fs::path& out) {
  out = fs::temp_directory_path() / ("tlsph_forging_case_" + name);
  const std::string cmd = std::string(TLSPH_BINARY) + " run " + TLSPH_SOURCE_DIR +
                          "/cases/hot_forging/" + file + " -o " + out.string() +
                          " --overwrite -q --set output.frames=false" + sets + " > " +
                          out.string() + ".log 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << "see " << out.string() << ".log";
  std::ifstream in(out / "summary.json");
  return nlohmann::json::parse(in);
}

void printForging(const char* what, const nlohmann::json& s) {
  const auto& f = s["metrics"]["forging"];
  std::printf("%s: stress-strain %.3f %% (max %.3f %%), die force %.2f kN (FEM %.2f), wall %.1f s\n",
              what, f["stress_strain_discrepancy_percent"].get<double>(),
              f["stress_strain_max_discrepancy_percent"].get<double>(),
              f["final_die_force_kN"].get<double>(), f["reference_final_die_force_kN"].get<double>(),
              s["wall_time_s"].get<double>());
}

// Discrepancies measured at 1.5 mm by the committed studies (%), see the comment at the top.
constexpr double kIsothermalStressStrain = 6.29;  // studies/resolution_isothermal/study.csv
constexpr double kCoupledStressStrain = 5.68;     // studies/resolution/study.csv
constexpr double kCoupledTemperatureRise = 1.38;  // studies/resolution/study.csv

}  // namespace

// Requirement: the isothermal upsetting at 1.5 mm reproduces the FEM stress-strain curve within
// the discrepancy its study measured (6.29 % + 10 %), quasi-statically (kinetic/internal below
// 0.2 % past 1 % strain; measured 0.1 %) and with a closed energy balance.
TEST(ForgingCase, IsothermalCoarseStressStrainWithinStudiedDiscrepancy) {
  fs::path out;
  const nlohmann::json s = runCase("isothermal", "isothermal.yaml", kCoarse, out);
  ASSERT_EQ(s["status"], "completed");
  printForging("isothermal 1.5 mm", s);
  const auto& f = s["metrics"]["forging"];
  EXPECT_EQ(f["stress_strain_reference_points"]["covered"], f["stress_strain_reference_points"]["total"]);
  EXPECT_LE(f["stress_strain_discrepancy_percent"].get<double>(), 1.1 * kIsothermalStressStrain);
  EXPECT_LT(f["max_kinetic_internal_ratio_past_1pct_strain"].get<double>(), 2e-3);
  EXPECT_LT(s["mechanics"]["energy_balance_error"].get<double>(), 1e-6);
  EXPECT_TRUE(fs::is_regular_file(out / "forging_curves.csv"));
}

// Requirement: the coupled upsetting at 1.5 mm reproduces the FEM stress-strain curve and the
// centre temperature rise within the discrepancies its study measured (+ 10 %); the
// temperature rise is within the 5 % target already at this resolution.
TEST(ForgingCase, CoupledCoarseStressStrainAndTemperatureWithinStudiedDiscrepancy) {
  fs::path out;
  const nlohmann::json s = runCase("coupled", "coupled.yaml", kCoarse, out);
  ASSERT_EQ(s["status"], "completed");
  printForging("coupled 1.5 mm", s);
  const auto& f = s["metrics"]["forging"];
  std::printf("  temperature rise %.3f %%, centre rise %.2f K (FEM %.2f)\n",
              f["temperature_rise_discrepancy_percent"].get<double>(),
              f["final_centre_temperature_rise_K"].get<double>(),
              f["reference_final_centre_temperature_rise_K"].get<double>());
  EXPECT_LE(f["stress_strain_discrepancy_percent"].get<double>(), 1.1 * kCoupledStressStrain);
  EXPECT_LE(f["temperature_rise_discrepancy_percent"].get<double>(), 1.1 * kCoupledTemperatureRise);
  EXPECT_LE(f["temperature_rise_discrepancy_percent"].get<double>(), 5.0);
  EXPECT_LT(f["max_kinetic_internal_ratio_past_1pct_strain"].get<double>(), 2e-3);
  EXPECT_LT(s["mechanics"]["energy_balance_error"].get<double>(), 1e-6);
}

// Requirement: the block pressed between two rigid bars (penalty contact, friction, friction
// and plastic heating into conduction) runs to the end, and its balances close:
//  - momentum: the two bars' forces are equal and opposite up to the block's inertia, which
//    quasi-statics makes negligible (|F_top + F_bottom| below 1e-3 of |F_top| at every history
//    row once the bars carry load), and they push along z only (the set-up is symmetric in x);
//  - mechanical energy: the tools' work equals internal + contact + viscous + kinetic energy
//    (energy_balance_error below 1e-6; measured 2e-8);
//  - heat: adiabatic surfaces, so the thermal module's heat content rises by exactly the
//    plastic heat plus the friction heat handed over (the conduction operator conserves heat
//    to round-off: measured 3e-11 J of 181 J; tolerance 1e-9 of the heat content, 2.9e-6 J);
//  - the plastic heat is beta = 0.9 times the plastic dissipation of the mechanics.
TEST(ForgingCase, BlockBetweenBarsRunsStablyWithClosedBalances) {
  fs::path out;
  const nlohmann::json s =
      runCase("block_between_bars", "block_between_bars.yaml", " --set bodies[0].spacing=1.5e-3", out);
  ASSERT_EQ(s["status"], "completed");
  const auto top = historyColumn(out, "top_bar_force_z [N]");
  const auto bottom = historyColumn(out, "bottom_bar_force_z [N]");
  const auto topX = historyColumn(out, "top_bar_force_x [N]");
  ASSERT_EQ(top.size(), bottom.size());
  ASSERT_GT(top.size(), 10u);
  double peak = 0.0;
  for (double f : top) peak = std::max(peak, std::abs(f));
  EXPECT_GT(peak, 1e4);  // the bars did press (measured 46.5 kN at the end)
  for (std::size_t k = 0; k < top.size(); ++k) {
    if (std::abs(top[k]) < 0.1 * peak) continue;
    EXPECT_LE(std::abs(top[k] + bottom[k]), 1e-3 * std::abs(top[k])) << "row " << k;
    EXPECT_LE(std::abs(topX[k]), 1e-3 * std::abs(top[k])) << "row " << k;
  }
  EXPECT_LT(s["mechanics"]["energy_balance_error"].get<double>(), 1e-6);
  const auto heat = historyColumn(out, "thermal_heat_content [J]");
  const double handed = s["coupling"]["plastic_heat_J"].get<double>() +
                        s["coupling"]["friction_heat_J"].get<double>();
  std::printf("bars: peak force %.1f kN, heat content rise %.4f J, plastic + friction heat %.4f J\n",
              peak / 1e3, heat.back() - heat.front(), handed);
  EXPECT_NEAR(heat.back() - heat.front(), handed, 1e-9 * heat.back());
  // The thermal module's own balance (summary thermal.heat_balance): the block's enthalpy
  // change against the heat its sources put in, to round-off (measured 1.2e-15 here).
  EXPECT_LT(s["thermal"]["heat_balance"]["bodies"]["block"]["relative_residual"].get<double>(),
            1e-11);
  EXPECT_GT(s["coupling"]["friction_heat_J"].get<double>(), 0.0);
  EXPECT_NEAR(s["coupling"]["plastic_heat_J"].get<double>(),
              0.9 * s["mechanics"]["energy"]["plastic_dissipation_J"].get<double>(),
              1e-9 * s["coupling"]["plastic_heat_J"].get<double>());
}

// Requirement: the billet upset on a cold, elastic anvil (billet_on_anvil.yaml: heat conduction
// across the billet-anvil contact, physics/thermal/body_conductance.hpp) runs to the end, and
// - heat: the die and the free surfaces are adiabatic, so the heat content of the two bodies
//   rises by exactly the plastic heat plus the friction heat handed over: the contact moves heat
//   between the bodies and makes none (tolerance 1e-9 of the heat content, as for the bars);
// - the contact did conduct: heat flowed from the billet into the anvil at every history row
//   after the first window, through at least 98 % of the billet's foot at every row (measured:
//   98.95 % at least, in light contact at the start; 107.8 % at the end, the foot barrelled),
//   and the anvil's hottest particle warmed, and the billet's coldest cooled, by more than
//   50 K (measured at 1.5 mm: 147 K and 115 K; at the case's 1 mm: 157 K and 110 K);
// - mechanical energy: energy_balance_error below 1e-6.
// The anvil is elastic-only (flow_stress none): before this case, plastic heating into
// conduction turned its sigma_y = inf times zero plastic strain into NaN heat sources.
TEST(ForgingCase, BilletOnAnvilConductsHeatAcrossTheContactWithClosedBalances) {
  fs::path out;
  const nlohmann::json s = runCase("billet_on_anvil", "billet_on_anvil.yaml",
                                   " --set bodies[0].spacing=1.5e-3 --set bodies[1].spacing=1.5e-3",
                                   out);
  ASSERT_EQ(s["status"], "completed");
  const auto heat = historyColumn(out, "thermal_heat_content [J]");
  const double handed = s["coupling"]["plastic_heat_J"].get<double>() +
                        s["coupling"]["friction_heat_J"].get<double>();
  const auto rate = historyColumn(out, "contact_heat_rate_billet_anvil [W]");
  const auto area = historyColumn(out, "contact_area_billet_anvil [m^2]");
  const auto anvil = historyColumn(out, "T_max_anvil [K]");
  const auto billet = historyColumn(out, "T_min_billet [K]");
  ASSERT_GT(rate.size(), 10u);
  std::printf("billet on anvil: heat content rise %.4f J, plastic + friction heat %.4f J, "
              "contact %.3e m^2, %.1f W at the end; anvil T_max %.1f K, billet T_min %.1f K\n",
              heat.back() - heat.front(), handed, area.back(), rate.back(), anvil.back(),
              billet.back());
  EXPECT_NEAR(heat.back() - heat.front(), handed, 1e-9 * heat.back());
  // Each body's balance (summary thermal.heat_balance) closes to round-off with the contact's
  // heat (measured 2.5e-16 each here), and the contact took heat from the billet (447 J).
  const auto& balance = s["thermal"]["heat_balance"];
  for (const char* body : {"billet", "anvil"})
    EXPECT_LT(balance["bodies"][body]["relative_residual"].get<double>(), 1e-11) << body;
  EXPECT_LT(balance["conditions"][0]["heat_J"].get<double>(), 0.0);
  // The foot's 10 x 10 mm: the fill fits 7 x 7 particles to the box (1.43 mm apart in x, y).
  const double foot = 1e-4;
  double least = foot;
  for (std::size_t k = 0; k < rate.size(); ++k) {
    least = std::min(least, area[k]);
    if (k > 0) EXPECT_GT(rate[k], 0.0) << "row " << k;
  }
  std::printf("billet on anvil: smallest contact area %.4e m^2 of the foot's %.4e\n", least, foot);
  EXPECT_GT(least, 0.98 * foot);
  EXPECT_GT(anvil.back() - 293.15, 50.0);
  EXPECT_GT(673.15 - billet.back(), 50.0);
  EXPECT_LT(s["mechanics"]["energy_balance_error"].get<double>(), 1e-6);
}
