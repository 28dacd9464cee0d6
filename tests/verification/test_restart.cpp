// Restart from checkpoint.h5 (issue #9): a restarted run must reproduce the uninterrupted run bit
// for bit (same build, same thread count: ctest runs with OMP_NUM_THREADS=1).
//  1. In process (Simulation): a small block (768 particles) compressed by a moving rigid plane,
//     with adiabatic plastic heating and thermal expansion, is run to the end; the same case is
//     run again to the middle (time.max_steps) and restarted from that run's final checkpoint.
//     Every field of every body, the tool state, time and step, and every module's private
//     state (saveState: the mechanics' stresses and forces of the last step, the energy account,
//     the coupling window, the exchanges' accumulators, the integrator's history) must be
//     identical bit for bit (memcmp), and history.csv and series.pvd identical byte for byte.
//  2. The same with the thermal module coupled (plastic heating -> heat source, temperature-
//     dependent yield, thermal expansion, contact conductance to the tool, convection), a
//     coupling window of 7 steps (the checkpoint falls inside a window), with forward Euler and
//     with the ARKODE integrators in their restartable mode (reset_every_window: true).
//  3. Without reset_every_window arkode-erk restarts close to, not exactly on, the uninterrupted
//     run (its step controller's history is not reachable through ARKODE 6.4): the difference is
//     measured and bounded at the level of the tolerances.
//  4. The command line: `tlsph run` in the background, SIGUSR1 writes a checkpoint and the run
//     goes on, SIGTERM stops it with exit code 5, summary.json status "interrupted" and a
//     readable checkpoint; `tlsph run --restart OUT/checkpoint.h5` then completes the run, and
//     its final checkpoint equals (bit for bit) the one of an uninterrupted run; summary.json says
//     it was restarted and counts all steps.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "coupling/coupling_manager.hpp"
#include "history_column.hpp"
#include "framework/errors.hpp"
#include "framework/output/checkpoint.hpp"
#include "framework/simulation.hpp"

using namespace tlsph;
namespace fs = std::filesystem;

