// Verification: heat conduction across contacts, between two thermal bodies (thermal boundary
// condition body_contact, physics/thermal/body_conductance.hpp) and to a rigid tool at a fixed
// temperature (contact), against
// - the lumped solutions of two blocks exchanging heat through a contact conductance h (the
//   difference of their mean temperatures decays as exp(-h A (1/C_1 + 1/C_2) t)) and of a block
//   on a tool (T - T_tool decays as exp(-h A t / C)), valid at small Biot number (Incropera,
//   §5.2);
// - the exact solution of two semi-infinite solids brought into perfect contact: the interface
//   takes T_s = (e_1 T_1 + e_2 T_2) / (e_1 + e_2) at once, e = sqrt(k rho c) the effusivity,
//   and each side is T_s + (T_k - T_s) erf(|x| / (2 sqrt(alpha_k t))) (Carslaw and Jaeger,
//   §2.15; Incropera, eq. 5.63), and against a tool held at T_s (the same with e_tool infinite);
// - the conservation of heat: the exchange between bodies moves heat and makes none.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>
#include <vector>

#include "framework/body.hpp"
#include "framework/geometry.hpp"
#include "framework/scene.hpp"
#include "framework/tool.hpp"
#include "physics/thermal/thermal_module.hpp"

namespace tlsph {
namespace {

Input yaml(const std::string& text, const std::string& path = "test") {
  return Input(YAML::Load(text), std::make_shared<InputSource>(InputSource{"<test>", {}, {}}),
               path);
}

struct Solid {
  Real rho, c, k;
  std::string yaml(const std::string& name) const {
    char s[200];
    std::snprintf(s, sizeof s,
                  "{name: %s, density: %.17g, thermal: {conductivity: %.17g, specific_heat: "
                  "%.17g}}",
                  name.c_str(), rho, k, c);
    return s;
  }
};

// A body of the geometry `g` (a YAML map) at spacing dr and temperature T0.
void addBody(Scene& scene, const std::string& name, const Solid& solid, const std::string& g,
             Real dr, Real T0) {
  auto geometry = GeometryRegistry::instance().create(yaml(g));
  Input material = yaml(solid.yaml(name), "material").validated(Body::materialSchema());
  scene.bodies.push_back(std::make_unique<Body>(name, geometry->fill(dr), dr, 1.2,
                                                KernelType::WendlandC2, material, T0));
  scene.bodies.back()->buildReference();
}

std::string vec(const Vec3& v) {
  std::ostringstream o;
  o.precision(17);
  o << "[" << v.x() << ", " << v.y() << ", " << v.z() << "]";
  return o.str();
}

// A box body [lo, hi] (m) at spacing dr and temperature T0.
void addBlock(Scene& scene, const std::string& name, const Solid& solid, const Vec3& lo,
              const Vec3& hi, Real dr, Real T0) {
  addBody(scene, name, solid, "{type: box, min: " + vec(lo) + ", max: " + vec(hi) + "}", dr, T0);
}

const std::vector<Real>& temperature(const Scene& scene, std::size_t b) {
  return *scene.bodies[b]->fields.find<Real>("temperature");
}

// Mass-weighted mean temperature of body b (K).
Real meanTemperature(const Scene& scene, std::size_t b) {
  const auto& T = temperature(scene, b);
  const auto& m = scene.bodies[b]->m();
  Real mT = 0.0, M = 0.0;
  for (std::size_t i = 0; i < T.size(); ++i) mT += m[i] * T[i], M += m[i];
  return mT / M;
}

std::unique_ptr<ThermalModule> thermalModule(Scene& scene, const std::string& contact) {
  auto thermal = std::make_unique<ThermalModule>(
      yaml("{integrator: {type: arkode-dirk, rtol: 1e-8, atol: 1e-8}, boundary_conditions: [" +
               contact + "]}",
           "modules.thermal")
          .validated(ThermalModule::schema()),
      scene);
  thermal->initialize(scene);
  return thermal;
}

// Condition c's entry of summary.json thermal.heat_balance.conditions, and body b's balance.
nlohmann::json heatOf(const ThermalModule& thermal, std::size_t c) {
  nlohmann::json summary;
  thermal.writeSummary(summary);
  return summary["thermal"]["heat_balance"]["conditions"][c];
}
Real residualOf(const ThermalModule& thermal, const std::string& body) {
  nlohmann::json summary;
  thermal.writeSummary(summary);
  return summary["thermal"]["heat_balance"]["bodies"][body]["residual_J"];
}

const Solid kCopper{8900.0, 385.0, 400.0};
const Solid kSteel{7800.0, 460.0, 50.0};

// Requirement: a 2 mm copper cube resting on a wider, finer copper plate (4 x 4 x 1 mm) at 100 K
// less exchanges heat as the lumped model says, through the contact area of the cube's face,
// to 1 % of the temperature difference over 0.9 time constants.
// Bi = h L / k = 2000 * 2e-3 / 400 = 0.01 (cube) and 0.005 (plate), so the lumped rate is within
// about Bi/3 of the exact first mode's (0.3 %). The lattices do not match (0.25 mm on 0.125 mm)
// and the plate reaches beyond the face: the area of the pairs (body_conductance.hpp) must be
// the face's, 4 mm^2, to 0.5 %. Measured: the area is the face's to 1e-15, the difference within
// 0.48 % of the lumped one; the heat content drifts by 2e-13. (With the raw kernel-gradient
// normals of the face particles next to the rims, tilted by a few hundredths, instead of their
// cube face's, the area was 0.34 % low and the difference 0.79 % off.)
TEST(ThermalBodyContact, LumpedBlocksExchangeHeatThroughTheConductance) {
  const Real h = 2000.0, T1 = 400.0, T2 = 300.0;
  Scene scene;
  addBlock(scene, "cube", kCopper, Vec3(0, 0, 0), Vec3(2e-3, 2e-3, 2e-3), 0.25e-3, T1);
  addBlock(scene, "plate", kCopper, Vec3(-1e-3, -1e-3, -1e-3), Vec3(3e-3, 3e-3, 0), 0.125e-3, T2);
  auto thermal = thermalModule(
      scene, "{type: body_contact, body: cube, other_body: plate, conductance: 2000}");
  nlohmann::json summary;
  thermal->writeSummary(summary);
  const auto& contact = summary["thermal"]["body_contacts"][0];
  const Real area = contact["area_m2"];
  std::printf("contact: %d pairs, area %.6e m^2 (face 4e-6)\n", int(contact["pairs"]), area);
  EXPECT_NEAR(area, 4e-6, 0.005 * 4e-6);

  Real C1 = 0.0, C2 = 0.0;  // J/K
  for (Real m : scene.bodies[0]->m()) C1 += m * kCopper.c;
  for (Real m : scene.bodies[1]->m()) C2 += m * kCopper.c;
  const Real rate = h * 4e-6 * (1.0 / C1 + 1.0 / C2);  // 1/s, with the face's exact area
  const Real heat0 = thermal->heatContent();
  const int windows = 10;
  const Real end = 0.9 / rate, window = end / windows;
  Real worst = 0.0, worstHeat = 0.0;
  for (int w = 0; w < windows; ++w) {
    thermal->advance(scene, w * window, window);
    const Real t = (w + 1) * window;
    const Real dT = meanTemperature(scene, 0) - meanTemperature(scene, 1);
    const Real lumped = (T1 - T2) * std::exp(-rate * t);
    worst = std::max(worst, std::abs(dT - lumped) / lumped);
    worstHeat = std::max(worstHeat, std::abs(thermal->heatContent() - heat0) / heat0);
    std::printf("t %.4f s: difference %.5f K, lumped %.5f K\n", t, dT, lumped);
  }
  std::printf("largest deviation from the lumped solution %.3e of it; heat content drift %.2e\n",
              worst, worstHeat);
  EXPECT_LT(worst, 0.01);
  // Conservation: sum m c T moves only by the integrator's error (rtol 1e-8 of 1e4 J).
  EXPECT_LT(worstHeat, 1e-9);
  // The heat the contact reports into the cube: the lumped exchange, -C1 C2 / (C1 + C2)
  // (T1 - T2) (1 - exp(-rate t)), within the same 1 % (measured 0.33 %); each body's balance
  // closed (the plate's enthalpy against the heat into it).
  const nlohmann::json contactHeat = heatOf(*thermal, 0);
  const Real intoCube = contactHeat["heat_J"], intoPlate = contactHeat["other_heat_J"];
  const Real lumpedHeat = -C1 * C2 / (C1 + C2) * (T1 - T2) * (1.0 - std::exp(-rate * end));
  std::printf("heat into the cube %.6f J, into the plate %.6f J, lumped %.6f J (%+.3f %%)\n",
              intoCube, intoPlate, lumpedHeat, 100 * (intoCube / lumpedHeat - 1));
  EXPECT_NEAR(intoCube, lumpedHeat, 0.01 * std::abs(lumpedHeat));
  EXPECT_LT(std::abs(residualOf(*thermal, "cube")), 1e-11 * std::abs(lumpedHeat));
  EXPECT_LT(std::abs(residualOf(*thermal, "plate")), 1e-11 * std::abs(lumpedHeat));
}

// Requirement: the contact area does not depend on how the bodies' lattices are oriented, and
// lifted faces stop conducting. A cylinder (R 3 mm, 2 mm long) standing on a coaxial disk (R
// 5 mm), spacing 0.5 mm, both filled along their axis, tilted 0 and 20 degrees: the same area
// to 1e-9 (rotation invariance), within 1.5 % of pi R^2 (the lattice's staircase rim: measured
// 1.05 % low), and no pairs once the cylinder is lifted 5 % of a spacing along the axis.
// Before the face normals came from the lattice neighbours (94ca53c snapped them to the
// coordinate axes), 20 degrees gave 3.6 % less area and kept the whole area lifted 8 %.
TEST(ThermalBodyContact, ContactAreaDoesNotDependOnTheLatticeOrientation) {
  const Real kPi = 3.14159265358979323846, dr = 0.5e-3, R = 3e-3, H = 2e-3;
  auto contact = [&](Real degrees, Real lift) {
    const Real t = degrees * kPi / 180.0;
    const Vec3 axis(0.0, std::sin(t), std::cos(t));
    Scene scene;
    auto cylinder = [&](const Vec3& base, Real radius) {
      return "{type: cylinder, base: " + vec(base) + ", axis: " + vec(axis) +
             ", radius: " + std::to_string(radius) + ", length: " + std::to_string(H) + "}";
    };
    addBody(scene, "upper", kCopper, cylinder((H + lift) * axis, R), dr, 400.0);
    addBody(scene, "lower", kCopper, cylinder(Vec3::Zero(), 5e-3), dr, 300.0);
    auto thermal = thermalModule(
        scene, "{type: body_contact, body: upper, other_body: lower, conductance: 1e4}");
    nlohmann::json summary;
    thermal->writeSummary(summary);
    return summary["thermal"]["body_contacts"][0]["area_m2"].get<Real>();
  };
  const Real aligned = contact(0.0, 0.0), tilted = contact(20.0, 0.0);
  std::printf("cylinder on a disk: area %.6e m^2 aligned, %.6e tilted 20 degrees (pi R^2 %.6e)\n",
              aligned, tilted, kPi * R * R);
  EXPECT_NEAR(tilted, aligned, 1e-9 * aligned);
  EXPECT_NEAR(aligned, kPi * R * R, 0.015 * kPi * R * R);
  EXPECT_EQ(contact(0.0, 0.05 * dr), 0.0);
  EXPECT_EQ(contact(20.0, 0.05 * dr), 0.0);
}

// Requirement: a steel bar and a copper bar, end to end, 100 K apart, with a conductance far
// above the bars' own (h = 1e8 W/(m^2 K) against k / sqrt(alpha t), about 1e4): the layers
// next to the interface follow the exact profile through the effusivity-weighted temperature
// to 1 % of the difference at 0.25 mm and 0.5 % at 0.125 mm, and the whole bars to 2.5 % and
// 1.3 %, the error falling at least 1.5x with the spacing.
// Measured: next to the interface 0.73 % and 0.35 %; overall 1.96 % and 1.02 %, in the second
// steel layer from the interface. That is the first-order error of a conduction operator cut by
// a free surface, which the contact inherits: a single continuous steel bar with the same kind
// of step (no surface at x = 0) misses its erf profile by 0.15 %, two steel bars in this contact
// by 1.55 %, and a single bar heated through its end layer by a known source (no contact)
// missed its exact profile by 2.1 % and 1.1 % of the rise at the same spacings.
// Without the
// half-particle resistances in series with 1/h: 2.2 % and 1.1 % next to the interface, 4.6 % and
// 2.3 % overall. With a facing test n_i . n_j < 0, which lost the rims' and corners' pairs (all
// but the 2 x 2 middle of a 4 x 4 end), 6.7 % overall at 0.25 mm.
// At t = 0.2 s the copper's diffusion length is 4.8 mm and the bars are 20 mm long, so their
// far ends are still at the initial temperatures to erfc(2.1) = 0.3 % of the difference.
TEST(ThermalBodyContact, BarsInPerfectContactMeetAtTheEffusivityWeightedTemperature) {
  const Real T1 = 500.0, T2 = 400.0, end = 0.2, L = 20e-3, w = 1e-3;
  const Real e1 = std::sqrt(kSteel.k * kSteel.rho * kSteel.c);
  const Real e2 = std::sqrt(kCopper.k * kCopper.rho * kCopper.c);
  const Real Ts = (e1 * T1 + e2 * T2) / (e1 + e2);
  const Real a1 = kSteel.k / (kSteel.rho * kSteel.c), a2 = kCopper.k / (kCopper.rho * kCopper.c);
  Real previous = 0.0;
  for (const Real dr : {0.25e-3, 0.125e-3}) {
    Scene scene;
    addBlock(scene, "steel", kSteel, Vec3(-L, 0, 0), Vec3(0, w, w), dr, T1);
    addBlock(scene, "copper", kCopper, Vec3(0, 0, 0), Vec3(L, w, w), dr, T2);
    auto thermal = thermalModule(
        scene, "{type: body_contact, body: steel, other_body: copper, conductance: 1e8}");
    const Real heat0 = thermal->heatContent();
    const int windows = 20;
    for (int k = 0; k < windows; ++k) thermal->advance(scene, k * end / windows, end / windows);
    Real worst = 0.0, worstX = 0.0, interface = 0.0;  // interface: the layers next to it
    for (std::size_t b = 0; b < 2; ++b) {
      const Real T0 = b == 0 ? T1 : T2, alpha = b == 0 ? a1 : a2;
      const auto& T = temperature(scene, b);
      const auto& X = scene.bodies[b]->X();
      for (std::size_t i = 0; i < T.size(); ++i) {
        const Real exact =
            Ts + (T0 - Ts) * std::erf(std::abs(X[i].x()) / (2 * std::sqrt(alpha * end)));
        const Real e = std::abs(T[i] - exact) / (T1 - T2);
        if (e > worst) worst = e, worstX = X[i].x();
        if (std::abs(X[i].x()) < dr) interface = std::max(interface, e);
      }
    }
    std::printf("spacing %.3f mm: largest error %.3e of the difference (at x = %.3f mm), "
                "%.3e next to the interface (%.3f K); heat drift %.2e\n",
                dr * 1e3, worst, worstX * 1e3, interface, Ts,
                std::abs(thermal->heatContent() - heat0) / heat0);
    EXPECT_LT(interface, dr > 0.2e-3 ? 0.01 : 0.005) << "spacing " << dr;
    EXPECT_LT(worst, dr > 0.2e-3 ? 0.025 : 0.013) << "spacing " << dr;
    if (previous > 0.0) EXPECT_LT(worst, previous / 1.5) << "the error must fall with the spacing";
    previous = worst;
    EXPECT_LT(std::abs(thermal->heatContent() - heat0) / heat0, 1e-9);
  }
}

// A plane tool `name` at T_tool through `point` with outward normal `normal`.
void addPlane(Scene& scene, const std::string& name, const Vec3& point, const Vec3& normal,
              Real Ttool) {
  std::ostringstream t;
  t.precision(17);
  t << "{type: plane, name: " << name << ", point: [" << point.x() << ", " << point.y() << ", "
    << point.z() << "], normal: [" << normal.x() << ", " << normal.y() << ", " << normal.z()
    << "], temperature: " << Ttool << "}";
  scene.tools.push_back(ToolRegistry::instance().create(yaml(t.str(), "tools[0]")));
}

// Requirement: a 2 mm copper cube resting on a chill plate (a plane tool at 300 K) cools as the
// lumped model says through its face's area, to 1 % of T - T_tool over 0.9 time constants
// (Bi = 0.01 as above, so the lumped rate is within about 0.3 % of the exact one).
// Measured: 0.28 %. The face's rim particles expose two or three cube faces each; the contact
// takes one (their patch): with all exposed faces, as before, the area was 1.5x the face's
// (96 of 64 particle faces) and T - T_tool missed the lumped solution by 36 %.
TEST(ThermalToolContact, LumpedBlockCoolsOnAChillPlate) {
  const Real h = 2000.0, T0 = 600.0, Ttool = 300.0, dr = 0.25e-3;
  Scene scene;
  addBlock(scene, "cube", kCopper, Vec3(0, 0, 0), Vec3(2e-3, 2e-3, 2e-3), dr, T0);
  addPlane(scene, "chill", Vec3(0, 0, 0), Vec3(0, 0, 1), Ttool);
  auto thermal = thermalModule(scene, "{type: contact, tool: chill, conductance: 2000, gap: " +
                                          std::to_string(0.6 * dr) + "}");
  Real C = 0.0;  // J/K
  for (Real m : scene.bodies[0]->m()) C += m * kCopper.c;
  const Real rate = h * 4e-6 / C;  // 1/s, with the face's exact area
  const int windows = 10;
  const Real end = 0.9 / rate, window = end / windows;
  Real worst = 0.0;
  for (int w = 0; w < windows; ++w) {
    thermal->advance(scene, w * window, window);
    const Real lumped = (T0 - Ttool) * std::exp(-rate * (w + 1) * window);
    worst = std::max(worst, std::abs(meanTemperature(scene, 0) - Ttool - lumped) / lumped);
  }
  std::printf("chill plate: largest deviation from the lumped solution %.3e of it\n", worst);
  EXPECT_LT(worst, 0.01);
  // The heat the contact reports: C (T(t) - T0) of the lumped solution, within the same 1 %
  // (measured 0.19 %).
  const Real heat = heatOf(*thermal, 0)["heat_J"];
  const Real lumped = -C * (T0 - Ttool) * (1.0 - std::exp(-rate * end));
  std::printf("chill plate: contact heat %.6f J, lumped %.6f J (%+.3f %%)\n", heat, lumped,
              100 * (heat / lumped - 1));
  EXPECT_NEAR(heat, lumped, 0.01 * std::abs(lumped));
  EXPECT_LT(std::abs(residualOf(*thermal, "cube")), 1e-11 * std::abs(lumped));
}

// Requirement: a steel bar whose end touches a tool held at 400 K, with a conductance far above
// the bar's own (h = 1e8), follows the semi-infinite solid's erf profile from T_tool at its
// face: the layer next to the tool to 1 % of T0 - T_tool at 0.25 mm and 0.5 % at 0.125 mm, the
// whole bar to 3.5 % and 1.8 %, the error falling at least 1.5x with the spacing.
// Measured: next to the tool 0.56 % and 0.26 %, overall 3.10 % and 1.61 % (the surface layer's
// first-order error of the steel-copper bars, there 1.96 % and 1.02 % of a difference of which
// the steel took 73 %, here all of it). Before the half-particle resistance and the one-face
// patch, with h a (T_tool - T) over all exposed faces: 4.2 % and 2.1 % next to the tool, 7.5 %
// and 3.8 % overall. The heat the contact reports is the semi-infinite solid's 2 k (T0 -
// T_tool) A sqrt(t / (pi alpha)) to the same first order (below).
TEST(ThermalToolContact, BarAgainstAToolFollowsTheErfProfileFromTheFace) {
  const Real T0 = 500.0, Ttool = 400.0, end = 0.2, L = 10e-3, w = 1e-3;
  const Real alpha = kSteel.k / (kSteel.rho * kSteel.c);
  Real previous = 0.0;
  std::vector<Real> heatErrors;
  for (const Real dr : {0.25e-3, 0.125e-3}) {
    Scene scene;
    addBlock(scene, "bar", kSteel, Vec3(0, 0, 0), Vec3(L, w, w), dr, T0);
    addPlane(scene, "wall", Vec3(0, 0, 0), Vec3(1, 0, 0), Ttool);
    auto thermal = thermalModule(scene, "{type: contact, tool: wall, conductance: 1e8, gap: " +
                                            std::to_string(0.6 * dr) + "}");
    const int windows = 20;
    for (int k = 0; k < windows; ++k) thermal->advance(scene, k * end / windows, end / windows);
    const auto& T = temperature(scene, 0);
    const auto& X = scene.bodies[0]->X();
    Real worst = 0.0, face = 0.0;
    for (std::size_t i = 0; i < T.size(); ++i) {
      const Real exact =
          Ttool + (T0 - Ttool) * std::erf(X[i].x() / (2 * std::sqrt(alpha * end)));
      const Real e = std::abs(T[i] - exact) / (T0 - Ttool);
      worst = std::max(worst, e);
      if (X[i].x() < dr) face = std::max(face, e);
    }
    // The heat through the contact against the semi-infinite solid's, 2 k (T0 - T_tool) A
    // sqrt(t / (pi alpha)) out of the end face A.
    const Real heat = heatOf(*thermal, 0)["heat_J"];
    const Real exactHeat =
        -2.0 * kSteel.k * (T0 - Ttool) * w * w * std::sqrt(end / (std::numbers::pi * alpha));
    heatErrors.push_back(std::abs(heat / exactHeat - 1));
    std::printf("bar on a tool, spacing %.3f mm: largest error %.3e, %.3e next to the tool; "
                "contact heat %.6f J, semi-infinite %.6f J (%.3e)\n",
                dr * 1e3, worst, face, heat, exactHeat, heatErrors.back());
    EXPECT_LT(std::abs(residualOf(*thermal, "bar")), 1e-11 * std::abs(exactHeat));
    EXPECT_LT(face, dr > 0.2e-3 ? 0.01 : 0.005) << "spacing " << dr;
    EXPECT_LT(worst, dr > 0.2e-3 ? 0.035 : 0.018) << "spacing " << dr;
    if (previous > 0.0) EXPECT_LT(worst, previous / 1.5) << "the error must fall with the spacing";
    previous = worst;
  }
  // The contact's heat against the semi-infinite solid's: measured 3.37 % and 1.87 % above it,
  // first order as the profile (the end layer's), asserted 4.5 % and 2.4 % and falling 1.5x.
  EXPECT_LT(heatErrors[0], 0.045);
  EXPECT_LT(heatErrors[1], 0.024);
  EXPECT_LT(heatErrors[1], heatErrors[0] / 1.5);
}

}  // namespace
}  // namespace tlsph
