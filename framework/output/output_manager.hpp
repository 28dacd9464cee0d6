#pragma once
// Writes a run's outputs under <out>/:
//   frames/<body>_<frame>.vtu + frames/series.pvd   every N steps or every T seconds (ParaView)
//   history.csv                                    scalar histories, one row per history output
//   checkpoint.h5                                  full state (HDF5), every N steps and at the end
//   summary.json                                   at the end: case, modules, particles, steps,
//                                                  wall_time_s, metrics, ...
// Every file is written to a temporary name and renamed, so a crash never leaves a truncated
// file: what is there is always the last complete version (history.csv is appended one whole
// line at a time, see HistoryWriter).
//
// Use from the simulation loop:
//   OutputManager out(caseInput.section("output"), outDir);
//   out.afterStep(scene, modules, /*force=*/true);    // initial state, step 0
//   loop { ...advance...; ++scene.step; out.afterStep(scene, modules); }
//   out.afterStep(scene, modules, /*force=*/true);    // final state (not written twice)
//   out.writeSummary(summary);
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "framework/history.hpp"
#include "framework/input.hpp"
#include "framework/output/checkpoint.hpp"
#include "framework/scene.hpp"

namespace tlsph {

class Module;

class OutputManager {
 public:
  // `section` is the raw `output:` section of the case (validated here with schema()); an
  // absent section (default Input) gives the defaults. Creates `outDir` (InputError if it
  // cannot); frames/ is created at the first frame.
  OutputManager(const Input& section, std::string outDir);
  ~OutputManager();
  static Schema schema();

  // Called after every step; writes what is due. `force` writes frame, history and checkpoint.
  // Each kind is written at most once per step, so a forced call at a step that was already
  // written does nothing more.
  void afterStep(const Scene& scene, const std::vector<std::unique_ptr<Module>>& modules,
                 bool force = false);
  // Each output on its own, now (afterStep calls these).
  void writeFrame(const Scene& scene);
  void writeHistory(const Scene& scene, const std::vector<std::unique_ptr<Module>>& modules);
  void writeCheckpoint(const Scene& scene);
  void writeSummary(const nlohmann::json& summary);

  // Registers extra state a module saves in every checkpoint under /modules/<module>/<name>
  // (read back by readCheckpoint). `provider` is called at each checkpoint.
  void addModuleState(std::string module, std::function<ModuleArrays()> provider);
  // Each tool's force, displacement and work columns of a history row (after the modules').
  static void recordTools(const Scene& scene, HistoryRow& row);
  // Registers extra history.csv columns (e.g. a metric's probes), filled after the modules'.
  void addHistoryColumns(std::function<void(const Scene&, HistoryRow&)> provider);

  // Restart: the output counters (frame index, next frame time, last output steps), saved by
  // every checkpoint as the module state "output". resume() continues the outputs of the run
  // that wrote the checkpoint at scene.step: history.csv loses its rows after that step,
  // series.pvd (and frames/) its frames after it; later outputs append. Temporaries a killed
  // process left (<file>.tmp-<pid>, atomic_file.hpp) are removed.
  void saveState(ModuleArrays& state) const;
  // The history columns registered so far must be those of the run's history.csv
  // (HistoryWriter::resume): register them (addHistoryColumns) before resuming.
  void resume(const ModuleArrays& state, const Scene& scene,
              const std::vector<std::unique_ptr<Module>>& modules);

  const std::string& directory() const { return dir_; }
  std::string checkpointPath() const;
  bool writesCheckpoints() const;  // output.checkpoint
  long framesWritten() const;

 private:
  // One history row: the modules' columns, the tools', then the registered providers'.
  HistoryRow historyRow(const Scene& scene,
                        const std::vector<std::unique_ptr<Module>>& modules) const;
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string dir_;
};

}  // namespace tlsph
