#pragma once
// A measurement made at the end of a run and written into summary.json `metrics` (for instance
// the Taylor impact's final dimensions and their error against the experiment). Registered by
// name; listed in the case file's `metrics:` section. A metric that compares histories (curves
// against a reference) adds its probe columns to every history.csv row and reads the file back
// at the end, so that a restarted run's metric covers the whole run.
#include <string>

#include <nlohmann/json.hpp>

#include "framework/history.hpp"
#include "framework/registry.hpp"
#include "framework/scene.hpp"

namespace tlsph {

// What a metric knows of the run at its end.
struct RunInfo {
  Real wallTime = 0.0;          // the run's wall time so far (s)
  std::string outputDirectory;  // where history.csv is and where a metric may write its files
};

class Metric {
 public:
  static constexpr const char* category = "metric";
  virtual ~Metric() = default;
  // Probe columns added to every history.csv row, after the modules' columns (may be none).
  virtual void recordHistory(const Scene& scene, HistoryRow& row) const {}
  // Adds this metric's entries to `metrics`.
  virtual void evaluate(const Scene& scene, const RunInfo& run, nlohmann::json& metrics) const = 0;
  // A short table for the terminal at the end of the run (may be empty).
  virtual std::string report(const nlohmann::json& metrics) const { return ""; }
};

using MetricRegistry = Registry<Metric, const Scene&>;

}  // namespace tlsph
