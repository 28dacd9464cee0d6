#pragma once
// Which particles' data a pair loop should prefetch, and when: a static schedule built once
// from the neighbour graph (the graph is static, so is the loop's access sequence).
//
// Why. A pair loop over rows i = 0, 1, ... reads the data of every neighbour j of row i
// (indirect loads, which the hardware prefetchers cannot predict). On a body that fits in the
// core's cache those loads hit; on a large one (10^5-10^6 particles) a neighbour's data is
// often gone since the last row that read it (in Morton order the rows that share a neighbour
// can lie far apart), and the loop waits for memory: bench_pair_loops' per-pair cost was
// 1.8x higher at 865k particles than at 8.6k. Prefetching every neighbour a fixed distance
// ahead removes most of that wait but costs one more load and prefetch per pair, which made
// the cache-resident 8.6k body 8-15 % slower. The schedule prefetches only what is likely to
// miss: particle j is listed when the loop will read it at row i and no row of the last
// `window` rows read it; it is listed at row max(i - lead, 0), so that the loop, at that row,
// asks for it `lead` rows before it is used. On a body of at most `window` rows each particle
// is listed exactly once (its first read): about one entry per row, for which the force pass
// issues a prefetch per array it reads.
//
// The schedule follows one serial sweep of the rows. Where a loop splits its rows over
// threads in contiguous blocks, the first `lead` rows of a block have their entries issued by
// the previous thread, and its first `window` rows miss the particles the previous block read
// last: about (lead + window) / rows of the entries, 1 % at 865k particles on two threads.
// The window was tuned on the loops alone (bench_pair_loops); in a run the deformation
// gradient shares the cache with the stress update it is interleaved with.
//
// The schedule is a hint only: the results never depend on it.
#include <cstddef>
#include <vector>

#include "framework/neighbour_graph.hpp"

namespace tlsph {

struct PrefetchSchedule {
  std::vector<Offset> offsets;   // size rows + 1; row i prefetches particles[offsets[i] .. [i+1])
  std::vector<Index> particles;  // the particles to prefetch

  // The loops walk begin(i) .. end(i) themselves. A helper taking the prefetches as a lambda
  // (forEachIn(i, f)) was tried: GCC 12 then emitted no prefetch instruction at all in the
  // deformation-gradient loop (objdump of bench_pair_loops: 0 against 12), and its 865k case
  // went back to the speed without a schedule (87-118 against 66-75 ms).
  Offset begin(Index i) const { return offsets[i]; }
  Offset end(Index i) const { return offsets[i + 1]; }

  // The defaults: a window of 4096 rows (about the number of particles whose data of a pair
  // loop fits in a 1 MB L2 cache, at 200-250 bytes each) and a lead of 4 rows (a row takes
  // 50-120 ns; a miss to memory about 100-300 ns). Measured in bench/README.md (fifteenth pass).
  static constexpr Index kDefaultWindow = 4096;
  static constexpr Index kDefaultLead = 4;

  // The schedule of a loop that, at row i, reads the data of i itself and of the neighbours
  // neighbours[rowFirst[i] .. end(i)) (rowFirst nullptr: the whole row, graph.begin(i)).
  // window, lead >= 0 (std::invalid_argument otherwise).
  static PrefetchSchedule build(const NeighbourGraph& graph, const Offset* rowFirst,
                                Index window = kDefaultWindow, Index lead = kDefaultLead);
};

// Asks for the cache lines of object o (a hint: it never faults and changes no result), for
// reading or, with forWrite, for writing. The first and the last byte cover every line of an
// object that spans at most two, which the static_assert checks from its size and alignment.
template <class T>
inline void prefetchObject(const T& o, bool forWrite = false) {
  static_assert(sizeof(T) + 64 - alignof(T) <= 128, "the object can span more than two lines");
  const char* first = reinterpret_cast<const char*>(&o);
  const char* last = first + sizeof(T) - 1;
  if (forWrite) {
    __builtin_prefetch(first, 1, 3);
    __builtin_prefetch(last, 1, 3);
  } else {
    __builtin_prefetch(first, 0, 3);
    __builtin_prefetch(last, 0, 3);
  }
}

}  // namespace tlsph
