#pragma once
// Writes a run's outputs under <out>/:
//   frames/<body>_<frame>.vtu + frames/series.pvd   every N steps or every T seconds (ParaView)
//   history.csv                                    scalar histories, one row per history output
//   checkpoint.h5                                  full state (HDF5), every N steps and at the end
//   summary.json                                   at the end: case, modules, particles, steps,
//                                                  wall_time_s, metrics, ...
// Every file is written to a temporary name and renamed, so a crash never leaves a truncated
// file: what is there is always the last complete version.
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "framework/history.hpp"
#include "framework/input.hpp"
#include "framework/scene.hpp"

namespace tlsph {

class Module;

class OutputManager {
 public:
  // `section` is the raw `output:` section of the case (validated here with schema()).
  OutputManager(const Input& section, std::string outDir);
  ~OutputManager();
  static Schema schema();

  // Called after every step; writes what is due. `force` writes frame, history and checkpoint.
  void afterStep(const Scene& scene, const std::vector<std::unique_ptr<Module>>& modules,
                 bool force = false);
  void writeCheckpoint(const Scene& scene);
  void writeSummary(const nlohmann::json& summary);
  const std::string& directory() const { return dir_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string dir_;
};

}  // namespace tlsph
