#pragma once
// The coupling manager owns the order of one coupling window. This is the one place where it is
// stated:
//
//   window of k steps (k = coupling.thermal_every_steps, or chosen from the stable steps):
//     repeat k times:
//       0. rigid tools move to t + dt (prescribed motion)
//       1. stepped modules (mechanics) advance over dt with the current material temperature
//       2. exchanges.afterStep(dt)      e.g. plastic heating accumulates the heat of the step
//                                        (adiabatic scenes: heats the material locally, no ODE)
//     3. exchanges.beforeWindow(t0, W)  e.g. heat source = accumulated heat / W
//     4. windowed modules (thermal) advance over [t0, t0 + W], W = k dt
//     5. exchanges.afterWindow(W)       new temperature -> flow stress, thermal strain rate
//
// A scene with no stepped module (pure conduction) advances windows of coupling.window seconds.
// Exchanges whose producer or consumer field is missing are left out, and the plan says so.
#include <iosfwd>
#include <memory>
#include <vector>

#include <nlohmann/json.hpp>

#include "coupling/exchange.hpp"
#include "framework/input.hpp"
#include "framework/module.hpp"
#include "framework/section_timer.hpp"

namespace tlsph {

class CouplingManager {
 public:
  static Schema schema();
  // `section` is the raw `coupling:` section. Exchanges are created here; initialize() checks
  // their fields after the modules are initialised.
  CouplingManager(const Input& section, Scene& scene,
                  const std::vector<std::unique_ptr<Module>>& modules);
  ~CouplingManager();

  void initialize(Scene& scene);
  // The step of the next window's stepped modules (s), or the whole window when none.
  Real proposeStep(const Scene& scene) const;
  // The same step, not timed: for set-up and the plan, outside the time loop whose sections
  // the timer adds up.
  Real stepEstimate(const Scene& scene) const;
  // Advances one step of the stepped modules; when the window is complete (or `last`), the
  // windowed modules too. Returns the time actually advanced.
  void advance(Scene& scene, Real dt, bool last);
  void checkState(const Scene& scene) const;

  void printPlan(std::ostream& os) const;
  void recordHistory(const Scene& scene, HistoryRow& row) const;
  void writeSummary(nlohmann::json& summary) const;
  // Restart state: the position in the current window (a checkpoint may fall inside one), the
  // window count and every exchange's own state (as exchange_<i>.<name>, in data-flow order).
  void saveState(ModuleArrays& state) const;
  void restoreState(const ModuleArrays& state);
  std::vector<std::string> exchangeNames() const;
  const std::vector<std::unique_ptr<Exchange>>& exchanges() const { return exchanges_; }
  // Wall time per section of the loop: "stable step", each module and exchange by its name,
  // "state checks" (sections registered by initialize()); the simulation adds its own (output).
  SectionTimer& timer() { return timer_; }

 private:
  std::vector<Module*> stepped_, windowed_;
  std::vector<std::unique_ptr<Exchange>> exchanges_;
  std::vector<std::string> leftOut_;  // "name: reason"
  long stepsPerWindow_ = 1;           // 0 = automatic
  bool automaticWindow_ = false;
  Real fixedWindow_ = 0.0;            // for scenes without stepped modules
  long stepInWindow_ = 0;
  Real windowStart_ = 0.0;
  Real windowLength_ = 0.0;
  long windows_ = 0;
  mutable SectionTimer timer_;  // mutable: proposeStep and checkState are const, and timed
  int stableStepSlot_ = 0, checkSlot_ = 0;
  std::vector<int> steppedSlots_, windowedSlots_, exchangeSlots_;  // parallel to the lists
};

}  // namespace tlsph
