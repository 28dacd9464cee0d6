#pragma once
// Test support: runs a Simulation into a scratch folder under the system's temp directory,
// without progress lines, replacing what an earlier run of the same test left there.
#include <filesystem>
#include <string>

#include "framework/simulation.hpp"
#include "scratch_path.hpp"

namespace tlsph::testing {

inline nlohmann::json runQuietly(Simulation& sim, const std::string& name) {
  RunOptions o;
  o.outDir = scratchPath("test_" + name).string();
  o.overwrite = true;
  o.showProgress = false;
  return sim.run(o);
}

}  // namespace tlsph::testing
