// Cost of the mechanics per-pair loops on the Taylor impact rod (cylinder of radius 3.8 mm and
// length 25.4 mm, h = 1.2 dr, Wendland C2): the deformation gradient pass (F alone, as the step
// runs it), the force pass (stress, + hourglass, + artificial viscosity) and the per-particle
// stress update (Johnson-Cook, radial return; scalar and four lanes), at three resolutions
// (spacing 0.51 mm: 8600 particles, the default case; 0.24 mm: 85k; 0.11 mm: 0.9M) to show the
// cost per particle stays flat. The rod is numbered along the Morton curve as the CLI does
// (framework/morton_order.hpp); BM_ForceLoop's third argument 0 keeps the lattice's row order,
// for comparison.
//   OMP_NUM_THREADS=1 ./build/bench/bench_pair_loops --benchmark_repetitions=5 \
//       --benchmark_report_aggregates_only
// Counters: per_particle and per_pair in seconds (directed pairs of the graph; the force pass
// evaluates each undirected pair once, i.e. per_pair x 2 per evaluated pair).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <map>
#include <memory>
#include <random>

#include "framework/body.hpp"
#include "framework/geometry.hpp"
#include "framework/huge_pages.hpp"
#include "framework/morton_order.hpp"
#include "physics/mechanics/deformation_gradient.hpp"
#include "physics/mechanics/internal_force.hpp"
#include "physics/mechanics/mechanical_material.hpp"
#include "physics/mechanics/stress_update.hpp"

using namespace tlsph;

