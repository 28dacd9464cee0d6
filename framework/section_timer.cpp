#include "framework/section_timer.hpp"

#include <algorithm>
#include <cstdio>
#include <utility>

namespace tlsph {

int SectionTimer::section(const std::string& name) {
  for (std::size_t i = 0; i < names_.size(); ++i)
    if (names_[i] == name) return static_cast<int>(i);
  names_.push_back(name);
  seconds_.push_back(0.0);
  return static_cast<int>(names_.size()) - 1;
}

nlohmann::json SectionTimer::summary(double loopSeconds) const {
  nlohmann::json t;
  t["time_loop_s"] = loopSeconds;
  nlohmann::json& s = t["sections"];
  s = nlohmann::json::object();
  double covered = 0.0;
  for (std::size_t i = 0; i < names_.size(); ++i) {
    covered += seconds_[i];
    s[names_[i]] = {{"seconds", seconds_[i]},
                    {"share", loopSeconds > 0.0 ? seconds_[i] / loopSeconds : 0.0}};
  }
  t["other_s"] = loopSeconds - covered;
  t["other_share"] = loopSeconds > 0.0 ? (loopSeconds - covered) / loopSeconds : 0.0;
  return t;
}

std::string SectionTimer::table(const nlohmann::json& timing) {
  std::vector<std::pair<std::string, double>> rows;
  for (const auto& [name, v] : timing.at("sections").items())
    rows.emplace_back(name, v.at("seconds").get<double>());
  std::stable_sort(rows.begin(), rows.end(),
                   [](const auto& a, const auto& b) { return a.second > b.second; });
  rows.emplace_back("other", timing.at("other_s").get<double>());
  const double loop = timing.at("time_loop_s").get<double>();
  std::string out = "time loop breakdown (wall clock):\n";
  char line[160];
  std::snprintf(line, sizeof line, "  %-30s %10s %8s\n", "section", "time (s)", "share");
  out += line;
  for (const auto& [name, s] : rows) {
    std::snprintf(line, sizeof line, "  %-30s %10.4f %7.1f %%\n", name.c_str(), s,
                  loop > 0.0 ? 100.0 * s / loop : 0.0);
    out += line;
  }
  std::snprintf(line, sizeof line, "  %-30s %10.4f %7.1f %%\n", "time loop", loop, 100.0);
  out += line;
  // The parallel phases' per-thread busy time (framework/thread_busy.hpp), where a module
  // reports it and more than one thread ran.
  if (timing.contains("thread_busy"))
    for (const auto& [name, b] : timing["thread_busy"].items()) {
      const auto busy = b.at("busy_s").get<std::vector<double>>();
      if (busy.size() < 2) continue;
      std::string seconds;
      for (double x : busy) {
        std::snprintf(line, sizeof line, " %.3f", x);
        seconds += line;
      }
      std::snprintf(line, sizeof line, "  %s: threads busy%s s, imbalance %.1f %%\n",
                    name.c_str(), seconds.c_str(), 100.0 * b.at("imbalance").get<double>());
      out += line;
    }
  if (timing.contains("particle_steps_per_s")) {
    std::snprintf(line, sizeof line, "  %.2e particle-steps/s\n",
                  timing["particle_steps_per_s"].get<double>());
    out += line;
  }
  return out;
}

}  // namespace tlsph
