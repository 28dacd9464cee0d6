// Verification of the surface conditions' areas: a block and a sphere cooling by convection on
// all faces against the lumped-capacitance solution, T - T_inf = (T0 - T_inf) exp(-h A t /
// (rho c V)) (Incropera, §5.2), valid at small Biot number Bi = h (V/A) / k; a cylinder heated
// by a uniform flux against the heat put in, q A t.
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

// A steel body of `shape` at spacing dr and T0 (600 K) with a thermal module of `conditions`;
// the set "end" holds its particles within a spacing of z = endZ. `conductivity` (W/(m K))
// lowers a lumped test's Biot number.
struct SteelBody {
  Scene scene;
  std::unique_ptr<ThermalModule> thermal;
  Real T0;
  SteelBody(const std::string& shape, const std::string& conditions, Real dr = 0.5e-3,
            Real endZ = 0.0, Real initial = 600.0, Real conductivity = 50.0)
      : T0(initial) {
    Input material = yaml("{name: steel, density: 7800, thermal: {conductivity: " +
                              std::to_string(conductivity) + ", specific_heat: 500}}",
                          "material")
                         .validated(Body::materialSchema());
    scene.bodies.push_back(std::make_unique<Body>(
        "body", GeometryRegistry::instance().create(yaml(shape))->fill(dr), dr, 1.2,
        KernelType::WendlandC2, material, T0));
    Body& body = *scene.bodies[0];
    body.buildReference();
    std::vector<Index> end;
    for (std::size_t i = 0; i < body.size(); ++i)
      if (std::abs(body.X()[i].z() - endZ) < dr) end.push_back(static_cast<Index>(i));
    body.addSet("end", end);
    thermal = std::make_unique<ThermalModule>(
        yaml("{integrator: {type: arkode-dirk, rtol: 1e-6, atol: 1e-6}, boundary_conditions: " +
                 conditions + "}",
             "modules.thermal")
            .validated(ThermalModule::schema()),
        scene);
    thermal->initialize(scene);
  }
  // The heat boundary condition c put into the body (J), as summary.json reports it.
  Real conditionHeat(std::size_t c) const {
    nlohmann::json summary;
    thermal->writeSummary(summary);
    return summary["thermal"]["heat_balance"]["conditions"][c]["heat_J"];
  }
  Real mass() const {
    Real M = 0;
    for (Real m : scene.bodies[0]->m()) M += m;
    return M;
  }
  // Mean temperature (K) and heat content above T0 (J): the fills' volumes are equal.
  std::pair<Real, Real> meanAndHeat() const {
    const Body& body = *scene.bodies[0];
    const auto& T = *body.fields.find<Real>("temperature");
    Real mean = 0, heat = 0;
    for (std::size_t i = 0; i < T.size(); ++i) {
      mean += T[i] / T.size();
      heat += body.m()[i] * 500.0 * (T[i] - T0);
    }
    return {mean, heat};
  }
};

// Requirement: a sphere (R 5 mm, 10 cells per radius) cooling by convection matches the lumped
// solution with its true area 4 pi R^2 within 1 % of the temperature difference after one time
// constant (Bi = 50 (R/3) / 50 = 1.7e-3). The area carried by its surface particles is 0.33 %
// below the sphere's (test_surface_area), and the mean measured 0.40 % above; with the kernel
// detection's 1.44x the sphere was at exp(-1.44), 36 % off.
TEST(ThermalConvection, SphereCoolingMatchesLumpedSolutionWithItsTrueArea) {
  const Real R = 5e-3, rho = 7800, c = 500, h = 50, T0 = 600, Tinf = 300;
  SteelBody sphere("{type: sphere, center: [0, 0, 0], radius: 5.0e-3}",
                   "[{type: convection, h: 50, ambient: 300}]");
  const Real tau = rho * c * (R / 3) / h;  // s
  const int windows = 10;
  for (int w = 0; w < windows; ++w) sphere.thermal->advance(sphere.scene, w * tau / windows,
                                                             tau / windows);
  const Real mean = sphere.meanAndHeat().first;
  const Real expected = Tinf + (T0 - Tinf) * std::exp(-1.0);
  std::printf("sphere after one time constant %.1f s: mean %.3f K, lumped %.3f K (%+.3f %% of "
              "the difference)\n", tau, mean, expected,
              100 * (mean - expected) / (expected - Tinf));
  EXPECT_NEAR(mean - Tinf, expected - Tinf, 0.01 * (expected - Tinf));
  // The heat the convection reports it took out: the lumped solution's M c (T - T0) with the
  // fill's mass M, within the same 1 % (0.23 % measured: the mean is 0.40 % of T - Tinf off, and
  // T0 - T is 1.7x T - Tinf); the heat content's change to round-off (the balance).
  const Real lumped = sphere.mass() * c * (expected - T0), heat = sphere.conditionHeat(0);
  std::printf("convection heat %.4f J, lumped %.4f J (%+.3f %%)\n", heat, lumped,
              100 * (heat / lumped - 1));
  EXPECT_NEAR(heat, lumped, 0.01 * std::abs(lumped));
  EXPECT_NEAR(heat, sphere.meanAndHeat().second, 1e-10 * std::abs(lumped));
}

