// The time loop's breakdown (summary.json `timing`): sections that do not overlap and cover
// only what the scene built, each measured on the steady clock; the parallel phases' per-thread
// busy time.
#include <gtest/gtest.h>
#include <omp.h>

#include <chrono>
#include <set>
#include <string>
#include <thread>

#include "coupling/coupling_manager.hpp"
#include "framework/section_timer.hpp"
#include "framework/thread_busy.hpp"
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

// Two threads that work 20 and 60 ms before the barrier: each slot gets at least its own
// sleep and not the wait for the other, and the imbalance is max / mean - 1 = 60 / 40 - 1 =
// 0.5 when the sleeps last exactly their request (overruns of up to 10 ms each: 0.33-0.56).
TEST(ThreadBusy, EachThreadGetsItsOwnTimeBeforeTheBarrier) {
  ThreadBusy busy(2);  // the suite runs with OMP_NUM_THREADS=1; num_threads(2) overrides it
  const auto before = SectionTimer::Clock::now();
  int team = 0;
#pragma omp parallel num_threads(2)
  {
    {
      const ThreadBusy::Scope timed(busy);
      std::this_thread::sleep_for(std::chrono::milliseconds(omp_get_thread_num() == 0 ? 20 : 60));
    }
#pragma omp barrier
#pragma omp single
    team = omp_get_num_threads();
  }
  const double outer =
      std::chrono::duration<double>(SectionTimer::Clock::now() - before).count();
  if (team < 2) GTEST_SKIP() << "the OpenMP thread limit is below two";
  const std::vector<double> s = busy.seconds();
  ASSERT_EQ(s.size(), 2u);
  EXPECT_GE(s[0], 0.020);
  EXPECT_GE(s[1], 0.060);
  EXPECT_LT(s[0], 0.060);  // not thread 0's wait for thread 1 at the barrier
  EXPECT_LE(s[1], outer);
  const nlohmann::json j = busy.summary();
  EXPECT_EQ(j["busy_s"].get<std::vector<double>>(), s);
  EXPECT_DOUBLE_EQ(j["imbalance"].get<double>(), s[1] / (0.5 * (s[0] + s[1])) - 1.0);
  EXPECT_GT(j["imbalance"].get<double>(), 0.3);
  EXPECT_LT(j["imbalance"].get<double>(), 0.6);
}

TEST(ThreadBusy, OneThreadHasNoImbalance) {
  ThreadBusy busy;
  {  // outside a parallel region: thread 0
    const ThreadBusy::Scope timed(busy);
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  EXPECT_EQ(busy.seconds().size(), 1u);
  EXPECT_EQ(busy.summary()["imbalance"].get<double>(), 0.0);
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
  // Each thread's busy time lies inside the wall time of the phase it belongs to.
  const std::pair<const char*, const char*> busyIn[] = {
      {"kinematics_and_stress", "kinematics_and_stress"},
      {"internal_force_pairs", "internal_and_contact_forces"}};
  for (const auto& [name, phase] : busyIn) {
    ASSERT_TRUE(t["thread_busy"].contains(name)) << name;
    const auto busy = t["thread_busy"][name]["busy_s"].get<std::vector<double>>();
    const double wall = t["mechanics"][phase].get<double>();
    ASSERT_FALSE(busy.empty()) << name;
    ASSERT_LE(busy.size(), static_cast<std::size_t>(omp_get_max_threads())) << name;
    for (double b : busy) {
      EXPECT_GT(b, 0.0) << name;
      EXPECT_LE(b, wall) << name;
    }
  }
}

}  // namespace

// Without hourglass control (the vectorised force pass; the coupled run below takes the
// general one) and on two threads (the suite runs with OMP_NUM_THREADS=1), so that both
// threads' busy times are reported.
TEST(SectionTimer, MechanicsOnlyRunTimesOnlyWhatItBuilt) {
  const int threads = omp_get_max_threads();
  omp_set_num_threads(2);  // before the modules size their per-thread slots
  Simulation sim(Input::loadString(std::string(kBlock) +
                                       "modules: {mechanics: {hourglass_coefficient: 0}}\n"
                                       "coupling: {exchanges: [{type: plastic-heating}]}\n",
                                   "timing_mechanics.yaml"));
  const nlohmann::json summary = tlsph::testing::runQuietly(sim, "section_timer_mechanics");
  if (omp_get_thread_limit() >= 2)
    for (const char* phase : {"kinematics_and_stress", "internal_force_pairs"})
      EXPECT_EQ(summary["timing"]["thread_busy"][phase]["busy_s"].size(), 2u) << phase;
  const std::set<std::string> expected = {"stable step", "mechanics",
                                          sim.coupling().exchangeNames().at(0), "state checks",
                                          "output"};
  EXPECT_EQ(sectionNames(summary["timing"]), expected);
  expectDisjointWithinTheLoop(summary);
  omp_set_num_threads(threads);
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
