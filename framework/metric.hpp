#pragma once
// A measurement made at the end of a run and written into summary.json `metrics` (for instance
// the Taylor impact's final dimensions and their error against the experiment). Registered by
// name; listed in the case file's `metrics:` section.
#include <nlohmann/json.hpp>

#include "framework/registry.hpp"
#include "framework/scene.hpp"

namespace tlsph {

class Metric {
 public:
  static constexpr const char* category = "metric";
  virtual ~Metric() = default;
  // Adds this metric's entries to `metrics`; `wallTime` is the run's wall time so far (s).
  virtual void evaluate(const Scene& scene, Real wallTime, nlohmann::json& metrics) const = 0;
  // A short table for the terminal at the end of the run (may be empty).
  virtual std::string report(const nlohmann::json& metrics) const { return ""; }
};

using MetricRegistry = Registry<Metric, const Scene&>;

}  // namespace tlsph
