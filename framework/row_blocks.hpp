#pragma once
// The rows of an undirected pair loop (framework/undirected_pairs.hpp) split over a team of
// threads, for loops that apply each pair to both of its particles (f_i += f, f_j -= f) and
// accumulate into one shared array without races.
//
// Block t holds the contiguous rows [begin(t), end(t)), of about equal work. A pair (i, j) is
// stored in the row of i < j, so block t's pairs write particles of block t or of later
// blocks. Writes into its own rows go straight to the shared array: no other thread touches
// those slots. The others, the tail of a row because a row is sorted (tailBegin), go to the
// block's spill: one slot per particle reached past the block (spillTargets, ascending), the
// c-th such pair in row order writing slot spillSlots(t)[c]. After the pair loop and a
// barrier, thread t adds the slots of the earlier blocks' spills that fall in its rows
// (spillInto), in block order: the sum does not depend on scheduling.
//
// Why. Per-thread arrays over the particles a thread's pairs reach had to be zeroed and summed
// every step, and in Morton order the first block reaches most of the body: on the Taylor rod
// of 864864 particles on two threads, rows 0 .. 428255 reach particle 702624, so the force
// pass streamed 1.3 arrays of the body instead of one. That block's spill holds 17605
// particles (201388 pairs). Measured: the force pass 4-7 % faster there, 60 bytes per
// particle less memory, no change at 8600 (bench/README.md, seventeenth pass).
#include <utility>
#include <vector>

#include "framework/neighbour_graph.hpp"
#include "framework/undirected_pairs.hpp"

namespace tlsph {

class RowBlocks {
 public:
  RowBlocks() = default;

  // Splits the rows of `pairs` over `team` >= 1 threads, a row costing perRow plus its pairs.
  // A row goes to the block where most of its work falls.
  static RowBlocks build(const NeighbourGraph& graph, const UndirectedPairs& pairs, int team,
                         long long perRow);

  int team() const { return static_cast<int>(spillTargets_.size()); }
  Index begin(int t) const { return begin_[t]; }
  Index end(int t) const { return begin_[t + 1]; }

  // Where the pairs of row neighbours[k0 .. k1) that reach past the block (at or after `end`)
  // begin: the row is sorted, so they are its tail. Usually none, which one load tells.
  static Offset tailBegin(const Index* neighbours, Offset k0, Offset k1, Index end) {
    Offset k = k1;
    while (k > k0 && neighbours[k - 1] >= end) --k;
    return k;
  }

  // Row i of block t, its pairs neighbours[k0 .. k1): own(k) for each pair within the block,
  // then past(k, c) for each in its tail, c its spill slot. `spilled` counts the block's tail
  // pairs so far: 0 before the block's first row. Rows in order walk the slots in the order
  // build() numbered them.
  template <class Own, class Past>
  void forEachPairOfRow(int t, const Index* neighbours, Offset k0, Offset k1, Offset& spilled,
                        Own&& own, Past&& past) const {
    const Offset kc = tailBegin(neighbours, k0, k1, end(t));
    for (Offset k = k0; k < kc; ++k) own(k);
    for (Offset k = kc; k < k1; ++k) past(k, spillSlots_[t][spilled++]);
  }

  const std::vector<Index>& spillTargets(int t) const { return spillTargets_[t]; }
  const std::vector<Index>& spillSlots(int t) const { return spillSlots_[t]; }

  // The slots [first, last) of block o's spill whose particles are in block t's rows (o < t).
  std::pair<std::size_t, std::size_t> spillInto(int o, int t) const;

  // Calls f(o, c, j) for every slot c of an earlier block o's spill that falls in block t's
  // rows (particle j), blocks in order and slots ascending: the one order of the spills' sum.
  template <class F>
  void forEachSpillInto(int t, F&& f) const {
    for (int o = 0; o < t; ++o) {
      const auto [first, last] = spillInto(o, t);
      for (std::size_t c = first; c < last; ++c) f(o, c, spillTargets_[o][c]);
    }
  }

 private:
  std::vector<Index> begin_;  // size team + 1
  std::vector<std::vector<Index>> spillTargets_, spillSlots_;
};

}  // namespace tlsph
