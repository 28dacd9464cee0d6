// The split of an undirected pair loop's rows over a team (framework/row_blocks.hpp), checked
// against its definition on a cylinder in fill order: the blocks tile the rows in order with
// about equal work, each block's spill lists exactly the particles its pairs reach past it,
// each such pair maps to its particle's slot in loop order (also as the loops walk a row), and
// the spills' ranges per receiving block partition them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <set>
#include <stdexcept>
#include <string>

#include "framework/row_blocks.hpp"
#include "test_mechanics_fixtures.hpp"

namespace tlsph {
namespace {

using testing::elasticSteel;
using testing::makeBody;

// Every slot of block t's spill lands in exactly one later block's range, none in its own or an
// earlier one.
void expectSpillLandsInLaterBlocks(const RowBlocks& b, int t) {
  const std::vector<Index>& target = b.spillTargets(t);
  for (int o = 0; o <= t; ++o) {
    const auto [first, last] = b.spillInto(t, o);
    EXPECT_EQ(first, last) << "block " << t << " spills into earlier block " << o;
  }
  std::size_t covered = 0;
  for (int o = t + 1; o < b.team(); ++o) {
    const auto [first, last] = b.spillInto(t, o);
    for (std::size_t c = first; c < last; ++c) {
      EXPECT_GE(target[c], b.begin(o));
      EXPECT_LT(target[c], b.end(o));
    }
    covered += last - first;
  }
  EXPECT_EQ(covered, target.size()) << "block " << t;
}

class RowBlocksOfABody : public ::testing::TestWithParam<int> {
 protected:
  void SetUp() override {
    body = makeBody("b", "{type: cylinder, radius: 2e-3, length: 6e-3}", 0.4e-3, elasticSteel());
    pairs = UndirectedPairs::build(body->graph());
  }
  long long work(Index r) const { return kPerRow + (body->graph().end(r) - pairs.first[r]); }
  static constexpr long long kPerRow = 4;
  std::unique_ptr<Body> body;
  UndirectedPairs pairs;
};

TEST_P(RowBlocksOfABody, BlocksTileTheRowsWithAboutEqualWork) {
  const int team = GetParam();
  const NeighbourGraph& g = body->graph();
  const Index n = static_cast<Index>(g.numParticles());
  const RowBlocks b = RowBlocks::build(g, pairs, team, kPerRow);
  ASSERT_EQ(b.team(), team);
  EXPECT_EQ(b.begin(0), 0);
  EXPECT_EQ(b.end(team - 1), n);
  long long total = 0, longest = 0;
  for (Index r = 0; r < n; ++r) total += work(r), longest = std::max(longest, work(r));
  for (int t = 0; t < team; ++t) {
    if (t > 0) EXPECT_EQ(b.begin(t), b.end(t - 1));
    long long w = 0;
    for (Index r = b.begin(t); r < b.end(t); ++r) w += work(r);
    // Each boundary sits within half a row of its share (and integer division within 1), so a
    // block is off by at most one row.
    EXPECT_LE(std::abs(w - total / team), longest + 1) << "block " << t;
  }
}

TEST_P(RowBlocksOfABody, SpillsHoldExactlyThePairsPastTheirBlock) {
  const int team = GetParam();
  const NeighbourGraph& g = body->graph();
  const RowBlocks b = RowBlocks::build(g, pairs, team, kPerRow);
  std::size_t spilledPairs = 0;
  for (int t = 0; t < team; ++t) {
    const std::vector<Index>& target = b.spillTargets(t);
    const std::vector<Index>& slot = b.spillSlots(t);
    // The pairs past the block, in row order, from the definition.
    std::vector<Index> past;
    for (Index i = b.begin(t); i < b.end(t); ++i) {
      for (Offset k = pairs.first[i]; k < g.end(i); ++k)
        if (g.neighbours[k] >= b.end(t)) past.push_back(g.neighbours[k]);
      // ... which are the row's tail.
      const Offset tail = RowBlocks::tailBegin(g.neighbours.data(), pairs.first[i], g.end(i),
                                               b.end(t));
      for (Offset k = pairs.first[i]; k < g.end(i); ++k)
        EXPECT_EQ(k >= tail, g.neighbours[k] >= b.end(t)) << "row " << i;
    }
    ASSERT_EQ(slot.size(), past.size()) << "block " << t;
    const std::set<Index> distinct(past.begin(), past.end());
    EXPECT_EQ(std::vector<Index>(distinct.begin(), distinct.end()), target) << "block " << t;
    for (std::size_t c = 0; c < past.size(); ++c) {
      ASSERT_LT(slot[c], target.size());
      EXPECT_EQ(target[slot[c]], past[c]);
    }
    // The loops' walk (forEachPairOfRow) visits each pair once, the tail with its slot.
    Offset spilled = 0;
    for (Index i = b.begin(t); i < b.end(t); ++i) {
      Offset next = pairs.first[i];
      b.forEachPairOfRow(
          t, g.neighbours.data(), pairs.first[i], g.end(i), spilled,
          [&](Offset k) {
            EXPECT_EQ(k, next++);
            EXPECT_LT(g.neighbours[k], b.end(t));
          },
          [&](Offset k, Index c) {
            EXPECT_EQ(k, next++);
            EXPECT_EQ(target[c], g.neighbours[k]);
          });
      EXPECT_EQ(next, g.end(i)) << "row " << i;
    }
    EXPECT_EQ(static_cast<std::size_t>(spilled), past.size()) << "block " << t;
    spilledPairs += past.size();
    expectSpillLandsInLaterBlocks(b, t);
  }
  if (team == 1) EXPECT_EQ(spilledPairs, 0u);
  else EXPECT_GT(spilledPairs, 0u);  // the checks above saw spills
}

INSTANTIATE_TEST_SUITE_P(Teams, RowBlocksOfABody, ::testing::Values(1, 2, 3, 5),
                         [](const ::testing::TestParamInfo<int>& p) {
                           return std::to_string(p.param) + "Threads";
                         });

// Empty blocks: the blocks still tile the rows, and every spill slot still lands in the one
// later block that holds its particle.
TEST(RowBlocks, MoreThreadsThanRowsAndBadTeams) {
  auto body = makeBody("b", "{type: box, min: [0, 0, 0], max: [1e-3, 1e-3, 1e-3]}", 0.5e-3,
                       elasticSteel());
  const NeighbourGraph& g = body->graph();
  const UndirectedPairs pairs = UndirectedPairs::build(g);
  const Index n = static_cast<Index>(g.numParticles());
  const int team = static_cast<int>(n) + 3;
  const RowBlocks b = RowBlocks::build(g, pairs, team, 4);
  Index rows = 0;
  for (int t = 0; t < team; ++t) {
    EXPECT_LE(b.begin(t), b.end(t));
    rows += b.end(t) - b.begin(t);
  }
  EXPECT_EQ(rows, n);
  for (int t = 0; t < team; ++t) expectSpillLandsInLaterBlocks(b, t);
  EXPECT_THROW(RowBlocks::build(g, pairs, 0, 4), std::invalid_argument);
}

}  // namespace
}  // namespace tlsph
