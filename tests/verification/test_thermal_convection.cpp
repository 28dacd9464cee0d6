// Verification: a 3D block cooling by convection on all faces against the lumped-capacitance
// solution, T - T_inf = (T0 - T_inf) exp(-h A t / (rho c V)) (Incropera, §5.2), valid at small
// Biot number Bi = h (V/A) / k.
#include <gtest/gtest.h>

#include <cmath>

#include "framework/body.hpp"
#include "framework/geometry.hpp"
#include "framework/scene.hpp"
#include "physics/thermal/thermal_module.hpp"

namespace tlsph {
namespace {

Input yaml(const std::string& text, const std::string& path = "test") {
  return Input(YAML::Load(text), std::make_shared<InputSource>(InputSource{"<test>", {}, {}}),
               path);
}

// Requirement: a block cooling by convection matches the lumped solution within 2 %.
// Bi = 50 * (0.01/6) / 50 = 1.7e-3, so the lumped model itself is within ~Bi/3 (0.06 %) of the
// exact product solution; the 2 % tolerance covers it and the integrator (rtol 1e-6). The
// block's area comes from the automatic surface detection, which is exact on a lattice box.
TEST(ThermalConvection, BlockCoolingMatchesLumpedSolution) {
  const Real L = 0.01, dr = L / 10, rho = 7800, c = 500, k = 50, h = 50;
  const Real T0 = 600, Tinf = 300;
  auto geometry = GeometryRegistry::instance().create(
      yaml("{type: box, min: [0, 0, 0], max: [0.01, 0.01, 0.01]}"));
  Input material = yaml("{name: steel, density: 7800, thermal: {conductivity: 50, "
                        "specific_heat: 500}}",
                        "material")
                       .validated(Body::materialSchema());
  Scene scene;
  scene.bodies.push_back(std::make_unique<Body>("block", geometry->fill(dr), dr, 1.2,
                                                KernelType::WendlandC2, material, T0));
  scene.bodies[0]->buildReference();
  ThermalModule thermal(
      yaml("{integrator: {type: arkode-dirk, rtol: 1e-6, atol: 1e-6}, boundary_conditions: "
           "[{type: convection, h: 50, ambient: 300}]}",
           "modules.thermal")
          .validated(ThermalModule::schema()),
      scene);
  thermal.initialize(scene);
  const Real tau = rho * c * (L / 6) / h;  // s
  const int windows = 10;
  for (int w = 0; w < windows; ++w) thermal.advance(scene, w * tau / windows, tau / windows);
  const auto& T = *scene.bodies[0]->fields.find<Real>("temperature");
  const Real expected = Tinf + (T0 - Tinf) * std::exp(-1.0);
  Real mean = 0, worst = 0;
  for (Real t : T) {
    mean += t / T.size();
    worst = std::max(worst, std::abs(t - expected));
  }
  std::printf("after one time constant %.1f s: mean %.3f K, lumped %.3f K, worst %.3f K, "
              "%ld steps\n", tau, mean, expected, worst, thermal.integrator().stats().steps);
  EXPECT_NEAR(mean - Tinf, expected - Tinf, 0.02 * (expected - Tinf));
  EXPECT_LT(worst, 0.02 * (expected - Tinf));
  (void)k;
}

}  // namespace
}  // namespace tlsph
