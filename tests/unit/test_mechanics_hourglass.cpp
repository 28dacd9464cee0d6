// Hourglass control (Ganzenmuller 2015) against the checkerboard zero-energy mode.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "unit/test_mechanics_fixtures.hpp"

namespace tlsph {
namespace {

using namespace tlsph::testing;

// Mode amplitude: the checkerboard-weighted mean z displacement of the interior particles
// (those at least 2h from every face), where the corrected gradient cannot see the mode at all.
struct Checkerboard {
  std::vector<Index> interior;
  std::vector<Real> sign;
};

Checkerboard checkerboard(const Body& b, Real lo, Real hi) {
  Checkerboard c;
  const Real dr = b.spacing(), margin = 2 * b.h();
  for (std::size_t i = 0; i < b.size(); ++i) {
    const Vec3& X = b.X()[i];
    const long parity = std::lround(X.x() / dr - 0.5) + std::lround(X.y() / dr - 0.5) +
                        std::lround(X.z() / dr - 0.5);
    if ((X.array() > lo + margin).all() && (X.array() < hi - margin).all()) {
      c.interior.push_back(static_cast<Index>(i));
      c.sign.push_back(parity % 2 == 0 ? 1.0 : -1.0);
    }
  }
  return c;
}

Real amplitude(const Body& b, const Checkerboard& c) {
  Real a = 0;
  for (std::size_t k = 0; k < c.interior.size(); ++k) {
    const Index i = c.interior[k];
    a += c.sign[k] * (b.x()[i] - b.X()[i]).z();
  }
  return a / static_cast<Real>(c.interior.size());
}

// Runs the checkerboard velocity mode v_i = +-v0 e_z and returns the largest mode amplitude
// seen over `time` and the final one.
std::pair<Real, Real> runMode(Real hourglass, Real v0, Real time) {
  Scene scene;
  const Real L = 0.005;
  scene.bodies.push_back(makeBody("blk", "{type: box, min: [0, 0, 0], max: [0.005, 0.005, 0.005]}",
                                  0.0005, elasticSteel()));
  Body& b = *scene.bodies[0];
  // The pure checkerboard mode puts all the energy into the hourglass penalty's own stiff
  // oscillation, which the step resolves only coarsely (energy error ~5 %): what is checked
  // here is the amplitude, so the energy guard (energy_error_bound) is off.
  auto mech = makeMechanics(scene, "{viscosity_alpha: 0, energy_error_bound: 0, "
                                   "hourglass_coefficient: " + std::to_string(hourglass) + "}");
  const Checkerboard c = checkerboard(b, 0.0, L);
  const Real dr = b.spacing();
  for (std::size_t i = 0; i < b.size(); ++i) {
    const Vec3& X = b.X()[i];
    const long parity = std::lround(X.x() / dr - 0.5) + std::lround(X.y() / dr - 0.5) +
                        std::lround(X.z() / dr - 0.5);
    velocity(b, i) = Vec3(0, 0, parity % 2 == 0 ? v0 : -v0);
  }
  mech->initialize(scene);
  Real peak = 0;
  run(*mech, scene, time, [&] { peak = std::max(peak, std::abs(amplitude(b, c))); });
  return {peak, amplitude(b, c)};
}

// Requirement: the checkerboard mode is a zero-energy mode of the uncorrected scheme (it grows
// freely without hourglass control) and hourglass control holds it (bounded oscillation).
// Reference: a free mode moves ballistically, amplitude v0 t. Bounds: without control the
// interior amplitude must reach more than half of v0 t (the surface layers, which do see the
// mode, slow it only through the neighbours within 2h of them); with alpha = 10 the mode is a
// stiff oscillation of frequency omega ~ sqrt(alpha E / (10 rho)) / dr (hourglass_control.hpp),
// amplitude v0 / omega ~ 1e-3 v0 t here: it must stay below 5 % of v0 t.
TEST(MechanicsHourglass, CheckerboardModeIsHeldByHourglassControl) {
  const Real v0 = 1.0, time = 5e-6;  // ~ 6 transits of the block by the elastic wave
  const auto [peakOff, endOff] = runMode(0.0, v0, time);
  const auto [peakOn, endOn] = runMode(10.0, v0, time);
  std::printf("mode amplitude / (v0 t): off end %.3f, on peak %.4f\n", endOff / (v0 * time),
              peakOn / (v0 * time));
  EXPECT_GT(std::abs(endOff), 0.5 * v0 * time) << "peak " << peakOff;
  EXPECT_LT(peakOn, 0.05 * v0 * time) << "end " << endOn;
}

}  // namespace
}  // namespace tlsph
