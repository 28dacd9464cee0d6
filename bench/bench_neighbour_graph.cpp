// O(N) build of the static neighbour graph: time per particle should stay flat as N grows.
//   ./build/bench/bench_neighbour_graph --benchmark_repetitions=5 --benchmark_report_aggregates_only
#include <benchmark/benchmark.h>

#include <cmath>

#include "framework/neighbour_graph.hpp"

using namespace tlsph;

static void BM_NeighbourGraphBuild(benchmark::State& state) {
  const int n = static_cast<int>(std::cbrt(static_cast<double>(state.range(0))));
  std::vector<Vec3> X;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) X.emplace_back(i, j, k);
  for (auto _ : state) {
    auto g = NeighbourGraph::build(X, 3.0);  // h = 1.5 spacings, support 2h
    benchmark::DoNotOptimize(g.neighbours.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(X.size()));
  state.counters["particles"] = static_cast<double>(X.size());
}
BENCHMARK(BM_NeighbourGraphBuild)->Arg(1000)->Arg(10000)->Arg(100000)->Arg(1000000)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
