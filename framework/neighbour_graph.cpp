#include "framework/neighbour_graph.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "framework/errors.hpp"

namespace tlsph {

namespace {

// Converts per-particle neighbour counts to CSR offsets.
void prefixSum(std::vector<Offset>& offsets) {
  for (std::size_t i = 1; i < offsets.size(); ++i) offsets[i] += offsets[i - 1];
}

}  // namespace

NeighbourGraph NeighbourGraph::build(const std::vector<Vec3>& X, Real radius) {
  const Index n = static_cast<Index>(X.size());
  NeighbourGraph g;
  g.offsets.assign(n + 1, 0);
  if (n == 0) return g;
  if (!(radius > 0.0)) throw SetupError("neighbour search radius must be positive");

  // Cells of size `radius`: all neighbours of a particle lie in its own or the 26 adjacent cells.
  Vec3 lo = X[0], hi = X[0];
  for (const auto& p : X) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  std::array<long, 3> dims;
  for (int d = 0; d < 3; ++d) dims[d] = std::max(1L, static_cast<long>((hi[d] - lo[d]) / radius) + 1);
  const long numCells = dims[0] * dims[1] * dims[2];
  auto cellCoord = [&](const Vec3& p, int d) {
    return std::min(dims[d] - 1, static_cast<long>((p[d] - lo[d]) / radius));
  };
  auto cellOf = [&](const Vec3& p) {
    return (cellCoord(p, 2) * dims[1] + cellCoord(p, 1)) * dims[0] + cellCoord(p, 0);
  };

  // Counting sort of particles into cells (the cell linked list in contiguous form).
  std::vector<Offset> cellStart(numCells + 1, 0);
  std::vector<long> cellOfParticle(n);
  for (Index i = 0; i < n; ++i) {
    cellOfParticle[i] = cellOf(X[i]);
    ++cellStart[cellOfParticle[i] + 1];
  }
  prefixSum(cellStart);
  std::vector<Index> sorted(n);
  {
    std::vector<Offset> fill(cellStart.begin(), cellStart.end() - 1);
    for (Index i = 0; i < n; ++i) sorted[fill[cellOfParticle[i]]++] = i;
  }

  const Real r2 = radius * radius;
  // Visits every j != i within the radius of i.
  auto forEachNeighbour = [&](Index i, auto&& visit) {
    const long cx = cellCoord(X[i], 0), cy = cellCoord(X[i], 1), cz = cellCoord(X[i], 2);
    for (long z = std::max(0L, cz - 1); z <= std::min(dims[2] - 1, cz + 1); ++z)
      for (long y = std::max(0L, cy - 1); y <= std::min(dims[1] - 1, cy + 1); ++y)
        for (long x = std::max(0L, cx - 1); x <= std::min(dims[0] - 1, cx + 1); ++x) {
          const long c = (z * dims[1] + y) * dims[0] + x;
          for (Offset k = cellStart[c]; k < cellStart[c + 1]; ++k) {
            const Index j = sorted[k];
            if (j != i && (X[j] - X[i]).squaredNorm() < r2) visit(j);
          }
        }
  };

  // Two passes, count then fill, so the CSR arrays are allocated once at their final size.
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    Offset count = 0;
    forEachNeighbour(i, [&](Index) { ++count; });
    g.offsets[i + 1] = count;
  }
  prefixSum(g.offsets);
  g.neighbours.resize(g.offsets[n]);
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    Offset k = g.offsets[i];
    forEachNeighbour(i, [&](Index j) { g.neighbours[k++] = j; });
    std::sort(g.neighbours.begin() + g.offsets[i], g.neighbours.begin() + g.offsets[i + 1]);
  }
  return g;
}

NeighbourGraph NeighbourGraph::buildBruteForce(const std::vector<Vec3>& X, Real radius) {
  const Index n = static_cast<Index>(X.size());
  NeighbourGraph g;
  g.offsets.assign(n + 1, 0);
  const Real r2 = radius * radius;
  for (Index i = 0; i < n; ++i) {
    for (Index j = 0; j < n; ++j)
      if (j != i && (X[j] - X[i]).squaredNorm() < r2) g.neighbours.push_back(j);
    g.offsets[i + 1] = static_cast<Offset>(g.neighbours.size());
  }
  return g;
}

}  // namespace tlsph
