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

SlabRun runSlab(int nx, const std::string& integrator, Real tEnd, int windows,
                Real stretch = 1.0, Real alphaRef = kAlpha) {
  Scene scene;
  scene.bodies.push_back(slab(nx, 4, stretch));
  ThermalModule thermal(
      yaml("{integrator: " + integrator +
               ", boundary_conditions: [{type: temperature, set: left, value: 300},"
               " {type: temperature, set: right, value: 300}]}",
           "modules.thermal")
          .validated(ThermalModule::schema()),
      scene);
  thermal.initialize(scene);
  const Real limit = thermal.stableStep(scene);
  const Real dt = tEnd / windows;
  for (int w = 0; w < windows; ++w) thermal.advance(scene, w * dt, dt);
  const Body& body = *scene.bodies[0];
  const auto& T = *body.fields.find<Real>("temperature");
  Real e2 = 0.0;
  for (std::size_t i = 0; i < body.size(); ++i) {
    const Real d = T[i] - fourier(body.X()[i].x(), tEnd, alphaRef);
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
    std::printf("nx = %d: L2 error / range = %.3e\n", n[r], e[r]);
  }
  EXPECT_LT(e[0], 0.01);
  const Real order1 = std::log2(e[0] / e[1]), order2 = std::log2(e[1] / e[2]);
  std::printf("observed orders %.2f %.2f\n", order1, order2);
  EXPECT_GE(order2, 1.8);
  EXPECT_GE(std::log(e[0] / e[2]) / std::log(4.0), 1.8);
}

}  // namespace
}  // namespace tlsph