namespace {

Input yaml(const std::string& text, const std::string& path = "bench") {
  return Input(YAML::Load(text), std::make_shared<InputSource>(InputSource{"<bench>", {}, {}}),
               path);
}

// Bodies are cached per spacing and order: building the 0.9M-particle rod takes seconds.
Body& rod(int spacingMicrons, bool morton = true) {
  static std::map<std::pair<int, bool>, std::unique_ptr<Body>> cache;
  auto& body = cache[{spacingMicrons, morton}];
  if (!body) {
    const Real dr = spacingMicrons * 1e-6;
    auto geometry = GeometryRegistry::instance().create(
        yaml("{type: cylinder, base: [0, 0, 0], axis: [0, 0, 1], radius: 3.8e-3, "
             "length: 25.4e-3}"));
    Input material =
        yaml("{name: armco-iron, density: 7870, elastic: {youngs_modulus: 207.0e+9, "
             "poisson_ratio: 0.29}, flow_stress: {type: johnson-cook, A: 175.0e+6, B: 380.0e+6, "
             "n: 0.32, C: 0.06, m: 0.55, reference_temperature: 293.0, melt_temperature: 1811}}",
             "material")
            .validated(Body::materialSchema());
    ParticleCloud cloud = geometry->fill(dr);
    if (morton) sortAlongMortonCurve(cloud, dr);
    body = std::make_unique<Body>("rod", std::move(cloud), dr, 1.2, KernelType::WendlandC2,
                                  material, 293.0);
    body->buildReference();
  }
  return *body;
}

void counters(benchmark::State& state, const Body& body) {
  const double n = static_cast<double>(body.size());
  const double pairs = static_cast<double>(body.graph().numPairs());
  state.counters["particles"] = n;
  state.counters["per_particle"] = benchmark::Counter(
      n, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["per_pair"] = benchmark::Counter(
      pairs, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// A deformed state: a homogeneous compression with a small random perturbation.
struct State {
  std::vector<Vec3> x, v;
  std::vector<Mat3> F, B;
  std::vector<Real> mass, c, rho, M;
  explicit State(const Body& body) {
    const std::size_t n = body.size();
    std::mt19937 gen(2);
    std::uniform_real_distribution<Real> u(-1.0, 1.0);
    x = body.X();
    v.resize(n);
    F.assign(n, Mat3::Identity());
    B.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      x[i] = Vec3(1.05 * x[i].x(), 1.05 * x[i].y(), 0.9 * x[i].z()) +
             1e-3 * body.spacing() * Vec3(u(gen), u(gen), u(gen));
      v[i] = Vec3(u(gen), u(gen), -221.0 + u(gen));
      F[i].diagonal() << 1.05, 1.05, 0.9;
      B[i] = 1e-3 * Mat3::Random();
    }
    mass = body.m();
    c.assign(n, 5000.0);
    rho.assign(n, 7870.0);
    M.assign(n, 2e11);
  }
};

void BM_DeformationGradient(benchmark::State& state) {
  const Body& body = rod(static_cast<int>(state.range(0)));
  const State s(body);
  const DeformationGradient kinematics(body);
  const Index n = static_cast<Index>(body.size());
  std::vector<Mat3> F(n);
  for (auto _ : state) {
#pragma omp parallel for schedule(static)
    for (Index i = 0; i < n; ++i) kinematics.deformation(body.graph(), i, s.x, F[i]);
    benchmark::DoNotOptimize(F.data());
  }
  counters(state, body);
  state.counters["pf_per_row"] = double(kinematics.prefetchSchedule().particles.size()) / n;
}
BENCHMARK(BM_DeformationGradient)->Arg(510)->Arg(240)->Arg(110)->Unit(benchmark::kMillisecond);

// range(1): 0 stress only, 1 stress + hourglass, 2 stress + hourglass + viscosity (the module's
// default), 3 stress + viscosity (the shipped Taylor case, hourglass_coefficient 0).
// range(2): 1 Morton order (production), 0 row order.
void BM_ForceLoop(benchmark::State& state) {
  const Body& body = rod(static_cast<int>(state.range(0)), state.range(2) != 0);
  const State s(body);
  const int terms = static_cast<int>(state.range(1));
  const InternalForce force(body, HourglassControl(body, terms == 1 || terms == 2 ? 10.0 : 0.0),
                            ArtificialViscosity(body, terms >= 2 ? 0.1 : 0.0, 0.0));
  ParticleForces out;
  out.resize(body.size());
  const ForceState fs{s.x, s.v, s.F, s.B, s.mass, s.c, s.rho, s.M, commonValue(s.mass)};
  for (auto _ : state) {
    force.compute(body, fs, out);
    benchmark::DoNotOptimize(out.total.data());
  }
  counters(state, body);
}
BENCHMARK(BM_ForceLoop)
    ->Args({510, 0, 1})->Args({510, 1, 1})->Args({510, 2, 1})->Args({510, 3, 1})->Args({240, 2, 1})
    ->Args({110, 2, 1})->Args({240, 3, 1})->Args({110, 3, 1})->Args({510, 2, 0})->Args({110, 2, 0})
    ->Unit(benchmark::kMillisecond);

// The stress update of every particle of the rod, one by one (StressUpdate::advance, argument
// 0) or four at a time (advance4, argument 1, what the step runs on AVX2 machines), for a
// particle flowing plastically at ~1e5 /s (the Taylor impact face, heated: the temperatures
// differ, so the yield test misses the cache; no first guess, so the return iterates from the
// linear-hardening guess) and for an elastic one at a constant temperature (the yield test
// hits the particle's cache, as for most of the rod in most steps).
void stressUpdates(benchmark::State& state, const Mat3& Fdot, bool heated) {
  const Body& body = rod(510);
  const MechanicalMaterial material = MechanicalMaterial::fromBody(body);
  const StressUpdate update(material);
  const Real dt = 2.5e-8;
  const Index n = static_cast<Index>(body.size());
  std::vector<YieldCache> caches(n);
  std::vector<MaterialPoint> points(n, MaterialPoint{Mat3::Zero(), 0.1, 1.0, 0.0, 0.0});
  for (Index i = 0; i < n; ++i) points[i].yieldCache = &caches[i];
  std::vector<Real> T(n, 293.0), rate(n, 0.0);
  if (heated)
    for (Index i = 0; i < n; ++i) T[i] += 1e-3 * i;
  const Mat3 F0 = Mat3::Identity(), F1 = F0 + dt * Fdot;
  const Mat3* F0s[4] = {&F0, &F0, &F0, &F0};
  const Mat3* F1s[4] = {&F1, &F1, &F1, &F1};
  const Mat3* Fdots[4] = {&Fdot, &Fdot, &Fdot, &Fdot};
  const bool lanes = state.range(0) == 1;
#if !TLSPH_SIMD
  if (lanes) return state.SkipWithError("built without AVX2: no advance4");
#endif
  for (auto _ : state) {
#pragma omp parallel for schedule(static)
    for (Index b = 0; b < (n + 3) / 4; ++b) {
      MaterialPoint mp[4];
      StressUpdateResult r[4];
      const int count = std::min<Index>(4, n - 4 * b);
      for (int k = 0; k < count; ++k) mp[k] = points[4 * b + k];
      if (lanes && count == 4) {
#if TLSPH_SIMD
        MaterialPoint* mpp[4] = {&mp[0], &mp[1], &mp[2], &mp[3]};
        update.advance4(mpp, F0s, F1s, Fdots, dt, &T[4 * b], &rate[4 * b], r);
#endif
      } else {
        for (int k = 0; k < count; ++k)
          r[k] = update.advance(mp[k], F0, F1, Fdot, dt, T[4 * b + k], 0.0);
      }
      benchmark::DoNotOptimize(r);
      benchmark::DoNotOptimize(mp);
    }
  }
  counters(state, body);
}
void BM_StressUpdatePlastic(benchmark::State& state) {
  Mat3 Fdot = Mat3::Zero();
  Fdot.diagonal() << 0.5e5, 0.5e5, -1e5;
  stressUpdates(state, Fdot, true);
}
void BM_StressUpdateElastic(benchmark::State& state) {
  Mat3 Fdot = Mat3::Zero();
  Fdot.diagonal() << 0.5e2, 0.5e2, -1e2;
  Fdot(0, 1) = 30.0;
  stressUpdates(state, Fdot, false);
}
BENCHMARK(BM_StressUpdatePlastic)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StressUpdateElastic)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace

// As the command line does (framework/huge_pages.hpp): the 0.9M-particle arguments measure
// TLB misses more than the loops on 4 KB pages.
int main(int argc, char** argv) {
  reexecWithHugePageMalloc(argv);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