// Requirement: a uniform heat flux q into the whole surface of a cylinder (R 5 mm, 15 mm long,
// 10 cells per radius) puts in q A t with A its true area 2 pi R (L + R), within 0.5 %
// (measured 0.24 % below, the area's error). The kernel detection's area put in 2.4 % too much
// at this spacing and 7.7 % too little at half of it.
TEST(ThermalFlux, UniformFluxIntoACylinderPutsInQTimesItsTrueArea) {
  const Real R = 5e-3, L = 15e-3, q = 1e5, t = 1.0;
  SteelBody rod("{type: cylinder, base: [0, 0, 0], axis: [0, 0, 1], radius: 5.0e-3, "
                "length: 15.0e-3}",
                "[{type: flux, value: 1.0e+5}]");
  rod.thermal->advance(rod.scene, 0.0, t);
  const Real heat = rod.meanAndHeat().second;
  const Real expected = q * 2 * std::numbers::pi * R * (L + R) * t;
  std::printf("cylinder heated by %.0f W/m^2 for %.1f s: %.4f J, q A t %.4f J (%+.3f %%)\n", q,
              t, heat, expected, 100 * (heat / expected - 1));
  EXPECT_NEAR(heat, expected, 5e-3 * expected);
}

// Requirement: a heat flux on one face of a bar, its end (2 x 2 mm), given with `facing: [0, 0,
// 1]`, puts in exactly q A t, A the face's area, and the bar (adiabatic sides, 10 mm, heated
// for 0.2 s, so 1.6 mm of diffusion length) follows the semi-infinite solid under a constant
// surface flux (Carslaw & Jaeger §2.9),
//   T - T0 = (2 q / k) sqrt(a t / pi) exp(-x^2 / (4 a t)) - (q x / k) erfc(x / (2 sqrt(a t))),
// within 6 % and 3.2 % of the surface rise at 0.25 and 0.125 mm (8 x 8 and 16 x 16 particles
// on the face), the error falling at least 1.5x. Measured 4.74 % and 2.56 %, in the end layer:
// the flux heats the end particle, whose centre lies half a spacing inside, the first-order
// error of the tools' contact (test_thermal_contact's bar on a tool: 3.1 % and 1.6 %). Without
// `facing`, the end set's surface particles also take the flux through the side faces of its
// rim, one cell high: q (A + P s) t, P the perimeter, 1.5x and 1.25x the face's heat.
TEST(ThermalFlux, FluxOnOneFaceFollowsTheSemiInfiniteSolution) {
  const Real L = 10e-3, side = 2e-3, q = 1e6, t = 0.2;
  const Real k = 50, alpha = k / (7800 * 500.0);
  const Real rise = 2 * q / k * std::sqrt(alpha * t / std::numbers::pi);
  const std::string bar = "{type: box, min: [0, 0, 0], max: [2.0e-3, 2.0e-3, 10.0e-3]}";
  const Real spacings[] = {0.25e-3, 0.125e-3};
  Real errors[2], nearFace[2];
  for (int r = 0; r < 2; ++r) {
    const Real dr = spacings[r];
    SteelBody faced(bar, "[{type: flux, set: end, value: 1.0e+6, facing: [0, 0, 1]}]", dr, L);
    SteelBody unfaced(bar, "[{type: flux, set: end, value: 1.0e+6}]", dr, L);
    const int windows = 4;
    for (int w = 0; w < windows; ++w) {
      faced.thermal->advance(faced.scene, w * t / windows, t / windows);
      unfaced.thermal->advance(unfaced.scene, w * t / windows, t / windows);
    }
    const Real face = side * side, rim = 4 * side * dr;
    const Real heat = faced.meanAndHeat().second, heatUnfaced = unfaced.meanAndHeat().second;
    EXPECT_NEAR(heat, q * face * t, 1e-9 * q * face * t);
    EXPECT_NEAR(faced.conditionHeat(0), q * face * t, 1e-9 * q * face * t);  // as reported
    EXPECT_NEAR(heatUnfaced, q * (face + rim) * t, 1e-9 * q * face * t);
    const Body& body = *faced.scene.bodies[0];
    const auto& T = *body.fields.find<Real>("temperature");
    errors[r] = nearFace[r] = 0;
    Real where = 0;
    for (std::size_t i = 0; i < body.size(); ++i) {
      const Real x = L - body.X()[i].z(), s = 2 * std::sqrt(alpha * t);
      const Real exact = rise * std::exp(-x * x / (s * s)) - q * x / k * std::erfc(x / s);
      const Real e = std::abs(T[i] - 600.0 - exact) / rise;
      if (e > errors[r]) where = x;
      errors[r] = std::max(errors[r], e);
      if (x < dr) nearFace[r] = std::max(nearFace[r], e);
    }
    std::printf("flux on a bar's end at %.3f mm: %.6f J with facing, q A t %.6f J; %.6f J "
                "without, q (A + P s) t %.6f J; largest error %.3e of the surface rise %.2f K "
                "(at x = %.3f mm), %.3e next to the face\n",
                dr * 1e3, heat, q * face * t, heatUnfaced, q * (face + rim) * t, errors[r],
                rise, where * 1e3, nearFace[r]);
  }
  EXPECT_LT(errors[0], 0.06);
  EXPECT_LT(errors[1], 0.032);
  EXPECT_GT(errors[0] / errors[1], 1.5);
}

