// Static neighbour graph: the cell-list build equals the brute-force O(N^2) search.
#include <gtest/gtest.h>

#include <random>

#include "framework/neighbour_graph.hpp"

using namespace tlsph;

namespace {
void expectSame(const NeighbourGraph& a, const NeighbourGraph& b) {
  ASSERT_EQ(a.offsets, b.offsets);
  ASSERT_EQ(a.neighbours, b.neighbours);  // both sorted ascending per particle
}
}  // namespace

TEST(NeighbourGraph, EqualsBruteForceOnRandomPoints) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(-1.0, 2.0);
  std::vector<Vec3> X(3000);
  for (auto& p : X) p = Vec3(u(rng), u(rng), 0.3 * u(rng));
  for (double radius : {0.05, 0.17, 0.4}) {
    const auto fast = NeighbourGraph::build(X, radius);
    expectSame(fast, NeighbourGraph::buildBruteForce(X, radius));
    EXPECT_GT(fast.numPairs(), 0u);
  }
}

TEST(NeighbourGraph, EqualsBruteForceOnLattice) {
  // On a lattice many distances equal the radius up to round-off: both searches must apply the
  // same strict "< radius" test to the same floating-point distances.
  std::vector<Vec3> X;
  const double dr = 0.1;
  for (int k = 0; k < 9; ++k)
    for (int j = 0; j < 11; ++j)
      for (int i = 0; i < 13; ++i) X.emplace_back(i * dr, j * dr, k * dr);
  for (double radius : {0.2, 0.3, 0.30000001, 0.25}) {
    const auto fast = NeighbourGraph::build(X, radius);
    expectSame(fast, NeighbourGraph::buildBruteForce(X, radius));
  }
}

TEST(NeighbourGraph, SymmetricAndExcludesSelf) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec3> X(800);
  for (auto& p : X) p = Vec3(u(rng), u(rng), u(rng));
  const auto g = NeighbourGraph::build(X, 0.15);
  for (Index i = 0; i < static_cast<Index>(X.size()); ++i)
    for (Offset k = g.begin(i); k < g.end(i); ++k) {
      const Index j = g.neighbours[k];
      EXPECT_NE(i, j);
      EXPECT_TRUE(std::binary_search(g.neighbours.begin() + g.begin(j),
                                     g.neighbours.begin() + g.end(j), i));
    }
}

TEST(NeighbourGraph, EmptyAndSingle) {
  EXPECT_EQ(NeighbourGraph::build({}, 1.0).numParticles(), 0u);
  const auto g = NeighbourGraph::build({Vec3::Zero()}, 1.0);
  EXPECT_EQ(g.numParticles(), 1u);
  EXPECT_EQ(g.numPairs(), 0u);
}
