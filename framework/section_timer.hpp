#pragma once
// Wall-clock time per section of the time loop: where a run's time went, without a profiler
// (what LAMMPS prints after a run as its timing breakdown, and LS-DYNA as its timing summary).
// summary.json gets it as `timing` and `tlsph run` prints it as a table. A module may add its
// own phases there under its name (the mechanics module does).
//
// Sections are registered by name during set-up (that allocates); the time loop only adds to
// a slot, so timing allocates nothing per step. A clock read costs about 20 ns, against a
// step of milliseconds.
#include <chrono>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace tlsph {

class SectionTimer {
 public:
  using Clock = std::chrono::steady_clock;

  // The slot of section `name`, created on first use; the same name gives the same slot.
  int section(const std::string& name);
  void add(int slot, double seconds) { seconds_[slot] += seconds; }
  double seconds(int slot) const { return seconds_[slot]; }

  // Adds the time from construction to destruction to a slot.
  class Scope {
   public:
    Scope(SectionTimer& timer, int slot) : timer_(timer), slot_(slot), start_(Clock::now()) {}
    ~Scope() { timer_.add(slot_, std::chrono::duration<double>(Clock::now() - start_).count()); }
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

   private:
    SectionTimer& timer_;
    int slot_;
    Clock::time_point start_;
  };

  // {"time_loop_s": loop, "sections": {name: {"seconds", "share"}}, "other_s", "other_share"}:
  // each section's seconds and share of `loopSeconds`, the time loop's wall time; "other" is
  // what no section covers (the loop itself, tool motion, progress lines).
  nlohmann::json summary(double loopSeconds) const;
  // The same as a table, one line per section, largest first, then "other" and the total.
  static std::string table(const nlohmann::json& timing);

 private:
  std::vector<std::string> names_;
  std::vector<double> seconds_;
};

}  // namespace tlsph
