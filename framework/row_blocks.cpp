#include "framework/row_blocks.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace tlsph {

RowBlocks RowBlocks::build(const NeighbourGraph& graph, const UndirectedPairs& pairs, int team,
                           long long perRow) {
  if (team < 1) throw std::invalid_argument("RowBlocks: a team of " + std::to_string(team));
  const Index n = static_cast<Index>(pairs.first.size());
  auto work = [&](Index r) { return perRow + (graph.end(r) - pairs.first[r]); };
  long long total = 0;
  for (Index r = 0; r < n; ++r) total += work(r);
  RowBlocks b;
  b.begin_.resize(team + 1);
  b.begin_[0] = 0;
  long long done = 0;
  Index row = 0;
  for (int o = 1; o < team; ++o) {
    const long long target = total * o / team;
    while (row < n && 2 * done + work(row) <= 2 * target) done += work(row++);
    b.begin_[o] = row;
  }
  b.begin_[team] = n;

  b.spillTargets_.resize(team);
  b.spillSlots_.resize(team);
  for (int o = 0; o < team; ++o) {
    const Index last = b.end(o);
    std::vector<Index>& target = b.spillTargets_[o];
    std::vector<Index>& slot = b.spillSlots_[o];
    for (Index i = b.begin(o); i < last; ++i)
      for (Offset k = tailBegin(graph.neighbours.data(), pairs.first[i], graph.end(i), last);
           k < graph.end(i); ++k)
        slot.push_back(graph.neighbours[k]);  // the particle for now, its slot below
    target = slot;
    std::sort(target.begin(), target.end());
    target.erase(std::unique(target.begin(), target.end()), target.end());
    for (Index& s : slot)
      s = static_cast<Index>(std::lower_bound(target.begin(), target.end(), s) - target.begin());
  }
  return b;
}

std::pair<std::size_t, std::size_t> RowBlocks::spillInto(int o, int t) const {
  const std::vector<Index>& target = spillTargets_[o];
  const auto first = std::lower_bound(target.begin(), target.end(), begin(t));
  const auto last = std::lower_bound(first, target.end(), end(t));
  return {static_cast<std::size_t>(first - target.begin()),
          static_cast<std::size_t>(last - target.begin())};
}

}  // namespace tlsph
