// The time loop's breakdown (summary.json `timing`): sections that do not overlap and cover
// only what the scene built, each measured on the steady clock.
#include <gtest/gtest.h>

#include <chrono>
#include <set>
#include <string>
#include <thread>

#include "coupling/coupling_manager.hpp"
#include "framework/section_timer.hpp"
#include "framework/simulation.hpp"
#include "run_quietly.hpp"

using namespace tlsph;

TEST(SectionTimer, ScopeMeasuresTheWallTimeItEncloses) {
  SectionTimer timer;
  const int a = timer.section("a");
  EXPECT_EQ(timer.section("a"), a);  // one slot per name
  const int b = timer.section("b");
  EXPECT_NE(a, b);
  const auto before = SectionTimer::Clock::now();
  {
    const SectionTimer::Scope timed(timer, a);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  const double outer =
      std::chrono::duration<double>(SectionTimer::Clock::now() - before).count();
  // The sleep lasts at least its request; the scope lies inside the outer interval.
  EXPECT_GE(timer.seconds(a), 0.020);
  EXPECT_LE(timer.seconds(a), outer);
  EXPECT_EQ(timer.seconds(b), 0.0);
}

TEST(SectionTimer, SummarySharesAndTheUncoveredRest) {
  SectionTimer timer;
  timer.add(timer.section("mechanics"), 3.0);
  timer.add(timer.section("output"), 0.5);
  timer.add(timer.section("mechanics"), 1.0);
  const nlohmann::json t = timer.summary(5.0);
  EXPECT_EQ(t["time_loop_s"].get<double>(), 5.0);
  EXPECT_EQ(t["sections"]["mechanics"]["seconds"].get<double>(), 4.0);
  EXPECT_EQ(t["sections"]["mechanics"]["share"].get<double>(), 0.8);
  EXPECT_EQ(t["sections"]["output"]["share"].get<double>(), 0.1);
  EXPECT_EQ(t["other_s"].get<double>(), 0.5);
  const std::string table = SectionTimer::table(t);
  // Largest first, then the rest and the total.
  const auto m = table.find("mechanics"), o = table.find("output"), r = table.find("other"),
             l = table.rfind("time loop");
  ASSERT_NE(m, std::string::npos) << table;
  EXPECT_LT(m, o);
  EXPECT_LT(o, r);
  EXPECT_LT(r, l);
  EXPECT_NE(table.find("80.0 %"), std::string::npos) << table;
}

namespace {

const char* kBlock =
    "materials:\n"
    "  - name: steel\n"
    "    density: 7850\n"
    "    elastic: {youngs_modulus: 200.0e+9, poisson_ratio: 0.3}\n"
    "    flow_stress: {type: perfectly-plastic, yield_stress: 2.0e+8}\n"
    "    thermal: {conductivity: 50.0, specific_heat: 500.0, expansion: 12.0e-6,\n"
    "              taylor_quinney: 0.9}\n"
    "bodies:\n"
    "  - name: block\n"
    "    material: steel\n"
    "    geometry: {type: box, min: [0, 0, 0], max: [4.0e-3, 2.0e-3, 2.0e-3]}\n"
    "    spacing: 0.5e-3\n"
    "    initial_velocity: [0, 0, -50.0]\n"
    "tools:\n  - {type: plane, name: wall, point: [0, 0, 0], normal: [0, 0, 1]}\n"
    "time: {end: 2.0e-6}\n"
    "output: {frames: false, checkpoint: false}\n";

std::set<std::string> sectionNames(const nlohmann::json& timing) {
  std::set<std::string> s;
  for (const auto& [name, v] : timing["sections"].items()) s.insert(name);
  return s;
}

// Sections must not overlap (a nested one would be counted twice): together they cover at most
// the time loop, which lies inside the run's wall time after set-up.
void expectDisjointWithinTheLoop(const nlohmann::json& summary) {
  const nlohmann::json& t = summary["timing"];
  double covered = 0.0;
  for (const auto& [name, v] : t["sections"].items()) {
    EXPECT_GE(v["seconds"].get<double>(), 0.0) << name;
    covered += v["seconds"].get<double>();
  }
  const double loop = t["time_loop_s"].get<double>();
  EXPECT_GT(t["sections"]["mechanics"]["seconds"].get<double>(), 0.0);
  EXPECT_LE(covered, loop);
  EXPECT_GE(t["other_s"].get<double>(), 0.0);
  EXPECT_LE(loop, summary["wall_time_s"].get<double>() - summary["setup_time_s"].get<double>());
  EXPECT_DOUBLE_EQ(t["particle_steps_per_s"].get<double>(),
                   summary["particles"].get<double>() * summary["steps"].get<double>() / loop);
  // The mechanics module's own phases lie inside its section.
  double phases = 0.0;
  for (const auto& [name, v] : t["mechanics"].items()) {
    EXPECT_GE(v.get<double>(), 0.0) << name;
    phases += v.get<double>();
  }
  EXPECT_LE(phases, t["sections"]["mechanics"]["seconds"].get<double>() * (1.0 + 1e-12));
}

}  // namespace

TEST(SectionTimer, MechanicsOnlyRunTimesOnlyWhatItBuilt) {
  Simulation sim(Input::loadString(std::string(kBlock) +
                                       "modules: {mechanics: {}}\n"
                                       "coupling: {exchanges: [{type: plastic-heating}]}\n",
                                   "timing_mechanics.yaml"));
  const nlohmann::json summary = tlsph::testing::runQuietly(sim, "section_timer_mechanics");
  const std::set<std::string> expected = {"stable step", "mechanics",
                                          sim.coupling().exchangeNames().at(0), "state checks",
                                          "output"};
  EXPECT_EQ(sectionNames(summary["timing"]), expected);
  expectDisjointWithinTheLoop(summary);
}

TEST(SectionTimer, CoupledRunTimesTheThermalModuleAndEachExchange) {
  Simulation sim(Input::loadString(
      std::string(kBlock) +
          "modules: {mechanics: {}, thermal: {integrator: {type: arkode-dirk}}}\n"
          "coupling: {thermal_every_steps: 5,\n"
          "  exchanges: [{type: plastic-heating}, {type: thermal-expansion}]}\n",
      "timing_coupled.yaml"));
  const nlohmann::json summary = tlsph::testing::runQuietly(sim, "section_timer_coupled");
  std::set<std::string> expected = {"stable step", "mechanics", "thermal", "state checks",
                                    "output"};
  for (const std::string& e : sim.coupling().exchangeNames()) expected.insert(e);
  ASSERT_EQ(sim.coupling().exchangeNames().size(), 2u);
  EXPECT_EQ(sectionNames(summary["timing"]), expected);
  EXPECT_GT(summary["timing"]["sections"]["thermal"]["seconds"].get<double>(), 0.0);
  expectDisjointWithinTheLoop(summary);
}
