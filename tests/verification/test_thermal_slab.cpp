// Verification of the thermal module against analytic conduction solutions: the 1D slab with
// fixed-temperature faces (Fourier series), its convergence order, the same slab pre-stretched,
// every integrator, and the implicit integrator far beyond the explicit limit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "framework/body.hpp"
#include "framework/geometry.hpp"
#include "framework/scene.hpp"
#include "physics/thermal/thermal_module.hpp"

namespace tlsph {
namespace {

constexpr Real kL = 0.01, kK = 50.0, kRho = 7800.0, kC = 500.0;  // steel-like, SI
constexpr Real kT0 = 300.0, kT1 = 400.0;                         // faces, initial
const Real kAlpha = kK / (kRho * kC);

// Full precision: std::to_string keeps 6 decimals, which at 80 layers (dr/2 = 6.25e-5 m) moves
// the lattice by 0.04 dr off the faces, a first-order error of the test, not of the method.
std::string num(Real v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

Input yaml(const std::string& text, const std::string& path) {
  return Input(YAML::Load(text), std::make_shared<InputSource>(InputSource{"<test>", {}, {}}),
               path);
}

// A slab of thickness L along x whose first and last layers of particles lie ON the faces
// x = 0 and x = L (the box spans [-dr/2, L + dr/2]), `layers` particles thick in y and z;
// the faces are the sets "left" and "right". Sides adiabatic: the solution is 1D.
std::unique_ptr<Body> slab(int nx, int layers, Real stretch = 1.0) {
  const Real dr = kL / nx;
  auto box = GeometryRegistry::instance().create(
      yaml("{type: box, min: [" + num(-dr / 2) + ", 0, 0], max: [" + num(kL + dr / 2) + ", " +
               num(layers * dr) + ", " + num(layers * dr) + "]}",
           "geometry"));
  Input material = yaml("{name: steel, density: " + std::to_string(kRho) +
                            ", thermal: {conductivity: " + std::to_string(kK) +
                            ", specific_heat: " + std::to_string(kC) + "}}",
                        "material")
                       .validated(Body::materialSchema());
  auto body = std::make_unique<Body>("slab", box->fill(dr), dr, 1.2, KernelType::WendlandC2,
                                     material, kT1);
  body->buildReference();
  std::vector<Index> left, right;
  for (Index i = 0; i < static_cast<Index>(body->size()); ++i) {
    if (body->X()[i].x() < 0.25 * dr) left.push_back(i);
    if (body->X()[i].x() > kL - 0.25 * dr) right.push_back(i);
  }
  body->addSet("left", left);
  body->addSet("right", right);
  if (stretch != 1.0) {  // as a mechanics module would: F and x = F X
    auto& F = body->fields.declare<Mat3>("deformation_gradient", "test", "1", Mat3::Identity());
    Mat3 f = Mat3::Identity();
    f(0, 0) = stretch;
    for (std::size_t i = 0; i < body->size(); ++i) {
      F[i] = f;
      body->x()[i] = f * body->X()[i];
    }
  }
  return body;
}

// T(x, t) for faces at kT0 and initial kT1: T0 + (T1 - T0) sum_{n odd} 4/(n pi) sin(n pi x/L)
// exp(-n^2 pi^2 alpha t / L^2) (Carslaw & Jaeger, §3.3), with alpha the diffusivity in the
// coordinate x of length L.
Real fourier(Real x, Real t, Real alpha = kAlpha) {
  const Real pi = std::numbers::pi;
  Real s = 0.0;
  for (int n = 1; n < 400; n += 2)
    s += 4.0 / (n * pi) * std::sin(n * pi * x / kL) * std::exp(-n * n * pi * pi * alpha * t / (kL * kL));
  return kT0 + (kT1 - kT0) * s;
}

struct SlabRun {
  Real error;  // L2 over particles, relative to T1 - T0
  long steps;
  Real stableStep;
};

// The single-mode solution T0 + (T1 - T0) sin(pi x/L) exp(-pi^2 alpha t/L^2): smooth at t = 0,
// so the discrete initial condition carries no O(dr) error of its own.
Real mode(Real x, Real t, Real alpha = kAlpha) {
  const Real pi = std::numbers::pi;
  return kT0 + (kT1 - kT0) * std::sin(pi * x / kL) * std::exp(-pi * pi * alpha * t / (kL * kL));
}

// The thermal module of a slab scene with both faces held at kT0, initialised.
std::unique_ptr<ThermalModule> heldFaces(Scene& scene, const std::string& integrator) {
  auto thermal = std::make_unique<ThermalModule>(
      yaml("{integrator: " + integrator +
               ", boundary_conditions: [{type: temperature, set: left, value: 300},"
               " {type: temperature, set: right, value: 300}]}",
           "modules.thermal")
          .validated(ThermalModule::schema()),
      scene);
  thermal->initialize(scene);
  return thermal;
}

SlabRun runSlab(int nx, const std::string& integrator, Real tEnd, int windows,
                Real stretch = 1.0, Real alphaRef = kAlpha, bool singleMode = false) {
  Scene scene;
  scene.bodies.push_back(slab(nx, 4, stretch));
  auto owned = heldFaces(scene, integrator);
  ThermalModule& thermal = *owned;
  if (singleMode) {
    auto& T0 = *scene.bodies[0]->fields.find<Real>("temperature");
    for (std::size_t i = 0; i < T0.size(); ++i) T0[i] = mode(scene.bodies[0]->X()[i].x(), 0.0);
  }
  const Real limit = thermal.stableStep(scene);
  const Real dt = tEnd / windows;
  for (int w = 0; w < windows; ++w) thermal.advance(scene, w * dt, dt);
  const Body& body = *scene.bodies[0];
  const auto& T = *body.fields.find<Real>("temperature");
  Real e2 = 0.0;
  for (std::size_t i = 0; i < body.size(); ++i) {
    const Real x = body.X()[i].x();
    const Real d = T[i] - (singleMode ? mode(x, tEnd, alphaRef) : fourier(x, tEnd, alphaRef));
    e2 += d * d;
  }
  return {std::sqrt(e2 / body.size()) / (kT1 - kT0), thermal.integrator().stats().steps, limit};
}

const std::string kTightDirk = "{type: arkode-dirk, rtol: 1e-9, atol: 1e-9}";
const Real kTEnd = 0.05 * kL * kL / kAlpha;  // Fourier number 0.05: all modes still visible

// Requirement (issue #4): the slab with fixed-temperature faces (uniform initial temperature,
// sides adiabatic) matches the Fourier-series solution (Carslaw & Jaeger §3.3, 400 terms:
// truncation < 1e-6 of the range at Fourier number 0.05) within 1 % (L2 over particles,
// relative to the range) at the finest of three resolutions, with observed order >= 1.8.
// rtol 1e-9, so the error is spatial. Measured with the Galerkin operator
// (conduction_operator.hpp): 0.834 %, 0.194 %, 0.0478 % at 10, 20, 40 layers, orders 2.11 and
// 2.02 (80 layers: DISABLED_FourierSolutionAtEightyLayers). Tolerances: the requirement.
TEST(ThermalSlab, FourierSolutionSecondOrder) {
  const int n[3] = {10, 20, 40};
  Real e[3];
  for (int r = 0; r < 3; ++r) {
    e[r] = runSlab(n[r], kTightDirk, kTEnd, 4).error;
    std::printf("nx = %d: L2 error / range = %.3e\n", n[r], e[r]);
  }
  std::printf("orders %.2f %.2f\n", std::log2(e[0] / e[1]), std::log2(e[1] / e[2]));
  EXPECT_LT(e[2], 0.01);
  EXPECT_GE(std::log2(e[0] / e[1]), 1.8);
  EXPECT_GE(std::log2(e[1] / e[2]), 1.8);
}

// The fourth resolution, for the record (about 10x the cost of the 40-layer run, so not in the
// default suite; run with --gtest_also_run_disabled_tests). Measured: 0.0119 %, order 2.00
// from 40 layers. Tolerance: second order continues (>= 1.8 from the 40-layer 0.0478 %).
TEST(ThermalSlab, DISABLED_FourierSolutionAtEightyLayers) {
  const Real e40 = runSlab(40, kTightDirk, kTEnd, 4).error;
  const Real e80 = runSlab(80, kTightDirk, kTEnd, 4).error;
  std::printf("nx = 40: %.3e, nx = 80: %.3e, order %.2f\n", e40, e80, std::log2(e40 / e80));
  EXPECT_GE(std::log2(e40 / e80), 1.8);
}

// Requirement: the slab pre-stretched uniformly by 50 % along its thickness (F = diag(1.5, 1,
// 1), x = F X, as a mechanics module would set them) conducts as the stretched slab: in the
// reference coordinate the diffusivity is alpha J / F_xx^2 = alpha / 1.5 (a slab of length
// 1.5 L with density rho0 / 1.5). Reference: the single-mode solution with that diffusivity
// (smooth initial data). The operator uses K0 = J k F^-1 F^-T exactly, so the stretched slab
// has the same discretisation error as the unstretched one. Measured: 0.192 % (20 layers),
// 0.0487 % (40 layers), order 1.98; against the unstretched diffusivity the error is 9.4 %.
// Tolerances: within 1 % at 20 layers and at 40 layers (the slab standard), order >= 1.8,
// and at least 10x closer to the stretched than to the unstretched solution (a wrong
// pull-back, e.g. the pair factor J|X|^2/|x|^2 alone, is 27-33 % off in diffusivity).
TEST(ThermalSlab, PreStretchedSlab) {
  const Real alphaStretched = kAlpha / 1.5;
  const Real tEnd = 0.05 * kL * kL / alphaStretched;
  const Real e20 = runSlab(20, kTightDirk, tEnd, 4, 1.5, alphaStretched, true).error;
  const Real e40 = runSlab(40, kTightDirk, tEnd, 4, 1.5, alphaStretched, true).error;
  const Real wrong = runSlab(20, kTightDirk, tEnd, 4, 1.5, kAlpha, true).error;
  std::printf("stretched: %.3e (20 layers), %.3e (40 layers), order %.2f; vs the unstretched "
              "alpha %.3e\n", e20, e40, std::log2(e20 / e40), wrong);
  EXPECT_LT(e20, 0.01);
  EXPECT_LT(e40, 0.01);
  EXPECT_GE(std::log2(e20 / e40), 1.8);
  EXPECT_GT(wrong, 10.0 * e20);
}

// Requirement: every integrator agrees with the analytic solution to its tolerance. The
// reference is the tight arkode-dirk run on the same particles (same spatial error), so the
// difference is the time-integration error alone; each integrator must be within 20x its
// rtol (a local tolerance accumulates over the steps) of it in the L2 norm relative to the
// range, and all must be within 0.5 % of the analytic mode (the spatial error at 20 layers
// is 0.193 %).
TEST(ThermalSlab, AllIntegratorsAgree) {
  const Real reference = runSlab(20, kTightDirk, kTEnd, 4, 1.0, kAlpha, true).error;
  struct Case {
    std::string spec;
    Real tol;
  } cases[] = {
      {"{type: arkode-dirk, rtol: 1e-6, atol: 1e-6}", 1e-6},
      {"{type: arkode-imex, rtol: 1e-6, atol: 1e-6}", 1e-6},
      {"{type: arkode-erk, rtol: 1e-6, atol: 1e-6, table: ARKODE_DORMAND_PRINCE_7_4_5}", 1e-6},
      {"{type: arkode-dirk, rtol: 1e-6, atol: 1e-6, linear_solver: spgmr}", 1e-6},
      {"{type: arkode-dirk, rtol: 1e-6, atol: 1e-6, preconditioner: pairwise-cholesky}", 1e-6},
      {"{type: arkode-dirk, rtol: 1e-6, atol: 1e-6, preconditioner: "
       "pairwise-incomplete-cholesky}", 1e-6},
      {"{type: arkode-dirk, rtol: 1e-6, atol: 1e-6, preconditioner: truncated-cholesky}", 1e-6},
      {"{type: arkode-dirk, rtol: 1e-6, atol: 1e-6, preconditioner: "
       "truncated-incomplete-cholesky}", 1e-6},
      {"{type: arkode-dirk, rtol: 1e-6, atol: 1e-6, preconditioner: none}", 1e-6},
      {"{type: forward-euler}", 0.0},
  };
  for (const auto& c : cases) {
    const SlabRun run = runSlab(20, c.spec, kTEnd, 4, 1.0, kAlpha, true);
    std::printf("%s: error %.4e (reference %.4e), %ld steps\n", c.spec.c_str(), run.error,
                reference, run.steps);
    EXPECT_LT(run.error, 0.005) << c.spec;
    // Forward Euler at 0.9 x the stability limit: first order in time, dt ~ 1.1e-2 s over
    // 0.39 s: global error ~ dt/2 lambda_1 t exp(-lambda_1 t) ~ 1.6e-3 of the range
    // (lambda_1 = pi^2 alpha/L^2 = 1.27/s); measured 1.2e-3 from the reference.
    const Real allowed = c.tol > 0.0 ? 20.0 * c.tol + 1e-6 : 2e-3;
    EXPECT_NEAR(run.error, reference, allowed) << c.spec;
  }
}

// Requirement: the heat the two temperature conditions report (summary.json
// thermal.heat_balance, their Dirichlet reactions over the windows) is the heat the slab loses
// through its faces. Reference: the Fourier solution's heat loss from the free particles'
// cells, sum_i m_i c (T(x_i, t) - T1) (the held layers on the faces keep their own; the
// continuous loss over [0, L] adds the two half cells next to the faces, a first-order
// difference printed for comparison). The two faces take equal halves (symmetry, 1e-9), and
// the slab's balance closes to round-off (1e-11 of the loss). Measured at Fourier number 0.05,
// 10 / 20 / 40 layers: 1.47e-2 / 3.26e-3 / 7.7e-4 of the loss, orders 2.17 and 2.08 (the
// error of the discrete solution next to the faces; tolerances 2e-2, 4.5e-3, 1e-3 and an
// observed order of at least 1.8). Over [0, L] the loss is 23 / 11 / 5 % larger.
TEST(ThermalSlab, FaceReactionsCarryTheHeatTheSolutionLoses) {
  const int layers[3] = {10, 20, 40};
  Real errors[3];
  for (int r = 0; r < 3; ++r) {
    Scene scene;
    scene.bodies.push_back(slab(layers[r], 4));
    auto thermal = heldFaces(scene, kTightDirk);
    for (int w = 0; w < 10; ++w) thermal->advance(scene, w * kTEnd / 10, kTEnd / 10);
    nlohmann::json summary;
    thermal->writeSummary(summary);
    const nlohmann::json& hb = summary["thermal"]["heat_balance"];
    const Real left = hb["conditions"][0]["heat_J"], right = hb["conditions"][1]["heat_J"];
    const Body& body = *scene.bodies[0];
    const Real dr = kL / layers[r];
    Real reference = 0.0;
    for (std::size_t i = 0; i < body.size(); ++i) {
      const Real x = body.X()[i].x();
      if (x > 0.25 * dr && x < kL - 0.25 * dr)
        reference += body.m()[i] * kC * (fourier(x, kTEnd) - kT1);
    }
    // The continuous loss, rho c A int_0^L (T - T1) dx by the midpoint rule on a fine grid.
    const Real area = 16 * dr * dr;
    Real continuous = 0.0;
    for (int k = 0; k < 20000; ++k)
      continuous +=
          kRho * kC * area * (kL / 20000) * (fourier((k + 0.5) * kL / 20000, kTEnd) - kT1);
    errors[r] = std::abs(left + right - reference) / std::abs(reference);
    const Real residual = hb["bodies"]["slab"]["residual_J"];
    std::printf("%d layers: faces %.6f + %.6f J, Fourier over the free cells %.6f J (%.2e), over "
                "[0, L] %.6f J; balance residual %.1e J\n",
                layers[r], left, right, reference, errors[r], continuous, residual);
    EXPECT_NEAR(left, right, 1e-9 * std::abs(left));
    EXPECT_LT(std::abs(residual), 1e-11 * std::abs(reference));
  }
  EXPECT_LT(errors[0], 2e-2);
  EXPECT_LT(errors[1], 4.5e-3);
  EXPECT_LT(errors[2], 1e-3);
  EXPECT_GE(std::log2(errors[1] / errors[2]), 1.8);
}

// Requirement: a body a few spacings thick, one face held and the others adiabatic, decays at
// the first mode of the bar held at one end, rate alpha (pi / 2L)^2 with L from the held
// layer's centres to the far face, and ends at the held temperature. A copper cube of 2 mm at
// 4 to 7 spacings (7 the thickest whose far face the Dirichlet row correction's rows see),
// held at 400 K from 293.15 K; the rate from the mean deviation at one and two time constants
// (the second mode, 9x faster, is then about 4e-5 of it). Before the correction was limited
// to the fields along the free surface (conduction_operator.hpp), it took away the far face's
// natural boundary condition: rate 0 at 4 and 5 spacings (at 4 a steady field whose coldest
// particle stayed at 263 K) and +42 % at 6. Measured: -2.65 / -1.00 / -1.56 / -1.27 %.
// Tolerance 4 %; the field within 0.1 K of 400 K after 12 time constants.
TEST(ThermalSlab, ThinBodyWithOneHeldFaceDecaysAtItsFirstMode) {
  const Real side = 2e-3, k = 401.0, rho = 8960.0, c = 385.0, Th = 400.0, T0 = 293.15;
  for (const int nx : {4, 5, 6, 7}) {
    const Real dr = side / nx;
    Input material = yaml("{name: copper, density: 8960, thermal: {conductivity: 401, "
                          "specific_heat: 385}}", "material").validated(Body::materialSchema());
    Scene scene;
    auto box = GeometryRegistry::instance().create(
        yaml("{type: box, min: [0, 0, 0], max: [" + num(side) + ", " + num(side) + ", " +
                 num(side) + "]}", "geometry"));
    scene.bodies.push_back(std::make_unique<Body>("cube", box->fill(dr), dr, 1.2,
                                                  KernelType::WendlandC2, material, T0));
    Body& body = *scene.bodies[0];
    body.buildReference();
    std::vector<Index> held;
    for (std::size_t i = 0; i < body.size(); ++i)
      if (body.X()[i].x() < 0.51 * dr) held.push_back(static_cast<Index>(i));
    body.addSet("held", held);
    ThermalModule thermal(yaml("{integrator: {type: arkode-dirk, rtol: 1e-7, atol: 1e-7}, "
                               "boundary_conditions: [{type: temperature, set: held, value: " +
                               num(Th) + "}]}", "modules.thermal")
                              .validated(ThermalModule::schema()),
                          scene);
    thermal.initialize(scene);
    const Real L = side - 0.5 * dr, pi = std::numbers::pi;
    const Real rate = k / (rho * c) * (pi / (2 * L)) * (pi / (2 * L));  // 1/s
    const auto& T = *body.fields.find<Real>("temperature");
    auto deviation = [&] {  // mean of Th - T over the free particles
      Real s = 0.0;
      for (std::size_t i = 0; i < T.size(); ++i) s += Th - T[i];
      return s / (T.size() - held.size());
    };
    const int windows = 40;
    const Real tau = 1.0 / rate, window = 2.0 * tau / windows;
    Real atTau = 0.0;
    for (int w = 0; w < windows; ++w) {
      thermal.advance(scene, w * window, window);
      if (w + 1 == windows / 2) atTau = deviation();
    }
    const Real measured = std::log(atTau / deviation()) / tau;
    thermal.advance(scene, 2.0 * tau, 10.0 * tau);
    const Real coldest = *std::min_element(T.begin(), T.end());
    std::printf("%d spacings: decay rate %.3f 1/s, first mode %.3f 1/s (%+.2f %%); coldest %.4f K "
                "after 12 time constants\n", nx, measured, rate, 100 * (measured / rate - 1),
                coldest);
    EXPECT_NEAR(measured, rate, 0.04 * rate) << nx << " spacings";
    EXPECT_GT(coldest, Th - 0.1) << nx << " spacings";
  }
}

struct ImplicitRun {
  Real error;      // L2 over particles / (T1 - T0)
  Real amplitude;  // max |T_exact - T0| at the end (what is left of the solution)
  long steps;
  Real limit, window;
  long linearIterations;
};

// One window of `factor` explicit stability limits (the module's own estimate: Lanczos on
// the operator, see ThermalModule::explicitStableStep) with arkode-dirk, against the Fourier
// series. The limit is measured on a probe scene without boundary conditions (the largest
// eigenvalue hardly depends on them).
ImplicitRun runImplicit(int nx, Real factor, const std::string& integrator) {
  Scene probeScene;
  probeScene.bodies.push_back(slab(nx, 4));
  ThermalModule probe(yaml("{}", "m").validated(ThermalModule::schema()), probeScene);
  probe.initialize(probeScene);
  const Real limit = probe.stableStep(probeScene);
  Scene scene;
  scene.bodies.push_back(slab(nx, 4));
  ThermalModule thermal(
      yaml("{integrator: " + integrator + ", boundary_conditions: "
           "[{type: temperature, set: left, value: 300}, {type: temperature, set: right, "
           "value: 300}]}",
           "m")
          .validated(ThermalModule::schema()),
      scene);
  thermal.initialize(scene);
  const Real window = factor * limit;
  thermal.advance(scene, 0.0, window);
  const Body& body = *scene.bodies[0];
  const auto& T = *body.fields.find<Real>("temperature");
  Real e2 = 0.0, amplitude = 0.0, lo = 1e300, hi = -1e300;
  for (std::size_t i = 0; i < body.size(); ++i) {
    const Real exact = fourier(body.X()[i].x(), window);
    e2 += (T[i] - exact) * (T[i] - exact);
    amplitude = std::max(amplitude, std::abs(exact - kT0));
    lo = std::min(lo, T[i]);
    hi = std::max(hi, T[i]);
  }
  EXPECT_GE(lo, kT0 - 1e-6 * (kT1 - kT0));  // bounded: no overshoot of the data
  EXPECT_LE(hi, kT1 + 1e-6 * (kT1 - kT0));
  const ImplicitRun run{std::sqrt(e2 / body.size()) / (kT1 - kT0), amplitude,
                        thermal.integrator().stats().steps, limit, window,
                        thermal.integrator().stats().linearIterations};
  std::printf("%d layers, window %.3g s = %.0f x limit %.3g s: error %.3e of the range, %.3e "
              "of the remaining amplitude %.3g K, %ld steps\n",
              nx, window, factor, limit, run.error, run.error * (kT1 - kT0) / amplitude,
              amplitude, run.steps);
  return run;
}

// Requirement: the implicit integrator is stable at 100x the explicit limit: one window of
// 100 explicit limits stays bounded and accurate, where forward Euler at that step blows up
// (test_thermal_units: BeyondLimitThrowsInstabilityError). Reference: the Fourier series.
// Tolerance: the spatial error at 20 layers (0.19 %, FourierSolutionSecondOrder) plus the
// time error of rtol 1e-6, rounded up to 0.5 %; far fewer steps than the 100 of an explicit
// method at its limit.
TEST(ThermalSlab, ImplicitStableAtHundredTimesExplicitLimit) {
  const ImplicitRun run = runImplicit(20, 100.0, "{type: arkode-dirk, rtol: 1e-6, atol: 1e-6}");
  EXPECT_LT(run.error, 0.005);
  EXPECT_LT(run.steps, 100);
}

// Requirement (issue #7): arkode-dirk within 1 % of the reference at 1000x the explicit limit.
// 40 layers (limit ~3 ms: the window is 3 s, Fourier number 0.38, so a good part of the
// solution is left). Reference: the Fourier series. Tolerance: 1 % of the range, and also
// 1 % of the amplitude that is left at the end (the stricter measure here).
TEST(ThermalSlab, ImplicitAccurateAtThousandTimesExplicitLimit) {
  const ImplicitRun run = runImplicit(40, 1000.0, "{type: arkode-dirk, rtol: 1e-6, atol: 1e-6}");
  EXPECT_LT(run.error, 0.01);
  EXPECT_LT(run.error * (kT1 - kT0), 0.01 * run.amplitude);
  EXPECT_LT(run.steps, 1000);
}

// Requirement (issue #8): the preconditioners change the cost, not the answer. At 1000x the
// explicit limit (40 layers, rtol 1e-4) every preconditioner gives the same solution (errors
// within 20 rtol of each other, the rule of AllIntegratorsAgree), the pairwise
// factorisations need fewer Krylov iterations than Jacobi, and the truncated ones (closer to
// A: test_thermal_units, ThermalPreconditioner) fewer than the pairwise ones. Reference: the
// Fourier series (error within 1 %, as ImplicitAccurateAtThousandTimesExplicitLimit) and the
// Jacobi run. Measured: 1398 (jacobi), 839 / 1228 (pairwise Cholesky / incomplete), 711 / 1058
// (truncated), the errors equal to 3 digits. (On the copper slab at
// rtol 1e-2 the pairwise Cholesky one needs 0.3x the Jacobi iterations, the truncated one
// 0.75x the pairwise; the tighter the tolerance, the smaller the steps and the better
// conditioned the Newton matrix already is.)
TEST(ThermalSlab, PreconditionersAgreeAndCloserOnesNeedFewerIterations) {
  const Real rtol = 1e-4;
  const std::string base =
      "{type: arkode-dirk, rtol: " + std::to_string(rtol) + ", atol: 1e-6, preconditioner: ";
  const ImplicitRun jacobi = runImplicit(40, 1000.0, base + "jacobi}");
  const ImplicitRun chol = runImplicit(40, 1000.0, base + "pairwise-cholesky}");
  const ImplicitRun ic = runImplicit(40, 1000.0, base + "pairwise-incomplete-cholesky}");
  const ImplicitRun tchol = runImplicit(40, 1000.0, base + "truncated-cholesky}");
  const ImplicitRun tic = runImplicit(40, 1000.0, base + "truncated-incomplete-cholesky}");
  std::printf("Krylov iterations: jacobi %ld, pairwise-cholesky %ld, "
              "pairwise-incomplete-cholesky %ld, truncated-cholesky %ld, "
              "truncated-incomplete-cholesky %ld\n",
              jacobi.linearIterations, chol.linearIterations, ic.linearIterations,
              tchol.linearIterations, tic.linearIterations);
  for (const ImplicitRun* r : {&jacobi, &chol, &ic, &tchol, &tic}) {
    EXPECT_LT(r->error, 0.01);
    EXPECT_NEAR(r->error, jacobi.error, 20.0 * rtol);
  }
  EXPECT_LT(chol.linearIterations, jacobi.linearIterations);
  EXPECT_LT(ic.linearIterations, jacobi.linearIterations);
  EXPECT_LT(tchol.linearIterations, chol.linearIterations);
  EXPECT_LT(tic.linearIterations, ic.linearIterations);
}

}  // namespace
}  // namespace tlsph
