#pragma once
// A physics module (mechanics, thermal, a user's own) acting on the scene's bodies. Modules are
// registered by name and built from their section of the case file's `modules:`. A module owns
// the fields it declares and its own integrator; it knows nothing of other modules: what flows
// between modules goes through fields and the coupling exchanges.
//
// Lifecycle: constructor (validated section, scene: declare fields) -> initialize(scene) (look
// up fields other modules declared, precompute) -> per step/window: stableStep, advance ->
// recordHistory at history outputs -> writeSummary at the end.
//
// Restart: saveState is called at every checkpoint; it adds everything the next step depends on
// beyond the fields (which the checkpoint saves anyway): integrator history, accumulators,
// counters. A restart constructs and initialises the modules from the case as usual, restores
// fields, tools, time and step from the checkpoint, then calls restoreState with what saveState
// wrote; the run must then continue exactly as the uninterrupted one (bit for bit, with the same
// build and thread count). restoreState throws InputError when an array is missing or mis-sized
// (StateReader does).
#include <iosfwd>
#include <limits>
#include <string>

#include <nlohmann/json.hpp>

#include "framework/history.hpp"
#include "framework/output/module_state.hpp"
#include "framework/registry.hpp"
#include "framework/scene.hpp"

namespace tlsph {

// How the coupling manager steps a module: `Stepped` modules advance every (mechanics) step,
// `Windowed` modules advance once per coupling window of one or more steps (the thermal module,
// whose integrator takes its own sub-steps inside the window).
enum class ModuleRole { Stepped, Windowed };

class Module {
 public:
  static constexpr const char* category = "module";
  virtual ~Module() = default;
  virtual std::string name() const = 0;
  virtual ModuleRole role() const { return ModuleRole::Stepped; }
  virtual void initialize(Scene& scene) {}
  // The largest stable step of this module's own integrator in the current state (s).
  virtual Real stableStep(const Scene& scene) const {
    return std::numeric_limits<Real>::infinity();
  }
  // What limits stableStep now, for a diagnosis (off the hot path): the body, particle and
  // quantities of the smallest step, or "" if the module has no step limit.
  virtual std::string describeStableStep(const Scene& scene) const { return ""; }
  // Advances this module's state from t to t + dt.
  virtual void advance(Scene& scene, Real t, Real dt) = 0;
  // Checks the state after a step; throws InstabilityError naming step, particle and quantity.
  // stableStep and checkState may use what advance computed on its way (the mechanics module
  // does): a field a module declares as its own state is written by that module only, unless
  // its header says otherwise (the mechanics module's material_temperature and
  // thermal_strain_rate are inputs the coupling layer writes).
  virtual void checkState(const Scene& scene) const {}
  virtual void recordHistory(const Scene& scene, HistoryRow& row) const {}
  virtual void writeSummary(nlohmann::json& summary) const {}
  // Lines of the plan (`tlsph check`, the start of a run) about what this module built beyond
  // its name, each "  ...\n" (the mechanics module: its contact between bodies); none by default.
  virtual void printPlan(std::ostream& os) const {}
  // Restart state, saved under /modules/<name()> of checkpoint.h5 (module_state.hpp).
  virtual void saveState(ModuleArrays& state) const {}
  virtual void restoreState(const ModuleArrays& state) {}
};

using ModuleRegistry = Registry<Module, Scene&>;

}  // namespace tlsph
