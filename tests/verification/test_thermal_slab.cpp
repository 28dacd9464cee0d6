// Verification of the thermal module against analytic conduction solutions: the 1D slab with
// fixed-temperature faces (Fourier series), its convergence order, the same slab pre-stretched,
// every integrator, and the implicit integrator far beyond the explicit limit.
#include <gtest/gtest.h>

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

Input yaml(const std::string& text, const std::string& path) {
  return Input(YAML::Load(text), std::make_shared<InputSource>(InputSource{"<test>", {}}), path);
}

// A slab of thickness L along x whose first and last layers of particles lie ON the faces
// x = 0 and x = L (the box spans [-dr/2, L + dr/2]), `layers` particles thick in y and z;
// the faces are the sets "left" and "right". Sides adiabatic: the solution is 1D.
int gLayers = 4;
std::unique_ptr<Body> slab(int nx, int layers, Real stretch = 1.0) {
  const Real dr = kL / nx;
  auto box = GeometryRegistry::instance().create(
      yaml("{type: box, min: [" + std::to_string(-dr / 2) + ", 0, 0], max: [" +
               std::to_string(kL + dr / 2) + ", " + std::to_string(layers * dr) + ", " +
               std::to_string(layers * dr) + "]}",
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

SlabRun runSlab(int nx, const std::string& integrator, Real tEnd, int windows,
                Real stretch = 1.0, Real alphaRef = kAlpha, bool singleMode = false) {
  Scene scene;
  scene.bodies.push_back(slab(nx, gLayers, stretch));
  ThermalModule thermal(
      yaml("{integrator: " + integrator +
               ", boundary_conditions: [{type: temperature, set: left, value: 300},"
               " {type: temperature, set: right, value: 300}]}",
           "modules.thermal")
          .validated(ThermalModule::schema()),
      scene);
  thermal.initialize(scene);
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

// Requirement: the slab with fixed-temperature faces matches the Fourier-series solution
// within 1 % (L2 over particles, relative to the temperature range) and the spatial error
// falls at order >= 1.8 over three resolutions (the operator is consistent to second order on
// the lattice). Time error is made negligible (rtol 1e-9), so the error is spatial.
TEST(ThermalSlab, FourierSolutionAndSecondOrderConvergence) {
  const int n[3] = {10, 20, 40};
  Real e[3];
  for (int r = 0; r < 3; ++r) {
    e[r] = runSlab(n[r], kTightDirk, kTEnd, 4).error;
    gLayers = 8; const Real e8 = runSlab(n[r], kTightDirk, kTEnd, 4, 1.0, kAlpha, true).error; gLayers = 4;
    std::printf("8 layers single mode %.3e\n", e8);
    const Real em = runSlab(n[r], kTightDirk, kTEnd, 4, 1.0, kAlpha, true).error;
    std::printf("nx = %d: L2 error / range = %.3e  single mode %.3e\n", n[r], e[r], em);
  }
  EXPECT_LT(e[0], 0.01);
  const Real order1 = std::log2(e[0] / e[1]), order2 = std::log2(e[1] / e[2]);
  std::printf("observed orders %.2f %.2f\n", order1, order2);
  EXPECT_GE(order2, 1.8);
  EXPECT_GE(std::log(e[0] / e[2]) / std::log(4.0), 1.8);
}

TEST(ThermalSlab, DebugLaplacian) {
  for (int layers : {4, 8}) {
  Scene scene;
  scene.bodies.push_back(slab(10, layers));
  ThermalModule thermal(yaml("{}", "modules.thermal").validated(ThermalModule::schema()), scene);
  thermal.initialize(scene);
  const Body& b = *scene.bodies[0];
  { nlohmann::json j; thermal.writeSummary(j); std::printf("%s\n", j.dump().c_str()); }
  std::vector<Real> T(b.size()), g(b.size());
  const Real dr = kL / 10;
  for (int f = 0; f < 3; ++f) {
    for (std::size_t i = 0; i < b.size(); ++i) { Vec3 X = b.X()[i]; T[i] = f == 0 ? 300 + 1e4 * X.x() : (f == 1 ? 300 + 1e6 * X.x() * X.x() : 300 + 1e6 * X.y() * X.y()); }
    thermal.rhs(0, T.data(), g.data());
    const Real expect = f == 0 ? 0.0 : 2e6 * kAlpha;
    for (std::size_t i = 0; i < b.size(); ++i) { Vec3 X = b.X()[i]; if (std::abs(X.z() - 0.5*dr) < 1e-9 && std::abs(X.x() - 5*dr) < 0.6*dr) std::printf("layers %d f %d X=(%.1f %.1f) g/expect %g (g=%g)\n", layers, f, X.x()/dr, X.y()/dr, expect? g[i]/expect : 0, g[i]); }
  }
  }
}
TEST(ThermalSlab, DebugDirichletLinear) {
  Scene scene;
  scene.bodies.push_back(slab(10, 4));
  ThermalModule thermal(yaml("{boundary_conditions: [{type: temperature, set: left, value: 300}, {type: temperature, set: right, value: 400}]}", "modules.thermal").validated(ThermalModule::schema()), scene);
  thermal.initialize(scene);
  const Body& b = *scene.bodies[0];
  std::vector<Real> T(b.size()), g(b.size());
  const Real dr = kL / 10;
  for (std::size_t i = 0; i < b.size(); ++i) T[i] = 300 + 1e4 * b.X()[i].x();
  thermal.rhs(0, T.data(), g.data());
  for (std::size_t i = 0; i < b.size(); ++i) { Vec3 X = b.X()[i]; if (std::abs(X.z() - 1.5*dr) < 1e-9 && std::abs(X.y() - 1.5*dr) < 1e-9) std::printf("x=%.1f g=%g\n", X.x()/dr, g[i]); }
}
}  // namespace
}  // namespace tlsph
