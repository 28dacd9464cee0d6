#include "framework/prefetch_schedule.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

namespace tlsph {

PrefetchSchedule PrefetchSchedule::build(const NeighbourGraph& graph, const Offset* rowFirst,
                                         Index window, Index lead) {
  if (window < 0 || lead < 0)
    throw std::invalid_argument("PrefetchSchedule: window and lead must be >= 0, got " +
                                std::to_string(window) + " and " + std::to_string(lead));
  const Index n = static_cast<Index>(graph.numParticles());
  PrefetchSchedule s;
  s.offsets.assign(static_cast<std::size_t>(n) + 1, 0);
  s.particles.reserve(n);  // a body inside the window lists each particle once
  // lastRead[j]: the last row that read j so far; before its first read, a row further back
  // than any window (in Offset, so that i - window cannot overflow).
  constexpr Offset kNever = std::numeric_limits<Offset>::min() / 2;
  std::vector<Offset> lastRead(n, kNever);
  // Rows are visited in order and each one's entries go to row max(i - lead, 0), which does
  // not decrease with i, so the entries come out sorted by their row: one pass, counted
  // per row in offsets[row + 1] and summed at the end.
  auto read = [&](Index i, Index j) {
    if (lastRead[j] < static_cast<Offset>(i) - window) {
      s.particles.push_back(j);
      ++s.offsets[static_cast<std::size_t>(std::max<Index>(i - lead, 0)) + 1];
    }
    lastRead[j] = i;
  };
  for (Index i = 0; i < n; ++i) {
    read(i, i);
    for (Offset k = rowFirst ? rowFirst[i] : graph.begin(i); k < graph.end(i); ++k)
      read(i, graph.neighbours[k]);
  }
  for (Index i = 0; i < n; ++i) s.offsets[i + 1] += s.offsets[i];
  s.particles.shrink_to_fit();
  return s;
}

}  // namespace tlsph
