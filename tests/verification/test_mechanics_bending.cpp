// Free-free plate vibration against Euler-Bernoulli beam theory.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>

#include "unit/test_mechanics_fixtures.hpp"

namespace tlsph {
namespace {

using namespace tlsph::testing;

// First bending frequency of the free plate, f1 = (beta L)^2 / (2 pi L^2) sqrt(E I / (rho A)),
// beta L = 4.7300, I/A = t^2/12.
Real firstFrequency(Real E, Real rho, Real L, Real t) {
  const Real bl = 4.730040745;
  return bl * bl / (2 * std::numbers::pi * L * L) * std::sqrt(E / rho * t * t / 12.0);
}

// Measures the first bending frequency of a free-free plate (L = 20 t, section t x t, `layers`
// particles through the thickness, spacing 1 mm) started in the beam's first mode shape with
// zero displacement: the mid-span deflection goes as sin(omega t); its first zero crossing
// after the start is half a period (the deflection, unlike the velocity, carries the higher
// modes excited by the discrete mismatch with weight 1/omega, so its crossing is clean).
Real measuredFrequency(const std::string& options, int layers) {
  Scene scene;
  const Real dr = 0.001, t = layers * dr, L = 20 * t, width = 3 * dr;
  // Poisson ratio 0: plate and beam theories coincide (no E/(1-nu^2) question).
  scene.bodies.push_back(makeBody("plate",
                                  "{type: box, min: [0, 0, 0], max: [" + std::to_string(L) +
                                      ", " + std::to_string(width) + ", " + std::to_string(t) + "]}",
                                  dr, elasticSteel(0.0)));
  Body& b = *scene.bodies[0];
  auto m = makeMechanics(scene, options);
  const Real bl = 4.730040745, sigma = 0.982502215;
  auto phi = [&](Real x) {
    const Real a = bl * x / L;
    return std::cosh(a) + std::cos(a) - sigma * (std::sinh(a) + std::sin(a));
  };
  std::vector<Index> mid;
  for (std::size_t i = 0; i < b.size(); ++i) {
    velocity(b, i) = Vec3(0, 0, 0.1 * phi(b.X()[i].x()) / 2.0);
    if (std::abs(b.X()[i].x() - 0.5 * L) < 0.6 * dr) mid.push_back(static_cast<Index>(i));
  }
  auto midVz = [&] {  // mid-span deflection
    Real v = 0;
    for (Index i : mid) v += b.x()[i].z() - b.X()[i].z();
    return v / mid.size();
  };
  m->initialize(scene);
  const Real f = firstFrequency(200e9, 7850.0, L, t);
  Real crossing = -1, prev = 0, tPrev = 0;
  run(*m, scene, 0.75 / f, [&] {
    const Real v = midVz();
    if (std::getenv("TLSPH_DEBUG_BENDING") && scene.step % 200 == 0)
      std::printf("t %.3e u_mid %.4e\n", scene.time, v);
    if (crossing < 0 && scene.time > 0.25 / f && (v > 0) != (prev > 0))
      crossing = tPrev + (scene.time - tPrev) * prev / (prev - v);
    prev = v;
    tPrev = scene.time;
  });
  return crossing > 0 ? 0.5 / crossing : 0.0;
}

// Requirement: the first bending frequency of a free plate is within 5 % of beam theory.
// Reference: Euler-Bernoulli, f1 = (4.730)^2/(2 pi L^2) sqrt(E I/(rho A)) = 1621 Hz here.
// Tolerance 5 % (the bound). Discretisation: 8 particles through the thickness (the
// bending field is quadratic and every particle of a thin plate lies within 2h of a surface,
// where the corrected gradient is only first-order): measured -10.6 % at 4 layers, -5.6 % at 6,
// -3.7 % at 8 with hourglass control on (-17.6, -8.8, -5.5 % with it off: the control adds a
// little bending stiffness, since it vanishes only for affine motion). Shear deformation and
// rotary inertia (Timoshenko) lower the exact frequency by ~0.8 % at L/t = 20, inside the bound.
// The width (3 particles) does not matter with nu = 0 (checked: same frequency at width = t).
TEST(MechanicsBending, FreePlateFirstFrequencyMatchesBeamTheory) {
  const int layers = std::getenv("TLSPH_BENDING_LAYERS") ? std::atoi(std::getenv("TLSPH_BENDING_LAYERS")) : 8;
  const Real f = firstFrequency(200e9, 7850.0, 0.02 * layers, 0.001 * layers);
  // The energy guard is off: over this run the free plate's energy error (the kick-drift-kick
  // integration defect with the hourglass penalty at cfl 0.3) passes 5 % of the input, which
  // the default energy_error_bound stops; what is checked here is the frequency, measured at
  // the first half period. (cases/stability/report.md, long time: the same growth in 10^5
  // steps of an elastic bar, which cfl 0.15 removes.)
  const Real measured = measuredFrequency("{viscosity_alpha: 0, energy_error_bound: 0}", layers);
  std::printf("free plate f1: beam theory %.1f Hz, SPH %.1f Hz (%.2f %%), %d layers\n", f,
              measured, 100 * (measured - f) / f, layers);
  EXPECT_NEAR(measured, f, 0.05 * f);
}

}  // namespace
}  // namespace tlsph
