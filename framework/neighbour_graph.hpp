#pragma once
// The static neighbour graph, found once in the reference configuration and never rebuilt
// (total Lagrangian). Compressed sparse row: the neighbours of particle i are
// neighbours[offsets[i] .. offsets[i+1]), sorted ascending, i itself excluded. Every pair is
// stored in both directions so that per-particle loops need no atomics.
#include <vector>

#include "framework/types.hpp"

namespace tlsph {

struct NeighbourGraph {
  std::vector<Offset> offsets;  // size n + 1
  std::vector<Index> neighbours;

  std::size_t numParticles() const { return offsets.empty() ? 0 : offsets.size() - 1; }
  std::size_t numPairs() const { return neighbours.size(); }  // directed pairs
  Offset begin(Index i) const { return offsets[i]; }
  Offset end(Index i) const { return offsets[i + 1]; }
  Index degree(Index i) const { return static_cast<Index>(offsets[i + 1] - offsets[i]); }

  // All j != i with |X_i - X_j| < radius, by a cell linked list of cell size `radius`: O(N).
  static NeighbourGraph build(const std::vector<Vec3>& X, Real radius);
  // The same by checking all pairs, O(N^2): the reference the tests compare build() with.
  static NeighbourGraph buildBruteForce(const std::vector<Vec3>& X, Real radius);
};

}  // namespace tlsph