// Requirement: a cube (10 mm at 1 mm, k 400 W/(m K): Bi = 4 eps sigma T^3 (L/6) / k <= 2.6e-3)
// radiating to surroundings at Ta follows the lumped solution of
// rho c V dT/dt = -eps sigma A (T^4 - Ta^4), whose time from T0 to T is
//   t = rho c V / (eps sigma A) [G(T0) - G(T)],
//   G(T) = (ln(|T - Ta| / (T + Ta)) - 2 atan(T / Ta)) / (4 Ta^3)
// (the antiderivative of 1 / (T^4 - Ta^4) on either side of Ta).
// - Cooling from 1000 K to Ta = 300 K for 200 s (to 583.5 K): the tangent at each window's
//   start, second order in the window's temperature change. Within 0.45 % and 0.12 % of the
//   drop in 10 and 20 windows and falling at least 3x; measured 0.336 % and 0.082 % (4.1x),
//   and 0.025 % in 40 windows, where the lumped model's Bi and the tolerances begin to show.
// - Heating from 300 K in Ta = 1500 K for 20 s (to 969.2 K): the chord to Ta, first order, and
//   never above Ta. Within 3.5 % and 1.8 % of the rise in 10 and 20 windows and falling at
//   least 1.7x; measured 2.66 % and 1.36 % (1.96x), both below the lumped solution. The
//   tangent overshot Ta in a single window of 40 s.
TEST(ThermalRadiation, CubeMatchesTheLumpedSolutionCoolingAndHeating) {
  const Real L = 0.01, rho = 7800, c = 500, eps = 0.8;
  const Real sigma = ThermalBoundaryCondition::kStefanBoltzmann;
  const Real scale = rho * c * L * L * L / (eps * sigma * 6 * L * L);  // s K^3
  struct Run { Real T0, Ta, tEnd, bound[2], falls; };
  const Run runs[] = {{1000, 300, 200, {4.5e-3, 1.2e-3}, 3.0},
                      {300, 1500, 20, {0.035, 0.018}, 1.7}};
  for (const Run& run : runs) {
    const Real Ta = run.Ta;
    auto G = [&](Real T) {
      return (std::log(std::abs(T - Ta) / (T + Ta)) - 2 * std::atan(T / Ta)) / (4 * Ta * Ta * Ta);
    };
    // t(T) is monotone between T0 and Ta: bisect for t(T) = tEnd.
    Real near = run.T0, far = Ta;
    for (int it = 0; it < 200; ++it) {
      const Real mid = 0.5 * (near + far);
      (scale * (G(run.T0) - G(mid)) < run.tEnd ? near : far) = mid;
    }
    const Real exact = 0.5 * (near + far);
    const int windows[] = {10, 20};
    Real errors[2];
    for (int r = 0; r < 2; ++r) {
      SteelBody cube("{type: box, min: [0, 0, 0], max: [0.01, 0.01, 0.01]}",
                     "[{type: radiation, emissivity: 0.8, ambient: " + std::to_string(Ta) + "}]",
                     1e-3, 0.0, run.T0, 400.0);
      Real hottest = 0;
      for (int w = 0; w < windows[r]; ++w) {
        cube.thermal->advance(cube.scene, w * run.tEnd / windows[r], run.tEnd / windows[r]);
        const auto& T = *cube.scene.bodies[0]->fields.find<Real>("temperature");
        hottest = std::max(hottest, *std::max_element(T.begin(), T.end()));
      }
      const Real mean = cube.meanAndHeat().first;
      errors[r] = std::abs(mean - exact) / std::abs(run.T0 - exact);
      std::printf("radiation from %.0f K to %.0f K, %d windows: mean %.4f K after %.0f s, lumped "
                  "%.4f K (%.3e of the change), hottest %.2f K\n", run.T0, Ta, windows[r], mean,
                  run.tEnd, exact, errors[r], hottest);
      EXPECT_LT(errors[r], run.bound[r]);
      EXPECT_LE(hottest, std::max(run.T0, Ta) * (1 + 1e-9));
      // The heat the radiation reports: the lumped solution's M c (T - T0), within the same
      // fraction of the change, since it closes the balance with the heat content.
      const Real lumped = cube.mass() * c * (exact - run.T0), heat = cube.conditionHeat(0);
      EXPECT_NEAR(heat, lumped, run.bound[r] * std::abs(lumped));
      EXPECT_NEAR(heat, cube.meanAndHeat().second, 1e-10 * std::abs(lumped));
    }
    EXPECT_GT(errors[0] / errors[1], run.falls);
  }
}

}  // namespace
}  // namespace tlsph