namespace {

class Scratch {
 public:
  Scratch() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::temp_directory_path() /
            ("tlsph_restart_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~Scratch() { fs::remove_all(path_); }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  fs::path path_;
};

// The block: 8 x 8 x 12 particles of 1 mm, bottom layer held in z, a plane punch moving down.
// `thermal`: the integrator section of a coupled thermal module (empty: mechanics only, with
// adiabatic plastic heating). `slow` stretches the run (lower punch speed, longer end time).
std::string blockCase(const std::string& thermal, Real slow = 1.0,
                      const std::string& output = "{frames_every_steps: 50, history_every_steps: 10}") {
  std::ostringstream c;
  c.precision(17);
  c << "materials:\n"
       "  - name: steel\n"
       "    density: 7870\n"
       "    elastic: {youngs_modulus: 207.0e9, poisson_ratio: 0.29}\n"
       "    flow_stress: {type: johnson-cook, A: 175.0e6, B: 380.0e6, n: 0.32, C: 0, m: 0.55, "
       "reference_temperature: 293, melt_temperature: 1811}\n"
       "    thermal: {conductivity: 80.0, specific_heat: 452, taylor_quinney: 0.9, "
       "expansion: 1.2e-5}\n"
       "bodies:\n"
       "  - name: block\n"
       "    material: steel\n"
       "    geometry: {type: box, min: [0, 0, 0], max: [0.008, 0.008, 0.012]}\n"
       "    spacing: 0.001\n"
       "    initial_temperature: 293\n"
       "    sets:\n"
       "      - {name: bottom, region: {type: box, min: [-1, -1, -1], max: [1, 1, 0.001]}}\n"
       "tools:\n"
       "  - {type: plane, name: punch, point: [0, 0, 0.0125], normal: [0, 0, -1], "
       "velocity: [0, 0, "
    << -10.0 / slow
    << "], temperature: 400}\n"
       "modules:\n"
       "  mechanics:\n"
       "    mass_scaling: 100\n"
       "    boundary_conditions:\n"
       "      - {body: block, set: bottom, vz: 0}\n";
  if (!thermal.empty())
    c << "  thermal:\n"
         "    integrator: "
      << thermal
      << "\n"
         "    boundary_conditions:\n"
         "      - {type: contact, tool: punch, conductance: 1.0e6, gap: 0.0006}\n"
         "      - {type: convection, set: bottom, h: 5000, ambient: 250}\n"
         "      - {type: radiation, emissivity: 0.8, ambient: 250}\n"
         "coupling: {thermal_every_steps: 7, exchanges: [{type: plastic-heating}, "
         "{type: thermal-expansion}, {type: temperature-dependent-yield}]}\n";
  else
    c << "coupling: {exchanges: [{type: plastic-heating}, {type: thermal-expansion}]}\n";
  c << "time: {end: " << 2.6e-4 * slow
    << "}\n"
       "output: " << output << "\n";
  return c.str();
}

std::string writeCase(const Scratch& s, const std::string& name, const std::string& text) {
  const std::string path = s.file(name + ".yaml");
  std::ofstream(path) << text;
  return path;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

template <class T>
bool sameBytes(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

// Every field, tool, time and step, and every module's and the coupling manager's saveState,
// compared bit for bit. Returns the names of what differs.
std::vector<std::string> differences(Simulation& a, Simulation& b) {
  std::vector<std::string> diff;
  Scene &sa = a.scene(), &sb = b.scene();
  if (std::memcmp(&sa.time, &sb.time, sizeof sa.time) != 0) diff.push_back("time");
  if (sa.step != sb.step) diff.push_back("step");
  for (std::size_t k = 0; k < sa.bodies.size(); ++k) {
    const FieldStore &fa = sa.bodies[k]->fields, &fb = sb.bodies[k]->fields;
    for (const auto& name : fa.names()) {
      const bool same = std::visit(
          [&](const auto& va) {
            using V = std::decay_t<decltype(va)>;
            return sameBytes(va, std::get<V>(fb.storage(name)));
          },
          fa.storage(name));
      if (!same) diff.push_back("field " + name);
    }
  }
  for (std::size_t t = 0; t < sa.tools.size(); ++t) {
    const Tool &ta = *sa.tools[t], &tb = *sb.tools[t];
    if (std::memcmp(ta.displacement().data(), tb.displacement().data(), 3 * sizeof(Real)) ||
        std::memcmp(ta.force.data(), tb.force.data(), 3 * sizeof(Real)) ||
        std::memcmp(&ta.work, &tb.work, sizeof(Real)))
      diff.push_back("tool " + ta.name());
  }
  auto compare = [&](const std::string& owner, const ModuleArrays& ma, const ModuleArrays& mb) {
    for (const auto& [name, values] : ma) {
      auto it = mb.find(name);
      if (it == mb.end() || !sameBytes(values, it->second))
        diff.push_back(owner + " state " + name);
    }
    if (ma.size() != mb.size()) diff.push_back(owner + " state: array count");
  };
  for (std::size_t m = 0; m < a.modules().size(); ++m) {
    ModuleArrays ma, mb;
    a.modules()[m]->saveState(ma);
    b.modules()[m]->saveState(mb);
    compare(a.modules()[m]->name(), ma, mb);
  }
  ModuleArrays ca, cb;
  a.coupling().saveState(ca);
  b.coupling().saveState(cb);
  compare("coupling", ca, cb);
  return diff;
}

RunOptions options(const std::string& dir) {
  RunOptions o;
  o.outDir = dir;
  o.overwrite = true;
  o.showProgress = false;
  return o;
}

// Runs `casePath` to the end in full/, to step `middle` in half/, then restarts half/ from its
// checkpoint; compares the two final states. Returns the restarted run's summary.
struct RestartResult {
  std::vector<std::string> differences;
  nlohmann::json full, restarted;
  std::string fullDir, halfDir;
};
RestartResult runAndRestart(const Scratch& s, const std::string& casePath, long middle) {
  RestartResult r;
  r.fullDir = s.file("full");
  r.halfDir = s.file("half");
  Simulation full(Input::loadFile(casePath));
  r.full = full.run(options(r.fullDir));
  {
    Simulation half(Input::loadFile(casePath, {"time.max_steps=" + std::to_string(middle)}));
    half.run(options(r.halfDir));
  }
  Simulation restarted(Input::loadFile(casePath));
  RunOptions o = options(r.halfDir);
  o.overwrite = false;
  o.restartFrom = r.halfDir + "/checkpoint.h5";
  r.restarted = restarted.run(o);
  r.differences = differences(full, restarted);
  return r;
}

void expectBitExactRestart(const RestartResult& r, long middle) {
  EXPECT_TRUE(r.differences.empty()) << "first difference: " << r.differences.front()
                                     << " (" << r.differences.size() << " in all)";
  // Step 200 is both a history step (every 10) and a frame step (every 50): the continued
  // outputs are then byte for byte those of the uninterrupted run.
  EXPECT_EQ(slurp(r.fullDir + "/history.csv"), slurp(r.halfDir + "/history.csv"));
  EXPECT_EQ(slurp(r.fullDir + "/frames/series.pvd"), slurp(r.halfDir + "/frames/series.pvd"));
  EXPECT_EQ(r.restarted["status"], "completed");
  EXPECT_EQ(r.restarted["steps"], r.full["steps"]);
  EXPECT_EQ(r.restarted["restarted_from_step"], middle);
  EXPECT_EQ(r.restarted["mechanics"], r.full["mechanics"]);  // energies, step counts: whole run
  EXPECT_EQ(r.restarted["coupling"], r.full["coupling"]);
  if (r.full.contains("thermal")) {
    EXPECT_EQ(r.restarted["thermal"]["windows"], r.full["thermal"]["windows"]);
    EXPECT_EQ(r.restarted["thermal"]["heat_content_J"], r.full["thermal"]["heat_content_J"]);
  }
}

TEST(Restart, MechanicsWithAdiabaticHeatingIsBitExact) {
  Scratch s;
  const auto r = runAndRestart(s, writeCase(s, "block", blockCase("")), 200);
  ASSERT_GT(r.full["steps"].get<long>(), 300);
  expectBitExactRestart(r, 200);
}

// Two blocks in contact (physics/mechanics/body_contact.hpp): the upper one slides obliquely
// onto the lower one with friction, heated by friction between the bodies and by plasticity;
// they touch from about step 170 to 250, so the checkpoint at step 200 falls in the middle of
// the contact, whose closest approach over the run is restart state. `thermal`: the lines of a
// thermal module (empty: adiabatic), `upper`: the upper block's initial temperature (K),
// `k` the conductivity (W/(m K)) and `window` coupling.thermal_every_steps.
std::string blocksCase(const std::string& thermal = "", const std::string& upper = "293",
                       const std::string& k = "80.0", const std::string& window = "7") {
  return "materials:\n"
         "  - name: iron\n"
         "    density: 7870\n"
         "    elastic: {youngs_modulus: 207.0e9, poisson_ratio: 0.29}\n"
         "    flow_stress: {type: johnson-cook, A: 175.0e6, B: 380.0e6, n: 0.32, C: 0, m: 0.55, "
         "reference_temperature: 293, melt_temperature: 1811}\n"
         "    thermal: {conductivity: " + k + ", specific_heat: 452, taylor_quinney: 0.9}\n"
         "bodies:\n"
         "  - {name: lower, material: iron, spacing: 0.0005,\n"
         "     geometry: {type: box, min: [0, 0, 0], max: [0.004, 0.004, 0.002]}}\n"
         "  - {name: upper, material: iron, spacing: 0.0005, initial_velocity: [40, 0, -60],\n"
         "     initial_temperature: " + upper + ",\n"
         "     geometry: {type: box, min: [0.001, 0, 0.00235], max: [0.003, 0.004, 0.00435]}}\n"
         "modules:\n"
         "  mechanics: {body_friction: 0.3, contact_damping: 0.1}\n" + thermal +
         "coupling: {" + (thermal.empty() ? "" : "thermal_every_steps: " + window + ", ") +
         "exchanges: [{type: plastic-heating}, {type: friction-heating}]}\n"
         "time: {end: 1.2e-5}\n"
         "output: {frames_every_steps: 50, history_every_steps: 10}\n";
}

TEST(Restart, ContactBetweenBodiesIsBitExact) {
  Scratch s;
  const auto r = runAndRestart(s, writeCase(s, "blocks", blocksCase()), 200);
  ASSERT_GT(r.full["steps"].get<long>(), 300);
  ASSERT_GT(r.full["coupling"]["friction_heat_J"].get<double>(), 0.0);
  ASSERT_LT(r.full["mechanics"]["body_contact"]["closest_distance_ratio_min"].get<double>(), 1.0);
  expectBitExactRestart(r, 200);
}

// The same blocks 300 K apart with heat conduction across their contact
// (physics/thermal/body_conductance.hpp): the checkpoint at step 200 falls inside a window of
// 7 steps while they touch, so the restart must go on with that window's pairs (restart state:
// recomputed from the checkpoint's positions they reported another area until the next window).
TEST(Restart, HeatConductionBetweenBodiesIsBitExact) {
  Scratch s;
  const std::string thermal =
      "  thermal:\n"
      "    integrator: {type: forward-euler}\n"
      "    boundary_conditions:\n"
      "      - {type: body_contact, body: upper, other_body: lower, conductance: 1.0e7,\n"
      "         gap: 1.0e-4}\n";
  const auto r = runAndRestart(s, writeCase(s, "blocks", blocksCase(thermal, "593")), 200);
  ASSERT_GT(r.full["steps"].get<long>(), 300);
  // The contact conducted at the checkpoint's window.
  const std::vector<double> area =
      tlsph::testing::historyColumn(r.fullDir, "contact_area_upper_lower [m^2]");
  ASSERT_GT(area.at(20), 0.0);
  expectBitExactRestart(r, 200);
}

// The same with automatic windows (thermal_every_steps 0), which follow the thermal module's
// stable step at each window's start, with a conductivity high enough (2e6 W/(m K)) for windows
// of a few steps, and the checkpoint on a window boundary (the first step from 200 where the
// coupling manager's step_in_window is 0; history every step and no frames, so that the
// continued outputs are byte for byte the uninterrupted run's wherever it falls). The restart must then start from the operator and
// boundary terms of the restored configuration, as the uninterrupted run has them:
// initialize() built them for the reference one, and the restart chose other windows (found in
// review, with or without the body contact).
TEST(Restart, AutomaticThermalWindowsAreBitExactOnAWindowBoundary) {
  Scratch s;
  const std::string thermal =
      "  thermal:\n"
      "    integrator: {type: forward-euler}\n"
      "    boundary_conditions:\n"
      "      - {type: body_contact, body: upper, other_body: lower, conductance: 1.0e12}\n";
  std::string text = blocksCase(thermal, "593", "2.0e6", "0");
  const std::string output = "{frames_every_steps: 50, history_every_steps: 10}";
  text.replace(text.find(output), output.size(), "{frames: false, history_every_steps: 1}");
  const std::string path = writeCase(s, "blocks", text);
  long boundary = 0;
  for (long step = 200; step < 240 && boundary == 0; ++step) {
    Simulation probe(Input::loadFile(path, {"time.max_steps=" + std::to_string(step)}));
    probe.run(options(s.file("probe")));
    ModuleArrays state;
    probe.coupling().saveState(state);
    if (state.at("step_in_window").at(0) == 0.0 && state.at("steps_per_window").at(0) > 1.0)
      boundary = step;
  }
  ASSERT_GT(boundary, 0) << "no window boundary found in steps 200-239";
  const auto r = runAndRestart(s, path, boundary);
  ASSERT_GT(r.full["coupling"]["windows"].get<long>(), 20);
  expectBitExactRestart(r, boundary);
}

TEST(Restart, CoupledForwardEulerIsBitExact) {
  Scratch s;
  const auto r =
      runAndRestart(s, writeCase(s, "block", blockCase("{type: forward-euler}")), 200);
  ASSERT_GT(r.full["thermal"]["windows"].get<long>(), 40);
  expectBitExactRestart(r, 200);
}

TEST(Restart, CoupledArkodeWithResetEveryWindowIsBitExact) {
  for (const std::string type : {"arkode-dirk", "arkode-erk"}) {
    SCOPED_TRACE(type);
    Scratch s;
    const auto r = runAndRestart(
        s, writeCase(s, "block", blockCase("{type: " + type + ", reset_every_window: true}")),
        200);
    expectBitExactRestart(r, 200);
  }
}

// The same under a slow punch, where the Jacobi preconditioner would keep its diagonal over
// many windows (ThermalRhs::preconditionerDiagonal: a history a checkpoint does not hold);
// with reset_every_window the exact diagonal is used instead. Without that, this restart
// differed in the last bits of the heat content (found in review).
TEST(Restart, CoupledDirkWithResetEveryWindowIsBitExactUnderSlowDeformation) {
  Scratch s;
  const auto r = runAndRestart(
      s, writeCase(s, "block", blockCase("{type: arkode-dirk, reset_every_window: true}", 4.0)),
      800);
  expectBitExactRestart(r, 800);
}

// Measured, not bit-exact: the controller history of ERKStep is lost at the restart.
TEST(Restart, CoupledArkodeErkWithoutResetIsCloseButNotExact) {
  Scratch s;
  const auto r = runAndRestart(s, writeCase(s, "block", blockCase("{type: arkode-erk}")), 200);
  const Real a = r.full["thermal"]["heat_content_J"], b = r.restarted["thermal"]["heat_content_J"];
  std::cout << "arkode-erk without reset_every_window: heat content " << a << " J uninterrupted, "
            << b << " J restarted (relative difference " << std::abs(a - b) / a << "); "
            << r.differences.size() << " state arrays differ\n";
  EXPECT_LT(std::abs(a - b), 1e-5 * a);  // rtol 1e-6 per step; measured 8.8e-7
  EXPECT_EQ(r.restarted["mechanics"]["steps"], r.full["mechanics"]["steps"]);
}

// ---- the command line ---------------------------------------------------------------------------

pid_t spawn(const std::vector<std::string>& args, const std::string& log) {
  const pid_t pid = fork();
  if (pid == 0) {
    std::vector<char*> argv;
    std::string bin = TLSPH_BINARY;
    argv.push_back(bin.data());
    std::vector<std::string> copy = args;
    for (auto& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      dup2(fd, 1);
      dup2(fd, 2);
    }
    execv(bin.c_str(), argv.data());
    _exit(127);
  }
  return pid;
}

int waitExit(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

long historyRows(const std::string& path) {
  std::ifstream in(path);
  long n = -1;  // the header
  for (std::string line; std::getline(in, line);) ++n;
  return n;
}

// Polls `done` every 20 ms for at most `seconds`; false if the process ended meanwhile.
template <class F>
bool waitFor(pid_t pid, F done, double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    if (done()) return true;
    int status;
    if (waitpid(pid, &status, WNOHANG) == pid) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

// The step attribute of a checkpoint (-1 if there is none yet).
long checkpointStep(const std::string& path) {
  if (!fs::exists(path)) return -1;
  hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) return -1;
  std::int64_t step = -1;
  hid_t a = H5Aopen(f, "step", H5P_DEFAULT);
  if (a >= 0) {
    H5Aread(a, H5T_NATIVE_INT64, &step);
    H5Aclose(a);
  }
  H5Fclose(f);
  return static_cast<long>(step);
}

// All datasets of a checkpoint, by path, as raw bytes; the wall time and output counters
// (which legitimately differ: an interrupted run writes one more frame) are left out.
std::map<std::string, std::string> datasets(const std::string& path) {
  std::map<std::string, std::string> out;
  hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  EXPECT_GE(f, 0) << path;
  if (f < 0) return out;
  struct Ctx {
    std::map<std::string, std::string>* out;
  } ctx{&out};
  H5Ovisit2(
      f, H5_INDEX_NAME, H5_ITER_INC,
      [](hid_t obj, const char* name, const H5O_info_t* info, void* data) -> herr_t {
        if (info->type != H5O_TYPE_DATASET) return 0;
        const std::string n = name;
        if (n.rfind("modules/simulation", 0) == 0 || n.rfind("modules/output", 0) == 0) return 0;
        hid_t d = H5Dopen2(obj, name, H5P_DEFAULT);
        hid_t t = H5Dget_type(d);
        hid_t s = H5Dget_space(d);
        const auto count = static_cast<std::size_t>(H5Sget_simple_extent_npoints(s));
        std::string bytes(count * H5Tget_size(t), '\0');
        if (count > 0) H5Dread(d, t, H5S_ALL, H5S_ALL, H5P_DEFAULT, bytes.data());
        (*static_cast<Ctx*>(data)->out)[n] = bytes;
        H5Sclose(s);
        H5Tclose(t);
        H5Dclose(d);
        return 0;
      },
      &ctx, H5O_INFO_BASIC);
  H5Fclose(f);
  return out;
}

TEST(Restart, CommandLineInterruptAndRestartMatchesUninterruptedRun) {
  Scratch s;
  // Forward Euler thermal coupling, 4 x longer (about 1500 steps): long enough to be caught.
  const std::string casePath =
      writeCase(s, "block", blockCase("{type: forward-euler}", 4.0,
                                      "{frames_every_steps: 100, history_every_steps: 10}"));
  const std::string out = s.file("out"), ref = s.file("ref");
  const pid_t pid = spawn({"run", casePath, "-o", out, "-q"}, s.file("run.log"));
  ASSERT_GT(pid, 0);
  const std::string history = out + "/history.csv", checkpoint = out + "/checkpoint.h5";
  ASSERT_TRUE(waitFor(pid, [&] { return historyRows(history) >= 5; }, 30.0))
      << "the run ended or stalled before 5 history rows: " << slurp(s.file("run.log"));
  ASSERT_EQ(checkpointStep(checkpoint), 0);  // the initial state only: none every N steps

  // SIGUSR1: a checkpoint on demand, and the run goes on.
  kill(pid, SIGUSR1);
  ASSERT_TRUE(waitFor(pid, [&] { return checkpointStep(checkpoint) > 0; }, 10.0))
      << slurp(s.file("run.log"));
  const long rowsAtUsr1 = historyRows(history);
  ASSERT_TRUE(waitFor(pid, [&] { return historyRows(history) > rowsAtUsr1 + 2; }, 10.0))
      << "the run did not continue after SIGUSR1: " << slurp(s.file("run.log"));

  // SIGTERM: finish the step, checkpoint, summary "interrupted", exit code 5.
  kill(pid, SIGTERM);
  EXPECT_EQ(waitExit(pid), kExitInterrupted) << slurp(s.file("run.log"));
  const auto interrupted = nlohmann::json::parse(slurp(out + "/summary.json"));
  EXPECT_EQ(interrupted["status"], "interrupted");
  EXPECT_EQ(interrupted["signal"], SIGTERM);
  const long stoppedAt = interrupted["steps"];
  {
    Simulation probe(Input::loadFile(casePath));
    readCheckpoint(checkpoint, probe.scene());  // readable, and of this case
    EXPECT_EQ(probe.scene().step, stoppedAt);
  }

  // Restart in the checkpoint's folder; an uninterrupted reference run.
  const pid_t restarted = spawn({"run", casePath, "--restart", checkpoint, "-q"},
                                s.file("restart.log"));
  const pid_t reference = spawn({"run", casePath, "-o", ref, "-q"}, s.file("ref.log"));
  EXPECT_EQ(waitExit(restarted), kExitOk) << slurp(s.file("restart.log"));
  EXPECT_EQ(waitExit(reference), kExitOk) << slurp(s.file("ref.log"));

  const auto summary = nlohmann::json::parse(slurp(out + "/summary.json"));
  const auto refSummary = nlohmann::json::parse(slurp(ref + "/summary.json"));
  EXPECT_EQ(summary["status"], "completed");
  EXPECT_EQ(summary["restarted_from_step"], stoppedAt);
  EXPECT_EQ(summary["steps"], refSummary["steps"]);
  EXPECT_EQ(summary["mechanics"], refSummary["mechanics"]);
  EXPECT_GE(summary["wall_time_s"].get<double>(), summary["wall_time_since_restart_s"].get<double>());

  // The final checkpoints: every dataset bit for bit.
  const auto a = datasets(ref + "/checkpoint.h5"), b = datasets(checkpoint);
  ASSERT_GT(a.size(), 30u);
  EXPECT_EQ(a.size(), b.size());
  for (const auto& [name, bytes] : a) {
    auto it = b.find(name);
    ASSERT_NE(it, b.end()) << name;
    EXPECT_TRUE(it->second == bytes) << "dataset " << name << " differs";
  }
  // history.csv: the rows of the reference, plus at most the one written at the interruption.
  const long rows = historyRows(out + "/history.csv"), refRows = historyRows(ref + "/history.csv");
  EXPECT_GE(rows, refRows);
  EXPECT_LE(rows, refRows + 1);
}

}  // namespace
