#pragma once
// A configured run: builds the scene, the modules, the coupling manager and the outputs from a
// validated case, then steps the time loop. Construction validates everything and creates no
// file; `run` creates the output folder.
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "framework/input.hpp"
#include "framework/metric.hpp"
#include "framework/module.hpp"
#include "framework/scene.hpp"

namespace tlsph {

class CouplingManager;
class OutputManager;

struct RunOptions {
  std::string outDir = "out";
  bool overwrite = false;       // replace an existing output folder (only one tlsph wrote)
  std::string caseFile;         // the case being run: an output folder holding it is refused
  bool showProgress = true;     // progress lines (only on a terminal)
  // Continue the run from this checkpoint.h5 (written by a run of the same case) instead of
  // starting at t = start: fields, tools, time, step and every module's state are restored, and
  // the outputs in `outDir` (the checkpoint's folder) are continued, not replaced.
  std::string restartFrom;
};

class Simulation {
 public:
  // `root` is the raw case (Input::loadFile). Throws InputError or SetupError.
  explicit Simulation(const Input& root);
  ~Simulation();

  // What `tlsph check` prints: bodies, particle counts, modules, exchanges, estimated step and
  // cost. Runs nothing.
  void printPlan(std::ostream& os) const;
  // Runs to the end time. Returns the summary that was written to <out>/summary.json. Throws
  // InstabilityError after writing summary.json with status "unstable".
  // Signals while running: SIGINT/SIGTERM finish the step, write checkpoint.h5 and summary.json
  // (status "interrupted") and throw InterruptedError; SIGUSR1 writes checkpoint.h5 after the
  // current step and continues.
  // Restart (options.restartFrom): continues bit for bit where the checkpoint's run was (same
  // build and thread count; the ARKODE integrators only with reset_every_window, see
  // arkode_integrators.cpp); summary.json then covers the whole run, with restarted_from_step.
  nlohmann::json run(const RunOptions& options);
  // One step of run()'s loop without the outputs: the coupling advances the scene by dt (the
  // last step of the run when `last`), the clock moves, the modules check their state (throws
  // InstabilityError). The step proposed for it is coupling().proposeStep(scene()).
  void step(Real dt, bool last);
  // The run has reached time.end (to 1e-12 of its duration) or time.max_steps.
  bool finished() const;
  bool reachedEnd() const;  // time.end, to 1e-12 of the run

  Scene& scene() { return scene_; }
  const std::vector<std::unique_ptr<Module>>& modules() const { return modules_; }
  Module* module(const std::string& name) const;
  CouplingManager& coupling() { return *coupling_; }

 private:
  void buildMaterialsAndBodies(const Input& root);
  // The plan's line about the outputs: frames, history rows and checkpoints of about `steps`
  // steps over `duration` seconds.
  void printOutputPlan(std::ostream& os, double steps, double duration) const;
  nlohmann::json baseSummary() const;

  Input case_;
  std::string caseName_;
  Scene scene_;
  std::vector<std::unique_ptr<Module>> modules_;
  std::unique_ptr<CouplingManager> coupling_;
  std::vector<std::unique_ptr<Metric>> metrics_;
  Input output_;
  Real startTime_, endTime_;
  double setupSeconds_ = 0.0;  // wall time of the constructor: bodies, graphs, modules (s)
  long maxSteps_;
  Real progressInterval_;
};

}  // namespace tlsph
