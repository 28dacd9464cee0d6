#pragma once
// One coupling exchange: a small object that moves one physical effect between modules through
// fields (plastic heating, thermal expansion, temperature-dependent yield, friction heating).
// Each exchange declares the fields it reads and writes; the coupling manager checks at set-up
// that they exist and leaves the exchange out of the scene when its producer or consumer is
// missing. The call order within a coupling window is the manager's (coupling_manager.hpp).
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "framework/history.hpp"
#include "framework/output/module_state.hpp"
#include "framework/registry.hpp"
#include "framework/scene.hpp"

namespace tlsph {

class Exchange {
 public:
  static constexpr const char* category = "exchange";
  virtual ~Exchange() = default;
  virtual std::string name() const = 0;
  // Fields this exchange reads and writes (on every body it acts on).
  virtual std::vector<std::string> reads() const = 0;
  virtual std::vector<std::string> writes() const = 0;
  // Looks up fields; called once after every module's initialize().
  virtual void initialize(Scene& scene) = 0;
  // After each step of the stepped modules (mechanics), over that step dt.
  virtual void afterStep(Scene& scene, Real dt) {}
  // Before the windowed modules (thermal) advance over [t, t + window].
  virtual void beforeWindow(Scene& scene, Real t, Real window) {}
  // After the windowed modules advanced over the window.
  virtual void afterWindow(Scene& scene, Real window) {}
  virtual void recordHistory(const Scene& scene, HistoryRow& row) const {}
  virtual void writeSummary(nlohmann::json& summary) const {}
  // Restart state (internal accumulators, previous values), saved by the coupling manager in
  // checkpoint.h5 under /modules/coupling/exchange_<i>.<name>; see Module::saveState. An
  // exchange without internal state (reading and writing fields only) keeps the defaults.
  virtual void saveState(ModuleArrays& state) const {}
  virtual void restoreState(const ModuleArrays& state) {}
};

using ExchangeRegistry = Registry<Exchange, Scene&>;

}  // namespace tlsph
