// The pair loops' prefetch schedule (framework/prefetch_schedule.hpp) against its definition,
// evaluated by brute force: particle j is listed at row max(i - lead, 0) for every row i that
// reads it when none of the rows i - window .. i - 1 read it, and nothing else is listed.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <stdexcept>

#include "framework/neighbour_graph.hpp"
#include "framework/prefetch_schedule.hpp"
#include "framework/undirected_pairs.hpp"

using namespace tlsph;

namespace {
// The rows' reads of a loop: i itself, then its neighbours from rowFirst[i] (or all).
std::vector<std::vector<Index>> reads(const NeighbourGraph& g, const Offset* rowFirst) {
  std::vector<std::vector<Index>> r(g.numParticles());
  for (Index i = 0; i < static_cast<Index>(r.size()); ++i) {
    r[i].push_back(i);
    for (Offset k = rowFirst ? rowFirst[i] : g.begin(i); k < g.end(i); ++k)
      r[i].push_back(g.neighbours[k]);
  }
  return r;
}

// The schedule's rows as multisets, from the definition: for every read (i, j), scan the
// previous `window` rows for j.
std::vector<std::multiset<Index>> bruteForce(const std::vector<std::vector<Index>>& r,
                                             Index window, Index lead) {
  std::vector<std::multiset<Index>> rows(r.size());
  for (Index i = 0; i < static_cast<Index>(r.size()); ++i)
    for (std::size_t a = 0; a < r[i].size(); ++a) {
      const Index j = r[i][a];
      bool recent = std::find(r[i].begin(), r[i].begin() + a, j) != r[i].begin() + a;
      for (Index o = std::max<Index>(i - window, 0); o < i && !recent; ++o)
        recent = std::find(r[o].begin(), r[o].end(), j) != r[o].end();
      if (!recent) rows[std::max<Index>(i - lead, 0)].insert(j);
    }
  return rows;
}

NeighbourGraph randomCloud(std::size_t n, Real radius, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec3> X(n);
  for (auto& p : X) p = Vec3(u(rng), u(rng), 0.5 * u(rng));
  // Random index order (not spatial), so that the rows reading a particle lie far apart, as
  // they do at the block boundaries of a large body's Morton order.
  return NeighbourGraph::build(X, radius);
}
}  // namespace

TEST(PrefetchSchedule, ListsExactlyTheReadsNoRecentRowMade) {
  const NeighbourGraph g = randomCloud(600, 0.12, 3);
  const UndirectedPairs u = UndirectedPairs::build(g);
  for (const Offset* rowFirst : {static_cast<const Offset*>(nullptr), u.first.data()}) {
    const auto r = reads(g, rowFirst);
    for (Index window : {0, 1, 7, 50, 5000})
      for (Index lead : {0, 1, 4}) {
        SCOPED_TRACE(testing::Message() << "window " << window << " lead " << lead
                                        << (rowFirst ? " undirected" : " directed"));
        const PrefetchSchedule s = PrefetchSchedule::build(g, rowFirst, window, lead);
        const auto expected = bruteForce(r, window, lead);
        ASSERT_EQ(s.offsets.size(), g.numParticles() + 1);
        for (Index i = 0; i < static_cast<Index>(g.numParticles()); ++i) {
          ASSERT_LE(s.begin(i), s.end(i));
          const std::multiset<Index> row(s.particles.begin() + s.begin(i),
                                         s.particles.begin() + s.end(i));
          ASSERT_EQ(row, expected[i]) << "row " << i;
        }
        EXPECT_EQ(s.end(static_cast<Index>(g.numParticles()) - 1),
                  static_cast<Offset>(s.particles.size()));
      }
  }
}

TEST(PrefetchSchedule, ABodyInsideTheWindowListsEachParticleOnceAheadOfItsFirstRead) {
  const NeighbourGraph g = randomCloud(400, 0.15, 11);
  const Index lead = 3;
  const PrefetchSchedule s = PrefetchSchedule::build(g, nullptr, 1000, lead);
  ASSERT_EQ(s.particles.size(), g.numParticles());
  EXPECT_EQ(std::set<Index>(s.particles.begin(), s.particles.end()).size(), g.numParticles());
  std::map<Index, Index> firstRead;  // particle -> the first row that reads it
  for (Index i = 0; i < static_cast<Index>(g.numParticles()); ++i) {
    firstRead.emplace(i, i);
    for (Offset k = g.begin(i); k < g.end(i); ++k) firstRead.emplace(g.neighbours[k], i);
  }
  for (Index i = 0; i < static_cast<Index>(g.numParticles()); ++i)
    for (Offset q = s.begin(i); q < s.end(i); ++q)
      EXPECT_EQ(i, std::max<Index>(firstRead.at(s.particles[q]) - lead, 0));
}

TEST(PrefetchSchedule, WindowZeroListsEveryRead) {
  const NeighbourGraph g = randomCloud(300, 0.2, 5);
  const PrefetchSchedule s = PrefetchSchedule::build(g, nullptr, 0, 0);
  EXPECT_EQ(s.particles.size(), g.numPairs() + g.numParticles());  // each row: i and its row
}

TEST(PrefetchSchedule, EmptyGraphAndBadArguments) {
  const PrefetchSchedule s = PrefetchSchedule::build(NeighbourGraph{}, nullptr);
  EXPECT_EQ(s.offsets.size(), 1u);
  EXPECT_TRUE(s.particles.empty());
  const NeighbourGraph g = randomCloud(50, 0.3, 2);
  EXPECT_THROW(PrefetchSchedule::build(g, nullptr, -1, 4), std::invalid_argument);
  EXPECT_THROW(PrefetchSchedule::build(g, nullptr, 10, -1), std::invalid_argument);
  // A window beyond any row count: each particle once, at its first read.
  EXPECT_EQ(PrefetchSchedule::build(g, nullptr, std::numeric_limits<Index>::max(), 1)
                .particles.size(),
            g.numParticles());
}
