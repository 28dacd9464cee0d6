#pragma once
// How long each thread of a parallel phase worked before it reached the phase's closing
// barrier: the load balance that LAMMPS reports as min / avg / max per section. A static
// partition of equal work still waits at the barrier when the cores run at different speeds,
// as the two vCPUs of a shared VM do (bench/README.md, fourteenth pass: one thread 15-30 %
// slower over a whole run, and which one changes from run to run). summary.json gets it as
// `timing.thread_busy`, one entry per phase: each thread's busy seconds and the imbalance
// max / mean - 1 (LAMMPS's convention): balanced, the phase would take 1 / (1 + imbalance) of
// its time.
//
// Slots are sized at construction (for omp_get_max_threads() threads unless told) and padded
// to a cache line each, so the time loop neither allocates nor shares lines between threads.
#include <omp.h>

#include <vector>

#include <nlohmann/json.hpp>

#include "framework/section_timer.hpp"

namespace tlsph {

class ThreadBusy {
 public:
  explicit ThreadBusy(int threads = omp_get_max_threads());

  // Inside a parallel region: adds the time from construction to destruction to the calling
  // thread's slot. Close it before the barrier the phase ends with (a worksharing loop with
  // `nowait`, then the barrier).
  class Scope {
   public:
    explicit Scope(ThreadBusy& busy);
    ~Scope();
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

   private:
    ThreadBusy& busy_;
    int thread_;
    SectionTimer::Clock::time_point start_;
  };

  // The threads that recorded any time: their seconds, thread 0 first.
  std::vector<double> seconds() const;
  // {"busy_s": [thread 0, ...], "imbalance": max / mean - 1}; imbalance 0 with fewer than two
  // busy threads.
  nlohmann::json summary() const;

 private:
  struct alignas(64) Slot {
    double seconds = 0.0;
  };
  std::vector<Slot> slots_;
};

}  // namespace tlsph
