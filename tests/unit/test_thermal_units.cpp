// Unit tests of the thermal module's parts: surface detection, material tables, conservation,
// the Jacobian's symmetry, forward Euler's instability report, the registries.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>

#include <Eigen/Eigenvalues>

#include "framework/body.hpp"
#include "framework/geometry.hpp"
#include "framework/scene.hpp"
#include "framework/surface.hpp"
#include "physics/thermal/thermal_material.hpp"
#include "physics/thermal/thermal_module.hpp"

namespace tlsph {
namespace {

Input yaml(const std::string& text, const std::string& path = "test") {
  return Input(YAML::Load(text), std::make_shared<InputSource>(InputSource{"<test>", {}, {}}),
               path);
}

// A box of nx x ny x nz particles of spacing dr (steel-like thermal data).
std::unique_ptr<Body> box(int nx, int ny, int nz, Real dr, const std::string& thermal =
                              "{conductivity: 50, specific_heat: 500}",
                          const std::string& name = "block") {
  auto geometry = GeometryRegistry::instance().create(yaml(
      "{type: box, min: [0, 0, 0], max: [" + std::to_string(nx * dr) + ", " +
      std::to_string(ny * dr) + ", " + std::to_string(nz * dr) + "]}"));
  Input material = yaml("{name: steel, density: 7800, thermal: " + thermal + "}", "material")
                       .validated(Body::materialSchema());
  auto body = std::make_unique<Body>(name, geometry->fill(dr), dr, 1.2,
                                     KernelType::WendlandC2, material, 300.0);
  body->buildReference();
  return body;
}

// Requirement: surface particles and areas are found automatically. Reference: the exact
// area 2(ab + bc + ca) of the box; on a lattice-aligned box the exposed-face count is exact
// (faces, edges, corners), so the tolerance is 1e-9 relative. Normals: within 0.1 (6 deg) of
// the face / edge / corner normal: next to an edge the kernel deficiency tilts them by ~0.03.
TEST(ThermalSurface, BoxAreaAndNormals) {
  const Real dr = 1e-3;
  const int n[3] = {10, 8, 6};
  auto body = box(n[0], n[1], n[2], dr);
  const SurfaceParticles s = SurfaceParticles::detect(*body);
  const Real a = n[0] * dr, b = n[1] * dr, c = n[2] * dr;
  const Real exact = 2 * (a * b + b * c + c * a);
  EXPECT_NEAR(s.totalArea(), exact, 1e-9 * exact);
  // Exactly the outer layer: all particles minus the interior block.
  EXPECT_EQ(s.indices.size(), static_cast<std::size_t>(10 * 8 * 6 - 8 * 6 * 4));
  for (Index i : s.indices) {
    const Vec3 X = body->X()[i] / dr;  // cell centres at k + 0.5
    Vec3 expected = Vec3::Zero();
    for (int d = 0; d < 3; ++d) {
      if (X[d] < 1.0) expected[d] = -1.0;
      if (X[d] > n[d] - 1.0) expected[d] = 1.0;
    }
    EXPECT_LT((s.normal[i] - expected.normalized()).norm(), 0.1) << "particle " << i;
  }
}

// Requirement: conductivity and heat capacity tables over temperature; the schema rejects
// inconsistent input with a message naming the key.
TEST(ThermalMaterial, TablesAndValidation) {
  ThermalMaterial m(yaml("{conductivity_table: {temperature: [300, 500], value: [50, 30]},"
                         " specific_heat: 460, taylor_quinney: 0.85}")
                        .validated(ThermalMaterial::schema()));
  EXPECT_DOUBLE_EQ(m.conductivity(200), 50);  // constant beyond the ends
  EXPECT_DOUBLE_EQ(m.conductivity(400), 40);  // linear between
  EXPECT_DOUBLE_EQ(m.conductivity(900), 30);
  EXPECT_DOUBLE_EQ(m.specificHeat(1000), 460);
  EXPECT_DOUBLE_EQ(m.taylorQuinney(), 0.85);
  EXPECT_FALSE(m.constantProperties());
  auto make = [](const std::string& text) {
    ThermalMaterial(yaml(text).validated(ThermalMaterial::schema()));
  };
  EXPECT_THROW(make("{conductivity: 50}"), InputError);  // no specific heat
  EXPECT_THROW(make("{conductivity: 50, conductivity_table: {temperature: [1], value: [2]},"
                    " specific_heat: 1}"),
               InputError);
  EXPECT_THROW(make("{conductivity_table: {temperature: [500, 300], value: [1, 2]},"
                    " specific_heat: 1}"),
               InputError);
  EXPECT_THROW(make("{conductivity: -1, specific_heat: 1}"), InputError);
  EXPECT_NE(HelpIndex::instance().find("thermal-material"), nullptr);
}

// Requirement: integrators registered by name in their own registry (thermal-integrator).
TEST(ThermalIntegrators, Registered) {
  for (const char* name : {"arkode-erk", "arkode-dirk", "arkode-imex", "forward-euler"})
    EXPECT_TRUE(ThermalIntegratorRegistry::instance().contains(name)) << name;
  EXPECT_THROW(ThermalIntegratorRegistry::instance().create(yaml("{type: rk4}")), InputError);
  EXPECT_THROW(ThermalIntegratorRegistry::instance().create(
                   yaml("{type: arkode-erk, table: NOT_A_TABLE}")),
               InputError);
}

std::unique_ptr<ThermalModule> module(Scene& scene, const std::string& text) {
  auto m = std::make_unique<ThermalModule>(
      yaml(text, "modules.thermal").validated(ThermalModule::schema()), scene);
  m->initialize(scene);
  return m;
}

void randomTemperatures(Body& body, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<Real> u(300.0, 600.0);
  for (Real& T : *body.fields.find<Real>("temperature")) T = u(gen);
}

// (J e_i)_i: J's diagonal entry i probed with a unit vector, a reference independent of the
// diagonal's own evaluation. e is all zero on entry and on return; Je is scratch.
Real probedDiagonal(ThermalRhs& rhs, const std::vector<Real>& T, std::size_t i,
                    std::vector<Real>& e, std::vector<Real>& Je) {
  e[i] = 1.0;
  rhs.jacobianTimes(0, T.data(), e.data(), Je.data());
  e[i] = 0.0;
  return Je[i];
}

// Requirement: total heat conserved to round-off with adiabatic boundaries. The operator is
// -A T with A symmetric and A 1 = 0 (conduction_operator.hpp), so sum_i Q_i = 0 and
// sum_i C_i T_i changes only by round-off: 1e-12 relative over many steps, for an implicit
// and an explicit integrator.
TEST(ThermalConservation, AdiabaticHeatConserved) {
  for (const char* integrator : {"{type: arkode-dirk}", "{type: forward-euler}"}) {
    Scene scene;
    scene.bodies.push_back(box(8, 7, 6, 1e-3));
    auto thermal = module(scene, std::string("{integrator: ") + integrator + "}");
    randomTemperatures(*scene.bodies[0], 7);
    const Real before = thermal->heatContent();
    for (int w = 0; w < 5; ++w) thermal->advance(scene, w * 0.05, 0.05);
    const Real after = thermal->heatContent();
    EXPECT_NEAR(after, before, 1e-12 * before) << integrator;
    // ... and it did conduct: the spread fell.
    const auto& T = *scene.bodies[0]->fields.find<Real>("temperature");
    const auto [lo, hi] = std::minmax_element(T.begin(), T.end());
    EXPECT_LT(*hi - *lo, 150.0) << integrator;
  }
}

// Requirement: PCG needs a symmetric operator: J is symmetric in the C inner product,
// <u, C J v> = <v, C J u> (with prescribed rows and columns dropped), J v matches a finite
// difference of g, and the diagonal is J's. Reference: the definitions; tolerances round-off
// (1e-12 relative) and the FD truncation (1e-6 relative, g is affine so FD is exact up to
// round-off amplified by 1/eps).
// A 6^3 box of 1 mm spacing with its x = 0 layer held at 500 K and convection (h = 1000
// W/(m^2 K)) on every surface; `left` receives the held particles.
std::unique_ptr<ThermalModule> heldAndConvectingBox(Scene& scene, std::vector<Index>& left) {
  scene.bodies.push_back(box(6, 6, 6, 1e-3));
  Body& body = *scene.bodies[0];
  for (Index i = 0; i < static_cast<Index>(body.size()); ++i)
    if (body.X()[i].x() < 1e-3) left.push_back(i);
  body.addSet("left", left);
  return module(scene,
                "{boundary_conditions: [{type: temperature, set: left, value: 500},"
                " {type: convection, h: 1000, ambient: 290}]}");
}

TEST(ThermalJacobian, SymmetricInCapacityInnerProductAndExact) {
  Scene scene;
  std::vector<Index> left;
  auto thermal = heldAndConvectingBox(scene, left);
  const std::size_t n = thermal->size();
  std::mt19937 gen(3);
  std::uniform_real_distribution<Real> u(-1.0, 1.0);
  std::vector<Real> T(n), a(n), b(n), Ja(n), Jb(n), C(n), g0(n), g1(n), diag(n);
  for (auto& x : T) x = 400 + 50 * u(gen);
  for (std::size_t i = 0; i < n; ++i) {
    a[i] = u(gen);
    b[i] = u(gen);
  }
  for (Index i : left) a[i] = b[i] = 0.0;  // Newton corrections vanish on prescribed rows
  thermal->capacity(T.data(), C.data());
  thermal->jacobianTimes(0, T.data(), a.data(), Ja.data());
  thermal->jacobianTimes(0, T.data(), b.data(), Jb.data());
  Real ab = 0, ba = 0, norm = 0;
  for (std::size_t i = 0; i < n; ++i) {
    ab += b[i] * C[i] * Ja[i];
    ba += a[i] * C[i] * Jb[i];
    norm += std::abs(b[i] * C[i] * Ja[i]);
  }
  EXPECT_NEAR(ab, ba, 1e-12 * norm);
  // Finite difference of g along a.
  const Real eps = 1e-3;
  std::vector<Real> Tp(T);
  for (std::size_t i = 0; i < n; ++i) Tp[i] += eps * a[i];
  thermal->rhs(0, T.data(), g0.data());
  thermal->rhs(0, Tp.data(), g1.data());
  Real maxJ = 0;
  for (Real v : Ja) maxJ = std::max(maxJ, std::abs(v));
  for (std::size_t i = 0; i < n; ++i)
    EXPECT_NEAR((g1[i] - g0[i]) / eps, Ja[i], 1e-6 * maxJ) << i;
  thermal->jacobianDiagonal(0, T.data(), diag.data());
  std::vector<Real> e(n, 0.0), Je(n);
  for (std::size_t k : {std::size_t{40}, std::size_t{100}, n - 1}) {
    const Real probed = probedDiagonal(*thermal, T, k, e, Je);
    EXPECT_NEAR(probed, diag[k], 1e-12 * std::abs(diag[k]) + 1e-300) << k;
  }
}

// A non-uniform deformation gradient field on `body` (declared as a mechanics module would).
void deform(Body& body) {
  auto& F = body.fields.declare<Mat3>("deformation_gradient", "test", "1", Mat3::Identity());
  for (std::size_t i = 0; i < body.size(); ++i) {
    const Vec3 X = body.X()[i] / 1e-3;
    Mat3 f = Mat3::Identity();
    f(0, 0) = 1.3 + 0.1 * std::sin(X.y());
    f(1, 1) = 0.9;
    f(0, 1) = 0.2 * std::cos(X.z());
    f(2, 0) = 0.1;
    F[i] = f;
  }
}

// Requirement: heat conserved to round-off also with temperature-dependent conductivity and a
// non-uniform (anisotropic) pulled-back conductivity K0 = J k F^-1 F^-T: sum_i Q_i = 0
// holds for any per-particle K (the operator is an exact adjoint pair plus antisymmetric pair
// terms). Tolerance: round-off, 1e-12 relative, after 5 DIRK windows; and the rate itself
// sums to 1e-12 of sum_i |Q_i|.
TEST(ThermalConservation, ConservedWithVariableConductivityAndDeformation) {
  Scene scene;
  scene.bodies.push_back(
      box(8, 7, 6, 1e-3,
          "{conductivity_table: {temperature: [300, 600], value: [60, 20]}, specific_heat: 500}"));
  deform(*scene.bodies[0]);
  auto thermal = module(scene, "{integrator: {type: arkode-dirk}}");
  randomTemperatures(*scene.bodies[0], 5);
  const Real before = thermal->heatContent();
  for (int w = 0; w < 5; ++w) thermal->advance(scene, w * 0.05, 0.05);
  EXPECT_NEAR(thermal->heatContent(), before, 1e-12 * before);
  const std::size_t n = thermal->size();
  std::vector<Real> T(*scene.bodies[0]->fields.find<Real>("temperature")), g(n), C(n);
  randomTemperatures(*scene.bodies[0], 9);
  T = *scene.bodies[0]->fields.find<Real>("temperature");
  thermal->rhs(0, T.data(), g.data());
  thermal->capacity(T.data(), C.data());
  Real sum = 0, abs = 0;
  for (std::size_t i = 0; i < n; ++i) {
    sum += C[i] * g[i];
    abs += std::abs(C[i] * g[i]);
  }
  EXPECT_LT(std::abs(sum), 1e-12 * abs);
}

// Requirement (patch test, conduction_operator.hpp): a linear field along x with the
// matching temperatures prescribed on the faces x = x0 and x = x1 is the exact steady
// solution (the sides are adiabatic: zero normal gradient), and the operator must reproduce
// it at EVERY free particle, including those within 2h of the prescribed faces (the Dirichlet
// row correction) and of the sides. Second part: a constant field is steady with a prescribed
// face, temperature-dependent conductivity and a non-uniform deformation. Reference: the
// exact steady solutions. Tolerance: round-off, 1e-10 of the rate scale k (dT/dx) dr of one
// particle (W), and 1e-9 K/s.
TEST(ThermalOperator, LinearFieldSteadyNextToPrescribedFaces) {
  const Real dr = 1e-3;
  Scene scene;
  scene.bodies.push_back(box(9, 6, 6, dr));
  Body& body = *scene.bodies[0];
  std::vector<Index> left, right;
  for (Index i = 0; i < static_cast<Index>(body.size()); ++i) {
    if (body.X()[i].x() < dr) left.push_back(i);
    if (body.X()[i].x() > 8 * dr) right.push_back(i);
  }
  body.addSet("left", left);
  body.addSet("right", right);
  const Real x0 = 0.5 * dr, x1 = 8.5 * dr, T0 = 300, T1 = 390;
  auto thermal = module(scene, "{boundary_conditions: [{type: temperature, set: left, value: " +
                                   std::to_string(T0) + "}, {type: temperature, set: right, "
                                   "value: " + std::to_string(T1) + "}]}");
  const std::size_t n = thermal->size();
  std::vector<Real> T(n), g(n), C(n);
  for (std::size_t i = 0; i < n; ++i)
    T[i] = T0 + (T1 - T0) * (body.X()[i].x() - x0) / (x1 - x0);
  thermal->rhs(0, T.data(), g.data());
  thermal->capacity(T.data(), C.data());
  const Real scale = 50.0 * (T1 - T0) / (x1 - x0) * dr;  // W
  for (std::size_t i = 0; i < n; ++i) EXPECT_NEAR(C[i] * g[i], 0.0, 1e-10 * scale) << i;
  // A constant field is steady with prescribed faces, deformation and variable conductivity.
  Scene scene2;
  scene2.bodies.push_back(
      box(9, 6, 6, dr,
          "{conductivity_table: {temperature: [300, 600], value: [60, 20]}, specific_heat: 500}"));
  scene2.bodies[0]->addSet("left", left);
  deform(*scene2.bodies[0]);
  auto thermal2 = module(scene2, "{boundary_conditions: [{type: temperature, set: left, "
                                 "value: 350}]}");
  std::vector<Real> Tc(n, 350.0);
  thermal2->rhs(0, Tc.data(), g.data());
  for (std::size_t i = 0; i < n; ++i) EXPECT_NEAR(g[i], 0.0, 1e-9) << i;
}

// Requirement: the stabilisation removes the checkerboard from the null space. On a particle
// whose three-ring is a full lattice (the rate reaches the pair terms of its neighbours'
// neighbours, which use their neighbours' gradients) the corrected gradient of (-1)^(i+j+k) vanishes, so the
// whole rate is the pair term: Q_i = c k V_i sum_j V_j w_ij (T_j - T_i), i.e. c/2 times the
// Brookshaw Laplacian 2 sum_j V_j w_ij (T_j - T_i) (conduction_operator.hpp, c = 1).
// Reference: that sum evaluated directly. Tolerance: round-off (1e-10 relative).
TEST(ThermalOperator, CheckerboardIsDampedByTheStabilisation) {
  const Real dr = 1e-3;
  Scene scene;
  scene.bodies.push_back(box(15, 15, 15, dr));
  const Body& body = *scene.bodies[0];
  auto thermal = module(scene, "{}");
  const std::size_t n = thermal->size();
  std::vector<Real> T(n), g(n), C(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 c = body.X()[i] / dr;
    const long s = std::lround(c.x() - 0.5) + std::lround(c.y() - 0.5) + std::lround(c.z() - 0.5);
    T[i] = 400.0 + ((s % 2) ? 10.0 : -10.0);
  }
  thermal->rhs(0, T.data(), g.data());
  thermal->capacity(T.data(), C.data());
  Index centre = 0;
  for (Index i = 0; i < static_cast<Index>(n); ++i)
    if ((body.X()[i] / dr - Vec3(7.5, 7.5, 7.5)).norm() < 1e-6) centre = i;
  ASSERT_LT((body.X()[centre] / dr - Vec3(7.5, 7.5, 7.5)).norm(), 1e-6);
  Real brookshaw = 0.0;
  const auto& graph = body.graph();
  for (Offset p = graph.begin(centre); p < graph.end(centre); ++p) {
    const Index j = graph.neighbours[p];
    const Real r = (body.X()[j] - body.X()[centre]).norm();
    brookshaw += body.V()[j] * (-body.kernel().derivative(r) / r) * (T[j] - T[centre]);
  }
  const Real expected = ConductionOperator::kDefaultStabilisation * 50.0 * body.V()[centre] *
                        brookshaw;
  EXPECT_NEAR(C[centre] * g[centre], expected, 1e-10 * std::abs(expected));
  EXPECT_LT(C[centre] * g[centre] * (T[centre] - 400.0), 0.0);  // towards the mean
}

// Requirement: the Jacobi preconditioner's diagonal is J's (conduction_operator.cpp derives it
// from the pair terms, with the stabilisation's second ring and the Dirichlet correction):
// every diagonal entry against a finite difference of g (constant properties: g is affine,
// so the difference is exact up to round-off amplified by 1/eps, 1e-7 relative) and, with
// temperature-dependent conductivity and a non-uniform deformation, against J e_i (1e-12).
TEST(ThermalJacobian, DiagonalMatchesFiniteDifferencesEverywhere) {
  for (int variant = 0; variant < 2; ++variant) {
    Scene scene;
    scene.bodies.push_back(variant == 0
                               ? box(6, 5, 5, 1e-3)
                               : box(6, 5, 5, 1e-3,
                                     "{conductivity_table: {temperature: [300, 600], value: "
                                     "[60, 20]}, specific_heat: 500}"));
    Body& body = *scene.bodies[0];
    std::vector<Index> left;
    for (Index i = 0; i < static_cast<Index>(body.size()); ++i)
      if (body.X()[i].x() < 1e-3) left.push_back(i);
    body.addSet("left", left);
    if (variant == 1) deform(body);
    auto thermal = module(scene,
                          "{boundary_conditions: [{type: temperature, set: left, value: 500},"
                          " {type: convection, h: 1000, ambient: 290}]}");
    const std::size_t n = thermal->size();
    std::mt19937 gen(4);
    std::uniform_real_distribution<Real> u(-1.0, 1.0);
    std::vector<Real> T(n), diag(n), g0(n), g1(n), e(n, 0.0), Je(n);
    for (auto& x : T) x = 400 + 50 * u(gen);
    thermal->jacobianDiagonal(0, T.data(), diag.data());
    thermal->rhs(0, T.data(), g0.data());
    Real worst = 0;
    for (std::size_t i = 0; i < n; ++i) worst = std::max(worst, std::abs(diag[i]));
    for (std::size_t i = 0; i < n; ++i) {
      if (diag[i] == 0.0) continue;  // prescribed
      EXPECT_LT(diag[i], 0.0) << i;
      if (variant == 0) {
        const Real eps = 1e-2;
        std::vector<Real> Tp(T);
        Tp[i] += eps;
        thermal->rhs(0, Tp.data(), g1.data());
        EXPECT_NEAR((g1[i] - g0[i]) / eps, diag[i], 1e-7 * worst) << i;
      } else {
        EXPECT_NEAR(probedDiagonal(*thermal, T, i, e, Je), diag[i], 1e-12 * worst) << i;
      }
    }
  }
}

// Requirement: the Jacobi preconditioner's diagonal (ThermalRhs::preconditionerDiagonal) is
// recomputed only when the pulled-back conductivity factors Khat = J F^-1 F^-T (or the
// conductivities) have moved by more than the module's drift, 2 %, since it was; in between
// it is the last exact one, within that drift of J's diagonal. Reference: J's diagonal probed
// with unit vectors, (J e_i)_i, independent of the diagonal's own evaluation; and F -> s F
// scales Khat, hence A and J (no boundary terms here), by s exactly. Tolerances: round-off
// (1e-12 relative) and the drift.
TEST(ThermalPreconditioner, DiagonalKeptWithinItsDriftRecomputedBeyond) {
  Scene scene;
  scene.bodies.push_back(box(6, 5, 5, 1e-3));
  Body& body = *scene.bodies[0];
  deform(body);
  auto& F = *body.fields.find<Mat3>("deformation_gradient");
  auto thermal = module(scene, "{integrator: {type: arkode-dirk}}");
  randomTemperatures(body, 3);
  const std::size_t n = thermal->size();
  const auto& T = *body.fields.find<Real>("temperature");
  std::vector<Real> first(n), kept(n), e(n, 0.0), Je(n);
  auto probed = [&](std::size_t i) { return probedDiagonal(*thermal, T, i, e, Je); };
  auto scale = [&](Real s) {
    for (Mat3& f : F) f *= s;
  };
  thermal->advance(scene, 0.0, 1e-3);  // window 0: the exact diagonal at F
  thermal->preconditionerDiagonal(0, T.data(), first.data());
  scale(1.01);                          // Khat moves by 1 %
  thermal->advance(scene, 1e-3, 1e-3);  // the integrator's preconditioner keeps it
  thermal->preconditionerDiagonal(0, T.data(), kept.data());
  std::vector<Real> exactDiag(n);
  for (std::size_t i = 0; i < n; ++i) {
    ASSERT_EQ(kept[i], first[i]) << i;  // the last exact one (constant k and c)
    const Real exact = probed(i);
    EXPECT_NEAR(exact, 1.01 * first[i], 1e-12 * std::abs(exact)) << i;
    EXPECT_NEAR(kept[i], exact, 0.02 * std::abs(exact)) << i;
  }
  // An exact request (the stable-step estimate's) is never served the kept one.
  thermal->jacobianDiagonal(0, T.data(), exactDiag.data());
  for (std::size_t i = 0; i < n; ++i)
    EXPECT_NEAR(exactDiag[i], probed(i), 1e-12 * std::abs(exactDiag[i])) << i;
  scale(1.03);                          // 3 % from where it was last computed
  thermal->advance(scene, 2e-3, 1e-3);
  thermal->preconditionerDiagonal(0, T.data(), kept.data());
  for (std::size_t i = 0; i < n; ++i) {
    const Real exact = probed(i);
    EXPECT_NEAR(kept[i], exact, 1e-12 * std::abs(exact)) << i;
  }
}

// Requirement: the same rule for temperature-dependent conductivities: the preconditioner's
// diagonal is kept while every k_i is within 2 % of the k it was computed with, recomputed
// beyond. Reference: J's diagonal probed with unit vectors at the new temperatures (k frozen
// there); the table's slope makes +2 K a 0.7 % change of k near 450 K and +20 K a 6.7 % one.
TEST(ThermalPreconditioner, DiagonalKeptWhileConductivitiesDriftLessThanItsBound) {
  Scene scene;
  scene.bodies.push_back(
      box(6, 5, 5, 1e-3,
          "{conductivity_table: {temperature: [300, 600], value: [60, 20]}, specific_heat: 500}"));
  auto thermal = module(scene, "{integrator: {type: arkode-dirk}}");
  const std::size_t n = thermal->size();
  std::mt19937 gen(11);
  std::uniform_real_distribution<Real> u(-1.0, 1.0);
  std::vector<Real> T0(n), T(n), first(n), kept(n), e(n, 0.0), Je(n);
  for (Real& t : T0) t = 450.0 + u(gen);
  auto probed = [&](std::size_t i) { return probedDiagonal(*thermal, T, i, e, Je); };
  thermal->preconditionerDiagonal(0, T0.data(), first.data());
  for (std::size_t i = 0; i < n; ++i) T[i] = T0[i] + 2.0;
  thermal->preconditionerDiagonal(0, T.data(), kept.data());
  for (std::size_t i = 0; i < n; ++i) {
    ASSERT_EQ(kept[i], first[i]) << i;  // kept (constant c)
    const Real exact = probed(i);
    EXPECT_NE(kept[i], exact) << i;
    EXPECT_NEAR(kept[i], exact, 0.02 * std::abs(exact)) << i;
  }
  for (std::size_t i = 0; i < n; ++i) T[i] = T0[i] + 20.0;
  thermal->preconditionerDiagonal(0, T.data(), kept.data());
  for (std::size_t i = 0; i < n; ++i) {
    const Real exact = probed(i);
    EXPECT_NEAR(kept[i], exact, 1e-12 * std::abs(exact)) << i;
  }
}

// Requirement: the explicit limit (about 45 right-hand sides) is estimated every window for
// forward Euler, which uses it (its own request for the same state served by the module's
// memo), and on the first and every 16th window for the integrators that do not (implicit,
// and the error-controlled arkode-erk, also as picked by auto), where it only reports; the
// memo is dropped when the operator changes. Reference: the counts from that rule; F -> s F
// scales J by s exactly (see above), so the limit by 1/s, at a uniform temperature that the
// windows leave bit for bit unchanged (the memo's key then still matches, and only the
// operator change may refresh the estimate). Tolerance: round-off.
TEST(ThermalStableStep, EstimatedPerWindowWhereUsedSampledElseRenewedWithTheOperator) {
  for (const char* integrator : {"forward-euler", "arkode-dirk", "arkode-erk", "auto"}) {
    Scene scene;
    scene.bodies.push_back(box(6, 5, 5, 1e-3));
    auto& F = scene.bodies[0]->fields.declare<Mat3>("deformation_gradient", "test", "1",
                                                      Mat3::Identity());
    auto thermal = module(scene, std::string("{integrator: {type: ") + integrator + "}}");
    const Real limit = thermal->stableStep(scene);  // 1 estimate
    for (int w = 0; w < 20; ++w) thermal->advance(scene, w * 0.5 * limit, 0.5 * limit);
    nlohmann::json s;
    thermal->writeSummary(s);
    const bool fe = std::string(integrator) == "forward-euler";
    EXPECT_EQ(s["thermal"]["explicit_limit_estimates"].get<long>(), fe ? 21 : 3) << integrator;
    for (Real T : *scene.bodies[0]->fields.find<Real>("temperature")) ASSERT_EQ(T, 300.0);
    for (Mat3& f : F) f *= 1.1;
    // Window 20: forward Euler estimates again (the new operator), the others do not
    // (20 % 16).
    thermal->advance(scene, 10.0 * limit, 0.5 * limit);
    thermal->writeSummary(s);
    const Real reported = s["thermal"]["explicit_stable_step_s"].get<Real>();
    EXPECT_NEAR(reported, fe ? limit / 1.1 : limit, 1e-12 * limit) << integrator;
    EXPECT_NEAR(thermal->stableStep(scene), limit / 1.1, 1e-12 * limit) << integrator;
  }
}

// The largest eigenvalue of -J at T, from J probed column by column (free particles only) and
// solved densely: a reference independent of the module's Lanczos estimate.
Real denseLargestRate(ThermalModule& thermal, const Body& body,
                      const std::vector<Index>& prescribed) {
  const std::size_t n = thermal.size();
  const auto& field = *body.fields.find<Real>("temperature");
  const std::vector<Real> T(field.begin(), field.end());
  std::vector<char> held(n, 0);
  for (Index i : prescribed) held[i] = 1;
  std::vector<std::size_t> free;
  for (std::size_t i = 0; i < n; ++i)
    if (!held[i]) free.push_back(i);
  std::vector<Real> C(n), e(n, 0.0), Je(n);
  thermal.capacity(T.data(), C.data());
  const auto m = static_cast<Eigen::Index>(free.size());
  Eigen::MatrixXd S(m, m);  // C^1/2 (-J) C^-1/2, symmetric (ThermalJacobian above)
  for (Eigen::Index c = 0; c < m; ++c) {
    e[free[c]] = 1.0;
    thermal.jacobianTimes(0, T.data(), e.data(), Je.data());
    e[free[c]] = 0.0;
    for (Eigen::Index r = 0; r < m; ++r)
      S(r, c) = -Je[free[r]] * std::sqrt(C[free[r]] / C[free[c]]);
  }
  const Eigen::MatrixXd sym = 0.5 * (S + S.transpose());
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(sym).eigenvalues().maxCoeff();
}

// Requirement: the explicit limit is forward Euler's stability bound: dt = limit keeps every
// mode stable (dt lambda_max <= 2), with at most the documented 10 % margin (the estimate is
// 2 / (1.1 x the Lanczos value), and a Ritz value never exceeds lambda_max), the Lanczos value
// within 1 % of lambda_max (measured: 0.1 %; 5 iterations instead of 24 give 7 % on the second
// case). Reference: the dense spectrum of the probed Jacobian (denseLargestRate). Cases: a box
// with a held face and convection on every surface; a deformed box with temperature-dependent
// conductivity at random temperatures (J at T). Tolerance: 1e-9 relative on the upper bound
// (round-off).
TEST(ThermalStableStep, LimitIsForwardEulersBoundAgainstTheDenseSpectrum) {
  {
    Scene scene;
    std::vector<Index> left;
    auto thermal = heldAndConvectingBox(scene, left);
    randomTemperatures(*scene.bodies[0], 17);
    const Real rate = 2.0 / thermal->stableStep(scene);
    const Real exact = denseLargestRate(*thermal, *scene.bodies[0], left);
    EXPECT_GE(rate, 1.1 * 0.99 * exact);  // Lanczos within 1 %, the margin left whole
    EXPECT_LE(rate, 1.1 * exact * (1.0 + 1e-9));
  }
  {
    Scene scene;
    scene.bodies.push_back(box(
        7, 6, 5, 1e-3,
        "{conductivity_table: {temperature: [300, 600], value: [60, 20]}, specific_heat: 500}"));
    deform(*scene.bodies[0]);
    auto thermal = module(scene, "{integrator: {type: forward-euler}}");
    randomTemperatures(*scene.bodies[0], 23);
    const Real rate = 2.0 / thermal->stableStep(scene);
    const Real exact = denseLargestRate(*thermal, *scene.bodies[0], {});
    EXPECT_GE(rate, 1.1 * 0.99 * exact);  // Lanczos within 1 %, the margin left whole
    EXPECT_LE(rate, 1.1 * exact * (1.0 + 1e-9));
  }
}

// Requirement: the range guard does not call an error-controlled integrator's own accepted
// error an instability. Early in a coupled run the physical range is tiny (0.02 K at 673 K on
// the 0.5 mm forging, where arkode-erk at rtol 1e-6 left a particle 1e-3 K below it and the
// run was stopped), so its tolerance is the larger of overshoot_tolerance x range and
// acceptedError = 10 (rtol T + atol). Reference: those definitions, at a uniform 300 K (range
// of zero width): arkode-erk at rtol 1e-6, atol 1e-6 accepts 3.01e-3 K (2e-3 K below passes,
// 1e-2 K below stops the run); forward Euler accepts round-off only (2e-3 K below stops it).
TEST(ThermalRangeGuard, ToleratesTheIntegratorsAcceptedErrorOnly) {
  for (const char* integrator : {"{type: arkode-erk, rtol: 1e-6, atol: 1e-6}",
                                 "{type: forward-euler}"}) {
    Scene scene;
    scene.bodies.push_back(box(6, 5, 5, 1e-3));
    auto thermal = module(scene, std::string("{integrator: ") + integrator + "}");
    thermal->advance(scene, 0.0, 0.01);
    auto& T = *scene.bodies[0]->fields.find<Real>("temperature");
    for (Real v : T) ASSERT_NEAR(v, 300.0, 1e-9) << integrator;
    const bool erk = std::string(integrator).find("erk") != std::string::npos;
    T[0] = 300.0 - 2e-3;
    if (erk)
      EXPECT_NO_THROW(thermal->checkState(scene)) << integrator;
    else
      EXPECT_THROW(thermal->checkState(scene), InstabilityError) << integrator;
    T[0] = 300.0 - 1e-2;
    EXPECT_THROW(thermal->checkState(scene), InstabilityError) << integrator;
  }
}

// Requirement: forward Euler beyond its limit is stopped with a clear InstabilityError that
// names the step, the particle and the quantity and hints at arkode-dirk.
TEST(ThermalForwardEuler, BeyondLimitThrowsInstabilityError) {
  Scene scene;
  scene.bodies.push_back(box(8, 6, 6, 1e-3));
  Scene probeScene;
  probeScene.bodies.push_back(box(8, 6, 6, 1e-3));
  const Real limit = module(probeScene, "{}")->stableStep(probeScene);
  auto thermal = module(scene, "{integrator: {type: forward-euler, substep: " +
                                   std::to_string(3.0 * limit) + "}}");
  randomTemperatures(*scene.bodies[0], 11);
  try {
    thermal->advance(scene, 0.0, 400 * limit);
    FAIL() << "no InstabilityError";
  } catch (const InstabilityError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("substep"), std::string::npos) << msg;
    EXPECT_NE(msg.find("particle"), std::string::npos) << msg;
    EXPECT_NE(msg.find("temperature"), std::string::npos) << msg;
    EXPECT_NE(msg.find("arkode-dirk"), std::string::npos) << msg;
  }
  // At its own limit the same run is stable: the C-weighted spread sum C_i (T_i - Tmean)^2
  // (the energy norm of the symmetric operator) does not grow, and the temperatures stay
  // within the initial range up to a small overshoot (the second-order operator has a wide
  // stencil with mixed signs, so the discrete maximum principle of an M-matrix scheme does not
  // hold exactly; measured overshoot: none in this run, allowance 1 % of the range).
  Scene ok;
  ok.bodies.push_back(box(8, 6, 6, 1e-3));
  auto stable = module(ok, "{integrator: {type: forward-euler}}");
  randomTemperatures(*ok.bodies[0], 11);
  auto spread = [&] {
    const auto& T = *ok.bodies[0]->fields.find<Real>("temperature");
    const auto& m = ok.bodies[0]->m();
    Real M = 0, E = 0, S = 0;
    for (std::size_t i = 0; i < T.size(); ++i) {
      M += m[i];
      E += m[i] * T[i];
    }
    for (std::size_t i = 0; i < T.size(); ++i) S += m[i] * (T[i] - E / M) * (T[i] - E / M);
    return S;
  };
  Real last = spread();
  for (int w = 0; w < 4; ++w) {
    stable->advance(ok, w * 100 * limit, 100 * limit);
    const Real now = spread();
    EXPECT_LE(now, last * (1 + 1e-12));
    last = now;
  }
  for (Real T : *ok.bodies[0]->fields.find<Real>("temperature")) {
    EXPECT_GE(T, 300.0 - 3.0);
    EXPECT_LE(T, 600.0 + 3.0);
  }
}

// Requirement: each window integrates its own sources and operator: with adiabatic surfaces the
// heat content rises by exactly the heat the windows' sources put in, sum_w sum_i V_i q_i^w dt,
// while the source field and the deformation (hence the operator) change from window to window,
// for every integrator. An integrator that carried a right-hand side evaluated in one window
// into the next (ARKODE ERK reuses f(t_n, y_n) from the end of the last step as its first
// stage) would put in the old window's heat instead. Reference: that sum (the conduction
// operator conserves heat to round-off, ThermalConservation above). Tolerance: 1e-12 of the
// heat content (round-off over 8 windows).
TEST(ThermalConservation, EachWindowIntegratesItsOwnSources) {
  for (const char* integrator : {"arkode-erk", "arkode-dirk", "arkode-imex", "forward-euler"}) {
    Scene scene;
    scene.bodies.push_back(box(7, 6, 5, 1e-3));
    Body& body = *scene.bodies[0];
    deform(body);
    auto& F = *body.fields.find<Mat3>("deformation_gradient");
    auto thermal = module(scene, std::string("{integrator: {type: ") + integrator + "}}");
    randomTemperatures(body, 29);
    auto& q = *body.fields.find<Real>("heat_source");
    const Real before = thermal->heatContent();
    Real added = 0.0;
    const Real dt = 0.02;
    for (int w = 0; w < 8; ++w) {
      for (std::size_t i = 0; i < body.size(); ++i) {
        q[i] = 4e8 * (1.0 + std::sin(0.7 * i + 1.3 * w)) * (w % 3 == 1 ? 0.0 : 1.0);  // W/m^3
        added += body.V()[i] * q[i] * dt;
      }
      thermal->advance(scene, w * dt, dt);
      for (Mat3& f : F) f *= 1.01;
    }
    EXPECT_GT(added, 0.01 * before) << integrator;  // the sources matter
    EXPECT_NEAR(thermal->heatContent(), before + added, 1e-12 * before) << integrator;
  }
}

// The heat balance of summary.json thermal.heat_balance: per body its enthalpy change, the heat
// its sources put in and each condition's heat, with the residual.
struct Balance {
  Real enthalpy, sources, boundary, residual, largest;
  std::map<std::string, Real> heat;  // by condition label
};
Balance balanceOf(const ThermalModule& thermal, const std::string& body) {
  nlohmann::json summary;
  thermal.writeSummary(summary);
  const nlohmann::json& hb = summary["thermal"]["heat_balance"];
  const nlohmann::json& b = hb["bodies"][body];
  Balance out{b["enthalpy_change_J"], b["source_heat_J"], b["boundary_heat_J"],
              b["residual_J"], 0.0, {}};
  out.largest = std::max(std::abs(out.enthalpy), std::abs(out.sources));
  for (const auto& c : hb["conditions"]) {
    out.heat[c["label"]] = c["heat_J"];
    out.largest = std::max(out.largest, std::abs(c["heat_J"].get<Real>()));
  }
  return out;
}

// The five kinds of condition on one block (its bottom layer held at 350 K, also by a second
// condition on a set overlapping it, at the same value; convection and radiation on the whole
// surface, a flux through the top faces, a volume source) plus the heat_source field.
const char* kEveryCondition =
    "boundary_conditions: [{type: temperature, set: bottom, value: 350},"
    " {type: temperature, set: corner, value: 350},"
    " {type: convection, h: 2000, ambient: 280}, {type: radiation, emissivity: 0.8, ambient: 900},"
    " {type: flux, set: top, value: 2.0e+5, facing: [0, 0, 1]},"
    " {type: source, value: 5.0e+7}]";

// Requirement: every boundary condition reports the heat it put into its body, and they close
// the body's heat balance: the enthalpy change sum_i m_i int c dT of the free particles equals
// the sources' heat plus the conditions' (the Dirichlet reactions included, a particle held by
// two conditions counted once), for every integrator and every ERK table offered, over windows
// whose sources and deformation (the operator, the areas) change. (The tables ERKStep 6.4
// mistakes for first-same-as-last missed it by 3e-5 to 7e-4 and are refused:
// arkode_integrators.cpp, erkTableNames.) Reference: conservation of energy. The heats come
// from each method's own time integral of T (forward Euler's left sums, the Runge-Kutta
// stages' b-weighted sum), so with
// constant properties the balance closes to round-off: tolerance 1e-11 of the largest term
// (measured: at most 4e-15), with no step falling back to the trapezoid. A flux and a source on
// the undeformed block: q A t and Q V t exactly (1e-12), V that of the free particles.
TEST(ThermalConservation, EveryConditionsHeatClosesTheBalance) {
  for (const char* integrator :
       {"arkode-erk", "arkode-erk, table: ARKODE_ZONNEVELD_5_3_4",
        "arkode-erk, table: ARKODE_CASH_KARP_6_4_5", "arkode-erk, table: ARKODE_FEHLBERG_6_4_5",
        "arkode-erk, table: ARKODE_DORMAND_PRINCE_7_4_5", "arkode-dirk", "arkode-imex",
        "forward-euler"}) {
    for (const bool deformed : {false, true}) {
      Scene scene;
      scene.bodies.push_back(box(7, 6, 5, 1e-3));
      Body& body = *scene.bodies[0];
      std::vector<Index> bottom, top, corner;
      for (std::size_t i = 0; i < body.size(); ++i) {
        const Vec3& X = body.X()[i];
        if (X.z() < 1e-3) bottom.push_back(static_cast<Index>(i));
        if (X.z() > 4e-3) top.push_back(static_cast<Index>(i));
        if (X.z() < 1e-3 && X.x() < 3e-3) corner.push_back(static_cast<Index>(i));
      }
      body.addSet("bottom", bottom);
      body.addSet("top", top);
      body.addSet("corner", corner);
      if (deformed) deform(body);
      auto thermal = module(scene, std::string("{integrator: {type: ") + integrator + "}, " +
                                       kEveryCondition + "}");
      randomTemperatures(body, 31);
      auto& q = *body.fields.find<Real>("heat_source");
      const Real dt = 0.05;
      for (int w = 0; w < 6; ++w) {
        for (std::size_t i = 0; i < body.size(); ++i)
          q[i] = 2e8 * (1.0 + std::sin(0.3 * i + w));  // W/m^3
        thermal->advance(scene, w * dt, dt);
        if (deformed)
          for (Mat3& f : *body.fields.find<Mat3>("deformation_gradient")) f *= 1.02;
      }
      const Balance b = balanceOf(*thermal, "block");
      const IntegratorStats stats = thermal->integrator().stats();
      std::printf("%s%s: enthalpy %.6f J, sources %.6f J, conditions %.6f J, residual %.2e; "
                  "%ld steps, %ld failed\n",
                  integrator, deformed ? " (deformed)" : "", b.enthalpy, b.sources, b.boundary,
                  b.residual, stats.steps, stats.failedSteps);
      EXPECT_LT(std::abs(b.residual), 1e-11 * b.largest) << integrator << deformed;
      EXPECT_EQ(stats.quadratureFallbacks, 0) << integrator;
      // The error test rejects steps here (2-3 for the default table, measured), so the stage
      // ring's accepted step follows rejected attempts' stages.
      if (std::string(integrator) == "arkode-erk") EXPECT_GT(stats.failedSteps, 0);
      EXPECT_GT(b.sources, 0.0);
      EXPECT_LT(b.heat.at("temperature_block_bottom"), 0.0) << "the held layer is the coldest";
      EXPECT_EQ(b.heat.at("temperature_block_corner"), 0.0) << "held by bottom first";
      EXPECT_LT(b.heat.at("convection_block_surface"), 0.0);
      EXPECT_GT(b.heat.at("radiation_block_surface"), 0.0);
      if (deformed) continue;
      const Real t = 6 * dt, V = 7e-3 * 6e-3 * 4e-3;  // the free particles' (the held layer's
      // source goes to its reservoir: its rows are dT/dt = 0)
      EXPECT_NEAR(b.heat.at("flux_block_top"), 2e5 * 7e-3 * 6e-3 * t, 1e-12 * 2e5 * 42e-6 * t);
      EXPECT_NEAR(b.heat.at("source_block_all"), 5e7 * V * t, 1e-12 * 5e7 * V * t);
    }
  }
}

// The labels of the heat columns: <type>_<body>_<set>, the first free of label, label_2, ...
// where two conditions would share one, also when a set's own name ends in _2.
TEST(ThermalConservation, ConditionLabelsAreUnique) {
  Scene scene;
  scene.bodies.push_back(box(4, 4, 4, 1e-3));
  Body& body = *scene.bodies[0];
  body.addSet("top_2", {0, 1});
  body.addSet("top", {2, 3});
  auto thermal = module(scene, "{boundary_conditions: [{type: source, set: top_2, value: 1},"
                               " {type: source, set: top, value: 1},"
                               " {type: source, set: top, value: 1}]}");
  nlohmann::json summary;
  thermal->writeSummary(summary);
  const auto& c = summary["thermal"]["heat_balance"]["conditions"];
  EXPECT_EQ(c[0]["label"], "source_block_top_2");
  EXPECT_EQ(c[1]["label"], "source_block_top");
  EXPECT_EQ(c[2]["label"], "source_block_top_3");
}

// Requirement: the module declares temperature and heat_source on every thermal body and adds
// heat_source to the right-hand side: a uniform source q in an adiabatic body heats it at
// q / (rho c) exactly.
TEST(ThermalSources, HeatSourceFieldHeatsUniformly) {
  Scene scene;
  scene.bodies.push_back(box(6, 6, 6, 1e-3));
  auto thermal = module(scene, "{integrator: {type: arkode-imex}}");
  auto& q = *scene.bodies[0]->fields.find<Real>("heat_source");
  std::fill(q.begin(), q.end(), 7.8e6);  // W/m^3: 2 K/s for rho c = 3.9e6
  thermal->advance(scene, 0.0, 1.0);
  for (Real T : *scene.bodies[0]->fields.find<Real>("temperature")) EXPECT_NEAR(T, 302.0, 1e-6);
  nlohmann::json summary;
  thermal->writeSummary(summary);
  EXPECT_EQ(summary["thermal"]["integrator"]["type"], "arkode-imex");
  EXPECT_GT(summary["thermal"]["integrator"]["steps"].get<long>(), 0);
}

// Requirement: the factorised preconditioners need A1 (ThermalModule::pairwiseOperator)
// symmetric positive semi-definite, with constants in its null space when the body is
// adiabatic (an M-matrix: positive diagonal, non-positive off-diagonal), and spectrally close
// to the real operator A (conduction_operator.hpp, pairConductance). References: the
// definitions, and A itself (A v = -C J v from jacobianTimes). Tolerances: symmetry and the
// null space to round-off (1e-12 relative); the Rayleigh quotients v.A v / v.A1 v of a smooth
// field, the checkerboard and random fields in [0.5, 2] (a condition number of at most 4,
// where the 1-D lattice symbol predicts [0.67, 1.33] in the interior: the surface rows of A1
// lack the Galerkin operator's boundary closure). Measured: 1.53 / 0.80 / 0.92.
TEST(ThermalPreconditioner, PairwiseOperatorSymmetricConservativeAndCloseToA) {
  Scene scene;
  scene.bodies.push_back(box(8, 8, 8, 1e-3));
  auto thermal = module(scene, "{}");
  const std::size_t n = thermal->size();
  std::vector<Real> T(n, 400.0), C(n), Jv(n), Av(n);
  thermal->capacity(T.data(), C.data());
  Eigen::SparseMatrix<Real> A1;
  thermal->pairwiseOperator(0.0, T.data(), A1);
  ASSERT_EQ(A1.rows(), static_cast<Eigen::Index>(n));
  const Eigen::SparseMatrix<Real> At = A1.transpose();
  const Real scale = A1.cwiseAbs().sum();
  EXPECT_LT((A1 - At).cwiseAbs().sum(), 1e-12 * scale);
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(static_cast<Eigen::Index>(n));
  EXPECT_LT((A1 * ones).cwiseAbs().maxCoeff(), 1e-12 * A1.diagonal().maxCoeff());
  for (int c = 0; c < A1.outerSize(); ++c)
    for (Eigen::SparseMatrix<Real>::InnerIterator it(A1, c); it; ++it)
      if (it.row() == it.col()) EXPECT_GT(it.value(), 0.0);
      else EXPECT_LE(it.value(), 0.0);
  const Body& body = *scene.bodies[0];
  std::mt19937 gen(5);
  std::uniform_real_distribution<Real> u(-1.0, 1.0);
  auto quotient = [&](const std::vector<Real>& v) {
    thermal->jacobianTimes(0.0, T.data(), v.data(), Jv.data());
    Real vAv = 0.0;
    for (std::size_t i = 0; i < n; ++i) vAv += -v[i] * C[i] * Jv[i];
    const Eigen::Map<const Eigen::VectorXd> x(v.data(), static_cast<Eigen::Index>(n));
    return vAv / x.dot(A1 * x);
  };
  std::vector<Real> smooth(n), checker(n), random(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 X = body.X()[i] / 1e-3;  // cell centres at k + 0.5
    smooth[i] = std::cos(M_PI * X.x() / 8.0) + 0.5 * std::cos(M_PI * X.y() / 8.0);
    const int parity = static_cast<int>(X.x()) + static_cast<int>(X.y()) + static_cast<int>(X.z());
    checker[i] = parity % 2 ? 1.0 : -1.0;
    random[i] = u(gen);
  }
  for (const auto& [label, v] : {std::pair{"smooth", &smooth}, std::pair{"checkerboard", &checker},
                                 std::pair{"random", &random}}) {
    const Real q = quotient(*v);
    std::printf("%s: v.A v / v.A1 v = %.3f\n", label, q);
    EXPECT_GT(q, 0.5) << label;
    EXPECT_LT(q, 2.0) << label;
  }
}

// Requirement: A1's pattern (written in order, not by Eigen's assembly) is compressed, each
// column's rows strictly ascending (Eigen's lookups and factorisations assume it), and column
// c exactly c and its graph neighbours, at each body's offset in the unknowns; the values
// are the definition's: -g_ij off the diagonal (pairConductance, symmetric to round-off).
// Reference: the graphs and the definition; two bodies, so that an offset is exercised.
TEST(ThermalPreconditioner, PairwisePatternIsEachBodysGraphAtItsOffset) {
  Scene scene;
  scene.bodies.push_back(box(4, 4, 4, 1e-3, "{conductivity: 50, specific_heat: 500}", "a"));
  scene.bodies.push_back(box(5, 3, 2, 1e-3, "{conductivity: 50, specific_heat: 500}", "b"));
  auto thermal = module(scene, "{}");
  const std::size_t n = thermal->size();
  ASSERT_EQ(n, scene.bodies[0]->size() + scene.bodies[1]->size());
  std::vector<Real> T(n, 400.0);
  Eigen::SparseMatrix<Real> A1;
  thermal->pairwiseOperator(0.0, T.data(), A1);
  ASSERT_TRUE(A1.isCompressed());
  std::size_t pairs = 0;
  Index offset = 0;
  for (const auto& body : scene.bodies) {
    const NeighbourGraph& graph = body->graph();
    pairs += graph.numPairs();
    for (Index c = 0; c < static_cast<Index>(body->size()); ++c) {
      std::vector<int> expected{offset + c};
      for (Offset p = graph.begin(c); p < graph.end(c); ++p)
        expected.push_back(offset + graph.neighbours[p]);
      std::sort(expected.begin(), expected.end());
      std::vector<int> stored;
      for (Eigen::SparseMatrix<Real>::InnerIterator it(A1, offset + c); it; ++it) {
        stored.push_back(it.row());
        if (it.row() != it.col()) {
          EXPECT_LT(it.value(), 0.0);
          EXPECT_NEAR(it.value(), A1.coeff(it.col(), it.row()), 1e-12 * -it.value());
        }
      }
      ASSERT_EQ(stored, expected) << body->name() << " column " << c;
    }
    offset += static_cast<Index>(body->size());
  }
  EXPECT_EQ(A1.nonZeros(), static_cast<Eigen::Index>(n + pairs));
}

// Requirement: rows and columns of prescribed particles are zero in A1 (their Newton
// correction is zero), and a free row carries the linear surface exchange h a on its
// diagonal and still its conductance to prescribed neighbours (the Dirichlet coupling): the
// row sum of a free particle is h a plus its conductances to prescribed particles, so that
// A1 1 >= 0 with equality away from both. Reference: the definition; round-off tolerance.
TEST(ThermalPreconditioner, PairwiseOperatorPrescribedAndConvectionRows) {
  Scene scene;
  std::vector<Index> left;
  auto thermal = heldAndConvectingBox(scene, left);
  const Body& body = *scene.bodies[0];
  const std::size_t n = thermal->size();
  std::vector<Real> T(n, 400.0);
  Eigen::SparseMatrix<Real> A1;
  thermal->pairwiseOperator(0.0, T.data(), A1);
  std::vector<char> prescribed(n, 0);
  for (Index i : left) prescribed[i] = 1;
  const Eigen::VectorXd rowSum = A1 * Eigen::VectorXd::Ones(static_cast<Eigen::Index>(n));
  const Real d = A1.diagonal().maxCoeff();
  const SurfaceParticles& surface = thermal->surface(0);
  std::vector<char> onSurface(n, 0);
  for (Index i : surface.indices) onSurface[i] = 1;
  const Real hA = 1000.0 * 1e-6;  // h times a face of 1 mm^2
  for (int c = 0; c < A1.outerSize(); ++c)
    for (Eigen::SparseMatrix<Real>::InnerIterator it(A1, c); it; ++it)
      if (prescribed[it.row()] || prescribed[it.col()]) EXPECT_EQ(it.value(), 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    if (prescribed[i]) continue;
    EXPECT_GE(rowSum[i], -1e-12 * d) << i;
    bool nearPrescribed = false;
    for (Offset p = body.graph().begin(i); p < body.graph().end(i); ++p)
      nearPrescribed |= prescribed[body.graph().neighbours[p]] != 0;
    if (!nearPrescribed && !onSurface[i]) EXPECT_NEAR(rowSum[i], 0.0, 1e-12 * d) << i;
    if (!nearPrescribed && onSurface[i]) EXPECT_GE(rowSum[i], hA * (1.0 - 1e-9)) << i;
  }
}

// Requirement: galerkinPairEntries is the one-ring part of the Galerkin term of A,
// G^T W V K G (conduction_operator.hpp), including the held particles' weight 1/2 and an
// anisotropic pulled-back conductivity. Reference: A itself, probed column by column through
// apply() (Q = -A T), for two stabilisations: A(c) = A_gal + c A_stab exactly (the pair
// conductances are c times fixed ones, and the Dirichlet row correction reads linear fields,
// on which the stabilisation vanishes), so A_gal = 2 A(1) - A(2). On a deformed box with a
// held face and conductivities varying per particle, over the pairs of free particles and
// those from a held row (a free row's entries in held columns also hold its Dirichlet row
// correction, which is not a Galerkin term). Tolerance: 1e-13 of the largest entry (round-off
// of the sums; measured 3e-16).
TEST(ThermalPreconditioner, GalerkinPairEntriesAreTheGalerkinOperatorsOneRing) {
  auto body = box(6, 5, 4, 1e-3);
  deform(*body);
  const std::size_t n = body->size();
  const auto& F = *body->fields.find<Mat3>("deformation_gradient");
  std::vector<char> held(n, 0);
  std::vector<Real> k(n);
  std::mt19937 gen(11);
  std::uniform_real_distribution<Real> u(20.0, 80.0);
  for (std::size_t i = 0; i < n; ++i) {
    held[i] = body->X()[i].x() < 1e-3;
    k[i] = u(gen);
  }
  const SurfaceParticles surface = SurfaceParticles::detect(*body);
  ConductionOperator op[2];
  Eigen::MatrixXd A[2];
  std::vector<Real> e(n, 0.0), Q(n);
  for (int c = 0; c < 2; ++c) {
    op[c].build(*body, held, c + 1.0, &surface);
    op[c].update(*body, &F);
    A[c].resize(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
    for (std::size_t j = 0; j < n; ++j) {
      e[j] = 1.0;
      op[c].apply(e.data(), k.data(), Q.data());
      e[j] = 0.0;
      for (std::size_t i = 0; i < n; ++i) A[c](i, j) = -Q[i];
    }
  }
  ASSERT_GT(op[0].correctedRows(), 0);
  const Eigen::MatrixXd galerkin = 2.0 * A[0] - A[1];
  const Real largest = galerkin.cwiseAbs().maxCoeff();
  const NeighbourGraph& graph = body->graph();
  std::vector<Real> entries(graph.numPairs());
  op[0].galerkinPairEntries(k.data(), entries.data());
  Real worst = 0.0;
  for (Index i = 0; i < static_cast<Index>(n); ++i)
    for (Offset p = graph.begin(i); p < graph.end(i); ++p) {
      const Index j = graph.neighbours[p];
      // (A free row's entries in the held columns also hold its Dirichlet row correction.)
      if (!held[i] && held[j]) continue;
      worst = std::max(worst, std::abs(entries[p] - galerkin(i, j)));
    }
  std::printf("largest entry %.3e, worst one-ring error %.2e of it\n", largest, worst / largest);
  EXPECT_LT(worst, 1e-13 * largest);
}

// The dense A = -C J of a thermal module over its free particles (J probed with unit
// vectors), with the capacities of the free particles, their indices and the explicit limit's
// eigenvalue lambda_max of C^-1 A.
struct DenseOperator {
  Eigen::MatrixXd A;
  Eigen::VectorXd C;
  std::vector<Index> free;
  Real lambdaMax = 0.0;
};
DenseOperator denseOperator(ThermalModule& thermal, const std::vector<Real>& T,
                            const std::vector<char>& held) {
  const std::size_t n = thermal.size();
  DenseOperator d;
  for (std::size_t i = 0; i < n; ++i)
    if (!held[i]) d.free.push_back(static_cast<Index>(i));
  const auto m = static_cast<Eigen::Index>(d.free.size());
  std::vector<Real> C(n), e(n, 0.0), Je(n);
  thermal.capacity(T.data(), C.data());
  d.A.resize(m, m);
  d.C.resize(m);
  for (Eigen::Index b = 0; b < m; ++b) {
    e[d.free[b]] = 1.0;
    thermal.jacobianTimes(0.0, T.data(), e.data(), Je.data());
    e[d.free[b]] = 0.0;
    for (Eigen::Index a = 0; a < m; ++a) d.A(a, b) = -C[d.free[a]] * Je[d.free[a]];
    d.C[b] = C[d.free[b]];
  }
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> spectrum(
      d.A, Eigen::MatrixXd(d.C.asDiagonal()), Eigen::EigenvaluesOnly);
  d.lambdaMax = spectrum.eigenvalues().maxCoeff();
  return d;
}

// The range of the generalised eigenvalues of the Newton matrices (C + g A, C + g P) over the
// free particles, at g lambda_max = gLambda.
std::pair<Real, Real> newtonBand(const DenseOperator& d, const Eigen::MatrixXd& P,
                                 Real gLambda) {
  const Real g = gLambda / d.lambdaMax;
  const Eigen::MatrixXd Cd = d.C.asDiagonal();
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(Cd + g * d.A, Cd + g * P,
                                                               Eigen::EigenvaluesOnly);
  return {es.eigenvalues().minCoeff(), es.eigenvalues().maxCoeff()};
}

// Requirement: the truncated preconditioners' matrix A2 (ThermalRhs::truncatedOperator) is
// A2 = the Galerkin one-ring entries plus the stabilisation's pair conductances off the
// diagonal, symmetric, zero in the rows and columns of held particles, with A's row sums
// over the free particles (the second ring lumped), and spectrally closer to A than the
// pairwise A1: the generalised eigenvalues of the Newton matrices (C + g A, C + g A2) over a
// range of g lie in a narrower band than those of (C + g A, C + g A1). References: A (probed
// column by column; its row sums are A2's by construction, from one application of the
// operator, so that check is of the assembly), the definitions (the Galerkin entries
// themselves: GalerkinPairEntriesAreTheGalerkinOperatorsOneRing); a box held on one face,
// convecting on its surface, its conductivity varying with temperature. Tolerances:
// round-off (1e-12 of the diagonal) for the structure; the band [0.7, 1.45] (measured
// 0.81-1.36, and 0.67-2.19 for A1 on this box; 0.79-1.25 against 0.67-2.32 on the copper
// slab).
TEST(ThermalPreconditioner, TruncatedOperatorKeepsRowSumsAndIsCloserToA) {
  Scene scene;
  scene.bodies.push_back(box(6, 6, 6, 1e-3,
                             "{conductivity_table: {temperature: [300, 600], value: [60, 30]},"
                             " specific_heat: 500}"));
  Body& body = *scene.bodies[0];
  const std::size_t n = body.size();
  std::vector<Index> left;
  std::vector<char> held(n, 0);
  for (Index i = 0; i < static_cast<Index>(n); ++i)
    if (body.X()[i].x() < 1e-3) left.push_back(i), held[i] = 1;
  body.addSet("left", left);
  auto thermal = module(scene,
                        "{boundary_conditions: [{type: temperature, set: left, value: 500},"
                        " {type: convection, h: 1000, ambient: 290}]}");
  std::vector<Real> T(n);
  for (std::size_t i = 0; i < n; ++i) T[i] = 320.0 + 40.0 * body.X()[i].y() / 1e-3;
  Eigen::SparseMatrix<Real> A1, A2;
  thermal->pairwiseOperator(0.0, T.data(), A1);
  thermal->truncatedOperator(0.0, T.data(), A2);
  const Real d = A2.diagonal().maxCoeff();
  EXPECT_LT((A2 - Eigen::SparseMatrix<Real>(A2.transpose())).cwiseAbs().sum(),
            1e-12 * d * static_cast<Real>(n));
  for (int c = 0; c < A2.outerSize(); ++c)
    for (Eigen::SparseMatrix<Real>::InnerIterator it(A2, c); it; ++it)
      if (held[it.row()] || held[it.col()]) EXPECT_EQ(it.value(), 0.0);
  const DenseOperator dense = denseOperator(*thermal, T, held);
  const auto m = static_cast<Eigen::Index>(dense.free.size());
  Eigen::MatrixXd P1(m, m), P2(m, m);
  for (Eigen::Index a = 0; a < m; ++a)
    for (Eigen::Index b = 0; b < m; ++b) {
      P1(a, b) = A1.coeff(dense.free[a], dense.free[b]);
      P2(a, b) = A2.coeff(dense.free[a], dense.free[b]);
    }
  const Eigen::VectorXd rowA = dense.A.rowwise().sum(), row2 = P2.rowwise().sum();
  EXPECT_LT((rowA - row2).cwiseAbs().maxCoeff(), 1e-12 * d);
  for (Real g : {10.0, 100.0, 1000.0}) {
    const auto [lo1, hi1] = newtonBand(dense, P1, g);
    const auto [lo2, hi2] = newtonBand(dense, P2, g);
    std::printf("g lambda_max %.0f: pairwise [%.3f, %.3f], truncated [%.3f, %.3f]\n", g, lo1,
                hi1, lo2, hi2);
    EXPECT_GT(lo2, 0.7) << g;
    EXPECT_LT(hi2, 1.45) << g;
    EXPECT_LT(hi2 / lo2, hi1 / lo1) << g;
  }
}

// Requirement: with several bodies the truncated matrix has the pairwise one's pattern (each
// body's graph at its offset: PairwisePatternIsEachBodysGraphAtItsOffset) and each body's own
// values: its rows sum as the dense operator's, and the Newton matrices of the two-body system
// keep the single body's band. References: the pairwise pattern, A probed column by column.
// Tolerances: exact pattern, round-off for the sums, the band of
// TruncatedOperatorKeepsRowSumsAndIsCloserToA (measured 0.80-1.14 at g lambda_max 100).
TEST(ThermalPreconditioner, TruncatedOperatorOfTwoBodiesIsEachBodysOwn) {
  Scene scene;
  scene.bodies.push_back(box(5, 4, 4, 1e-3, "{conductivity: 50, specific_heat: 500}", "a"));
  scene.bodies.push_back(box(4, 5, 3, 1e-3, "{conductivity: 200, specific_heat: 400}", "b"));
  auto thermal = module(scene, "{}");
  const std::size_t n = thermal->size();
  std::vector<Real> T(n, 400.0);
  Eigen::SparseMatrix<Real> A1, A2;
  thermal->pairwiseOperator(0.0, T.data(), A1);
  thermal->truncatedOperator(0.0, T.data(), A2);
  ASSERT_EQ(A2.nonZeros(), A1.nonZeros());
  for (Eigen::Index k = 0; k < A1.nonZeros(); ++k)
    ASSERT_EQ(A2.innerIndexPtr()[k], A1.innerIndexPtr()[k]) << k;
  const DenseOperator dense = denseOperator(*thermal, T, std::vector<char>(n, 0));
  const Eigen::MatrixXd P2 = Eigen::MatrixXd(A2);
  const Real d = A2.diagonal().maxCoeff();
  EXPECT_LT((dense.A.rowwise().sum() - P2.rowwise().sum()).cwiseAbs().maxCoeff(), 1e-12 * d);
  const auto [lo, hi] = newtonBand(dense, P2, 100.0);
  std::printf("two bodies, g lambda_max 100: truncated [%.3f, %.3f]\n", lo, hi);
  EXPECT_GT(lo, 0.7);
  EXPECT_LT(hi, 1.45);
}

}  // namespace
}  // namespace tlsph
