// Cost of the contact between bodies (physics/mechanics/body_contact.hpp) for the symmetric
// Taylor impact (cases/taylor_impact/symmetric_rods.yaml): two rods of radius 3.8 mm and length
// 25.4 mm face to face, the second the mirror image of the first, pressed into each other by
// 5 % of a spacing so that every interface particle touches its image. One compute() is a
// step's whole contact: the bounding boxes (a pass over both rods), the candidate lists and
// their sort, and the pair forces. At 0.51 mm (2 x 8600 particles, the case's default), 0.24 mm
// (2 x 85k) and 0.11 mm (2 x 0.9M).
//   OMP_NUM_THREADS=1 ./build/bench/bench_body_contact --benchmark_repetitions=5 \
//       --benchmark_report_aggregates_only
// BM_BodyContactWithFriction adds the friction power's pass (body_friction 0.3).
// Counters: per_particle (s, over both rods: compare BM_ForceLoop's of bench_pair_loops, the
// force pass of one rod, 2 rods per step here) and touching (pairs).
#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <random>

#include "framework/geometry.hpp"
#include "framework/input.hpp"
#include "physics/mechanics/body_contact.hpp"

using namespace tlsph;

namespace {

Input yaml(const std::string& text) {
  return Input(YAML::Load(text), std::make_shared<InputSource>(InputSource{"<bench>", {}, {}}),
               "bench");
}

struct Rods {
  std::vector<Vec3> x[2], v[2], trial[2];  // trial: the friction's trial velocities (= v)
  std::vector<Real> m[2];
};

// The two rods at spacing dr, cached: the 0.9M fill takes a while.
const Rods& rods(int spacingMicrons) {
  static std::map<int, std::unique_ptr<Rods>> cache;
  auto& r = cache[spacingMicrons];
  if (r) return *r;
  r = std::make_unique<Rods>();
  const Real dr = spacingMicrons * 1e-6;
  const char* geometry[2] = {
      "{type: cylinder, base: [0, 0, 0], axis: [0, 0, 1], radius: 3.8e-3, length: 25.4e-3}",
      "{type: cylinder, base: [0, 0, 0], axis: [0, 0, -1], radius: 3.8e-3, length: 25.4e-3}"};
  std::mt19937 gen(3);
  std::uniform_real_distribution<Real> u(-1.0, 1.0);
  for (int k = 0; k < 2; ++k) {
    const ParticleCloud cloud = GeometryRegistry::instance().create(yaml(geometry[k]))->fill(dr);
    r->x[k] = cloud.X;
    for (std::size_t i = 0; i < cloud.X.size(); ++i) {
      r->x[k][i].z() += (k == 0 ? -0.025 : 0.025) * dr;  // 5 % of dr into the other
      r->v[k].push_back(Vec3(u(gen), u(gen), (k == 0 ? -221.0 : 221.0) + u(gen)));
      r->m[k].push_back(7870.0 * cloud.V[i]);
      r->trial[k].push_back(r->v[k].back());
    }
  }
  return *r;
}

// One step's contact: compute(), and with friction (mu != 0) also the friction power after
// the kick, computeFrictionPower (a second walk of the pairs).
void bodyContactStep(benchmark::State& state, Real mu) {
  const Rods& r = rods(static_cast<int>(state.range(0)));
  const Real dr = state.range(0) * 1e-6, k = 207e9 * dr;
  BodyContact contact(0.0, mu);
  for (int s = 0; s < 2; ++s)
    contact.add({s ? "mirror" : "rod", &r.x[s], &r.v[s], &r.m[s], &r.trial[s], 0.5 * dr, k});
  long touching = 0;
  for (auto _ : state) {
    touching = contact.compute(1e-8);
    benchmark::DoNotOptimize(touching);
    if (mu != 0.0) benchmark::DoNotOptimize(contact.computeFrictionPower(1e-8));
  }
  const double n = static_cast<double>(r.x[0].size() + r.x[1].size());
  state.counters["particles"] = n;
  state.counters["touching"] = static_cast<double>(touching);
  state.counters["per_particle"] = benchmark::Counter(
      n, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_BodyContact(benchmark::State& state) { bodyContactStep(state, 0.0); }
BENCHMARK(BM_BodyContact)->Arg(510)->Arg(240)->Arg(110)->Unit(benchmark::kMillisecond);

// With friction 0.3 (the velocities have a random tangential part, so every pair slides).
void BM_BodyContactWithFriction(benchmark::State& state) { bodyContactStep(state, 0.3); }
BENCHMARK(BM_BodyContactWithFriction)->Arg(510)->Arg(240)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
