#pragma once
// The last two evaluations of one right-hand side part g(y), keyed by the bits of y.
//
// Why: ARKStep's Newton solver evaluates the implicit part at each stage's predictor before
// it solves, and its default (trivial) predictor is the step's starting state y_n for every
// stage. One step of the order-3 table (an explicit first stage and three implicit ones) so
// asks for g(y_n) four times and for its three solved stages once each: 3 of its 7 requests
// repeat a state. Measured on cases/stability/copper_slab.yaml (order 3, rtol 1e-2): 73
// requests, 30 answered here. ARKStep offers no way to reuse them: ARKStepSetDeduceImplicitRhs
// replaces g(z_i) by (z_i - a_i) / gamma, which carries the Krylov residual and breaks the
// operator's conservation to round-off; a memo answers with the evaluation itself.
//
// Two entries, least recently used replaced: y_n stays while the stages alternate with it.
// Valid only while g depends on y alone (ThermalRhs::autonomous) and does not change: the
// owner clears it whenever the problem may have changed (every window). reset() allocates;
// lookup() and store() do not.
#include <algorithm>
#include <cstring>
#include <vector>

#include "framework/types.hpp"

namespace tlsph {

class RhsMemo {
 public:
  void reset(std::size_t n) {
    for (Entry& e : entries_) {
      e.y.assign(n, 0.0);
      e.g.assign(n, 0.0);
      e.valid = false;
    }
    newest_ = 0;
  }
  void clear() {
    for (Entry& e : entries_) e.valid = false;
  }
  // True, with g(y) copied to g, when y is bit for bit a stored state.
  bool lookup(const Real* y, Real* g) {
    for (int k = 0; k < 2; ++k) {
      Entry& e = entries_[k];
      if (!e.valid || std::memcmp(e.y.data(), y, e.y.size() * sizeof(Real)) != 0) continue;
      std::copy(e.g.begin(), e.g.end(), g);
      newest_ = k;
      return true;
    }
    return false;
  }
  void store(const Real* y, const Real* g) {
    newest_ = 1 - newest_;  // replaces the least recently used entry
    Entry& e = entries_[newest_];
    std::copy(y, y + e.y.size(), e.y.begin());
    std::copy(g, g + e.g.size(), e.g.begin());
    e.valid = true;
  }

 private:
  struct Entry {
    std::vector<Real> y, g;
    bool valid = false;
  };
  Entry entries_[2];
  int newest_ = 0;
};

}  // namespace tlsph
