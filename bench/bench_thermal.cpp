// Cost of the thermal right-hand side on a 30^3 lattice box (h = 1.2 dr, Wendland C2), per
// particle and per directed pair, next to the mechanics internal-force loop on the same body
// (stress + hourglass + artificial viscosity) for issue #8 (explicit thermal RHS within 2x of
// the mechanics force loop per pair). Run single-threaded:
//   OMP_NUM_THREADS=1 ./build-thermal/bench_thermal --benchmark_repetitions=3 \
//       --benchmark_report_aggregates_only
// Counters: per_particle, per_pair (seconds; directed pairs of the graph).
#include <benchmark/benchmark.h>

#include <memory>
#include <random>

#include "framework/body.hpp"
#include "framework/geometry.hpp"
#include "framework/scene.hpp"
#include "physics/mechanics/internal_force.hpp"
#include "physics/thermal/conduction_operator.hpp"
#include "physics/thermal/thermal_module.hpp"

using namespace tlsph;

namespace {

constexpr int kSide = 30;
constexpr Real kDr = 1e-3;

Input yaml(const std::string& text, const std::string& path = "bench") {
  return Input(YAML::Load(text), std::make_shared<InputSource>(InputSource{"<bench>", {}, {}}),
               path);
}

std::unique_ptr<Body> makeBox() {
  auto geometry = GeometryRegistry::instance().create(
      yaml("{type: box, min: [0, 0, 0], max: [" + std::to_string(kSide * kDr) + ", " +
           std::to_string(kSide * kDr) + ", " + std::to_string(kSide * kDr) + "]}"));
  Input material = yaml("{name: steel, density: 7800, thermal: {conductivity: 50, "
                        "specific_heat: 500}}",
                        "material")
                       .validated(Body::materialSchema());
  auto body = std::make_unique<Body>("block", geometry->fill(kDr), kDr, 1.2,
                                     KernelType::WendlandC2, material, 300.0);
  body->buildReference();
  return body;
}

void counters(benchmark::State& state, const Body& body) {
  const double n = static_cast<double>(body.size());
  const double pairs = static_cast<double>(body.graph().numPairs());
  state.counters["particles"] = n;
  state.counters["pairs"] = pairs;
  // seconds per particle / per directed pair (printed with SI prefixes: 5.6n = 5.6 ns)
  state.counters["per_particle"] = benchmark::Counter(
      n, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["per_pair"] = benchmark::Counter(
      pairs, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

std::vector<Real> randomField(std::size_t n) {
  std::mt19937 gen(1);
  std::uniform_real_distribution<Real> u(300.0, 600.0);
  std::vector<Real> T(n);
  for (Real& t : T) t = u(gen);
  return T;
}

// The conduction operator alone (three passes over the graph: gradients, pair terms and
// fluxes, adjoint divergence).
void BM_ConductionApply(benchmark::State& state) {
  auto body = makeBox();
  ConductionOperator op;
  op.build(*body, std::vector<char>(body->size(), 0));
  op.update(*body, nullptr);
  const std::vector<Real> T = randomField(body->size());
  const std::vector<Real> k(body->size(), 50.0);
  std::vector<Real> Q(body->size());
  for (auto _ : state) {
    op.apply(T.data(), k.data(), Q.data());
    benchmark::DoNotOptimize(Q.data());
  }
  counters(state, *body);
}
BENCHMARK(BM_ConductionApply)->Unit(benchmark::kMillisecond);

// The full thermal right-hand side as an integrator calls it (conductivity lookup, operator,
// convection on the surface, division by the capacity).
void BM_ThermalRhs(benchmark::State& state) {
  Scene scene;
  scene.bodies.push_back(makeBox());
  ThermalModule thermal(yaml("{boundary_conditions: [{type: convection, h: 50, ambient: 300}]}")
                            .validated(ThermalModule::schema()),
                        scene);
  thermal.initialize(scene);
  const std::vector<Real> T = randomField(thermal.size());
  std::vector<Real> g(thermal.size());
  for (auto _ : state) {
    thermal.rhs(0.0, T.data(), g.data());
    benchmark::DoNotOptimize(g.data());
  }
  counters(state, *scene.bodies[0]);
}
BENCHMARK(BM_ThermalRhs)->Unit(benchmark::kMillisecond);

// The Jacobi preconditioner's exact diagonal (second ring: O(deg^2) per particle; cached by
// the operator, recomputed only when the deformation or the conductivities change).
void BM_ConductionDiagonal(benchmark::State& state) {
  auto body = makeBox();
  ConductionOperator op;
  op.build(*body, std::vector<char>(body->size(), 0));
  std::vector<Real> k(body->size(), 50.0), d(body->size());
  for (auto _ : state) {
    op.update(*body, nullptr);  // invalidates the cache
    op.diagonal(k.data(), d.data());
    benchmark::DoNotOptimize(d.data());
  }
  counters(state, *body);
}
BENCHMARK(BM_ConductionDiagonal)->Unit(benchmark::kMillisecond);

// The mechanics internal-force loop on the same body, for comparison per pair: argument 1 with
// hourglass control and artificial viscosity (the general loop), 0 with viscosity alone (the
// shipped Taylor case's vectorised loop, the faster one).
void BM_MechanicsForceLoop(benchmark::State& state) {
  auto body = makeBox();
  const std::size_t n = body->size();
  InternalForce force(*body, HourglassControl(*body, state.range(0) ? 10.0 : 0.0),
                      ArtificialViscosity(*body, 1.0, 2.0));
  std::mt19937 gen(2);
  std::uniform_real_distribution<Real> u(-1.0, 1.0);
  std::vector<Vec3> x(body->X()), v(n);
  std::vector<Mat3> F(n), B(n);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] += 1e-6 * Vec3(u(gen), u(gen), u(gen));
    v[i] = Vec3(u(gen), u(gen), u(gen));
    F[i] = Mat3::Identity() + 1e-3 * Mat3::Random();
    B[i] = 1e3 * Mat3::Random();
  }
  std::vector<Real> mass(body->m()), c(n, 5000.0), rho(n, 7800.0), M(n, 2e11);
  ForceState s{x, v, F, B, mass, c, rho, M, commonValue(mass)};
  ParticleForces out;
  out.resize(n);
  for (auto _ : state) {
    force.compute(*body, s, out);
    benchmark::DoNotOptimize(out.total.data());
  }
  counters(state, *body);
}
BENCHMARK(BM_MechanicsForceLoop)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
