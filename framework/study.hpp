#pragma once
// Error against run time: `tlsph study STUDY.yaml` runs one case over a list of settings (each a
// set of --set overrides: resolution, smoothing length, integrator, tolerance, window), in
// families, and writes study.csv (family, setting, particles, steps, wall time, each metric)
// and, through tools/plot_study.py, a log-log plot of error against wall time with one line per
// family and the published points where they apply.
#include <string>

#include "framework/input.hpp"

namespace tlsph {

Schema studySchema();
// Runs the study; returns the path of study.csv. `only` restricts it to one family.
std::string runStudy(const std::string& studyFile, const std::string& only = "");

}  // namespace tlsph
