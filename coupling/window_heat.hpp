#pragma once
// The heat an exchange accumulates per particle over the mechanics steps of a coupling window
// (J per m^3 of reference volume) and hands to the thermal module's heat_source (W/m^3) before
// the thermal window; shared by the exchanges that feed heat_source (plastic heating, friction
// heating). heat_source is consumed by each thermal window, so several exchanges add to it.
// Adiabatic scenes (no thermal module) register no body: flush, save and restore do nothing.
#include <string>
#include <vector>

#include "framework/body.hpp"
#include "framework/output/module_state.hpp"

namespace tlsph {

class WindowHeat {
 public:
  // Accumulates for `body` into `source` (its heat_source field); bodies are indexed in the
  // order they are added.
  void addBody(const Body& body, std::vector<Real>& source) {
    bodies_.push_back(Entry{body.name(), &source, std::vector<Real>(body.size(), 0.0)});
  }
  std::vector<Real>& heat(std::size_t body) { return bodies_[body].heat; }

  // heat_source += heat / window; the accumulators start again from zero.
  void flush(Real window) {
    for (Entry& e : bodies_)
      for (std::size_t i = 0; i < e.heat.size(); ++i) {
        (*e.source)[i] += e.heat[i] / window;
        e.heat[i] = 0.0;
      }
  }

  // A checkpoint may fall inside a window: the accumulators are part of the restart state.
  void save(StateWriter& w) const {
    for (const Entry& e : bodies_) w.put("heat." + e.body, e.heat);
  }
  void restore(const StateReader& r) {
    for (Entry& e : bodies_) r.get("heat." + e.body, e.heat);
  }

 private:
  struct Entry {
    std::string body;
    std::vector<Real>* source;
    std::vector<Real> heat;
  };
  std::vector<Entry> bodies_;
};

}  // namespace tlsph
