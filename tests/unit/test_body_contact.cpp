// Contact between bodies (physics/mechanics/body_contact.hpp): the cell search against every
// pair by brute force with the law written out, the conservation laws of a collision run by the
// mechanics module, and its input and run-time errors.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "framework/errors.hpp"
#include "framework/simulation.hpp"
#include "coupling/coupling_manager.hpp"
#include "physics/mechanics/body_contact.hpp"
#include "unit/test_mechanics_fixtures.hpp"

namespace tlsph {
namespace {

using namespace tlsph::testing;

// The law of body_contact.hpp for particle i (x, v, m, trial velocity g, pairs n with the other
// body, r, k) against j, written out from the header: force on i, its friction part and the
// whole pair's friction power at vi - vj.
struct PairLaw {
  Vec3 f = Vec3::Zero(), friction = Vec3::Zero();
  Real power = 0.0;
  bool touches = false;
};
PairLaw pairLaw(const Vec3& xi, const Vec3& vi, Real mi, const Vec3& gi, int ni, Real ri,
                Real ki, const Vec3& xj, const Vec3& vj, Real mj, const Vec3& gj, int nj, Real rj,
                Real kj, Real zeta, Real mu, Real dt) {
  PairLaw e;
  const Real reach = ri + rj, dist = (xi - xj).norm();
  if (!(dist < reach)) return e;
  e.touches = true;
  const Vec3 n = (xi - xj) / dist;
  const Real k = 1.0 / (1.0 / ki + 1.0 / kj), m = 1.0 / (1.0 / mi + 1.0 / mj);
  const Vec3 w = vi - vj;
  const Real approach = -w.dot(n);
  const Real fn =
      k * (reach - dist) + (approach > 0.0 ? 2.0 * zeta * std::sqrt(k * m) * approach : 0.0);
  const Vec3 trial = gi - gj;
  const Vec3 wt = trial - trial.dot(n) * n;
  const Real slip = wt.norm();
  const Real ms = 1.0 / (ni / mi + nj / mj);  // each particle's mass shared by its pairs
  const Real ft = slip > 0.0 ? std::min(mu * fn, ms * slip / dt) : 0.0;
  e.friction = -(slip > 0.0 ? ft / slip : 0.0) * wt;
  e.f = fn * n + e.friction;
  e.power = -e.friction.dot(w);  // at the velocities of the compute
  return e;
}

// Runs `f`, which must throw E (else `what` was accepted), and checks that the message holds
// every part; the message is printed for the test log.
template <class E, class F>
void expectError(F&& f, const char* what, std::initializer_list<const char*> parts) {
  try {
    f();
    ADD_FAILURE() << what << " accepted";
  } catch (const E& e) {
    const std::string m = e.what();
    std::printf("%s\n", m.c_str());
    for (const char* part : parts)
      EXPECT_NE(m.find(part), std::string::npos) << part << " in: " << m;
  }
}

struct Cloud {
  std::vector<Vec3> x, v, g;  // g: trial velocities
  std::vector<Real> m;
  Real r, k;
};
// n points in [lo, hi] with random velocities, trial velocities (v changed by up to 30 m/s by
// the internal forces) and masses.
Cloud cloud(std::size_t n, const Vec3& lo, const Vec3& hi, Real r, Real k, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<Real> u(0.0, 1.0), s(-30.0, 30.0);
  Cloud c{{}, {}, {}, {}, r, k};
  for (std::size_t i = 0; i < n; ++i) {
    c.x.push_back(lo + (hi - lo).cwiseProduct(Vec3(u(rng), u(rng), u(rng))));
    c.v.push_back(Vec3(s(rng), s(rng), s(rng)));
    c.g.push_back(c.v.back() + Vec3(s(rng), s(rng), s(rng)));
    c.m.push_back(1e-6 * (1.0 + u(rng)));
  }
  return c;
}

// Requirement: every particle of each body gets the sum of the pair law over the particles of
// the other bodies within reach, whatever the cells; forces on the two sides of each pair of
// bodies cancel to round-off; the friction power is shared half and half, and taken again at
// later velocities it is the same friction forces' power at those; the result does not
// depend on the threads. Three bodies of different radii and stiffnesses, interleaved in a slab
// around z = 0, one of them 10^7 contact distances long (the cells are then capped at 2^20 a
// side, larger than R). Reference: the law from its definition, summed by brute force.
TEST(BodyContact, EveryPairWithinReachGetsTheLawAndItsOpposite) {
  const Real zeta = 0.2, mu = 0.3, dt = 1e-8;
  std::vector<Cloud> c;
  c.push_back(cloud(700, Vec3(0, 0, -1e-3), Vec3(4e-3, 4e-3, 0.2e-3), 0.25e-3, 2e8, 1));
  c.push_back(cloud(600, Vec3(0, 0, -0.2e-3), Vec3(4e-3, 4e-3, 1e-3), 0.2e-3, 3e8, 2));
  c.push_back(cloud(500, Vec3(0, 0, -0.1e-3), Vec3(4e-3, 4e-3, 0.1e-3), 0.3e-3, 1e8, 3));
  c[2].x.push_back(Vec3(5e3, 0, 0));  // a far end: 10^7 contact distances along x
  c[2].v.push_back(Vec3::Zero());
  c[2].g.push_back(Vec3::Zero());
  c[2].m.push_back(1e-6);
  // The pairs of particle i of body a with body b (the friction's stick mass shares m_i).
  auto pairsWith = [&](std::size_t a, std::size_t i, std::size_t b) {
    int n = 0;
    for (const Vec3& xj : c[b].x) {
      const Real d = (c[a].x[i] - xj).norm();
      n += d < c[a].r + c[b].r && d > 0.0;
    }
    return std::max(n, 1);
  };

  // The velocities after a kick, for the power at the forces' time.
  std::vector<std::vector<Vec3>> kicked(c.size());
  for (std::size_t a = 0; a < c.size(); ++a)
    kicked[a] = cloud(c[a].x.size(), Vec3::Zero(), Vec3::Zero(), 0, 0, static_cast<unsigned>(10 + a)).v;
  std::vector<std::vector<Vec3>> fExp(c.size());
  std::vector<std::vector<Real>> pExp(c.size()), pKicked(c.size());
  Real powerTotal = 0.0, scale = 0.0, kickedScale = 0.0;
  long pairs = 0;
  for (std::size_t a = 0; a < c.size(); ++a) {
    fExp[a].assign(c[a].x.size(), Vec3::Zero());
    pExp[a].assign(c[a].x.size(), 0.0);
    pKicked[a].assign(c[a].x.size(), 0.0);
    for (std::size_t b = 0; b < c.size(); ++b)
      for (std::size_t i = 0; i < c[a].x.size() && a != b; ++i)
        for (std::size_t j = 0; j < c[b].x.size(); ++j) {
          if (!((c[a].x[i] - c[b].x[j]).norm() < c[a].r + c[b].r)) continue;
          const PairLaw e = pairLaw(c[a].x[i], c[a].v[i], c[a].m[i], c[a].g[i],
                                    pairsWith(a, i, b), c[a].r, c[a].k, c[b].x[j], c[b].v[j],
                                    c[b].m[j], c[b].g[j], pairsWith(b, j, a), c[b].r, c[b].k,
                                    zeta, mu, dt);
          fExp[a][i] += e.f;
          pExp[a][i] += 0.5 * e.power;
          powerTotal += 0.5 * e.power;
          const Real p = -0.5 * e.friction.dot(kicked[a][i] - kicked[b][j]);
          pKicked[a][i] += p;
          kickedScale += std::abs(p);
          scale += e.f.norm();
          pairs += e.touches && a < b;
        }
  }
  ASSERT_GT(pairs, 2000);  // the test means something

  const int before = omp_get_max_threads();
  for (int threads : {1, 2, 3}) {
    omp_set_num_threads(threads);
    BodyContact contact(zeta, mu);
    for (std::size_t a = 0; a < c.size(); ++a)
      contact.add({"b" + std::to_string(a), &c[a].x, &c[a].v, &c[a].m, &c[a].g, c[a].r, c[a].k});
    EXPECT_EQ(contact.compute(dt), pairs) << threads << " threads";
    EXPECT_NEAR(contact.computeFrictionPower(dt), powerTotal, 1e-12 * powerTotal);
    Vec3 total = Vec3::Zero();
    Real power = 0.0;
    for (std::size_t a = 0; a < c.size(); ++a) {
      std::vector<Vec3> f(c[a].x.size(), Vec3::Constant(1.0));  // added to
      std::vector<Real> p(c[a].x.size(), 7.0);                   // overwritten
      contact.addTo(static_cast<int>(a), f);
      contact.frictionPowerTo(static_cast<int>(a), p);
      for (std::size_t i = 0; i < f.size(); ++i) {
        EXPECT_LT((f[i] - Vec3::Constant(1.0) - fExp[a][i]).norm(), 1e-12 * scale / pairs)
            << "body " << a << ", particle " << i << ", " << threads << " threads";
        EXPECT_NEAR(p[i], pExp[a][i], 1e-12 * powerTotal);
        total += f[i] - Vec3::Constant(1.0);
        power += p[i];
      }
    }
    EXPECT_LT(total.norm(), 1e-13 * scale) << "the pair forces cancel";
    EXPECT_NEAR(power, powerTotal, 1e-12 * powerTotal);
    // The resultant of each pair of bodies is the sum of its forces on the first.
    Vec3 onFirst = Vec3::Zero();
    for (std::size_t i = 0; i < c[0].x.size(); ++i)
      for (std::size_t j = 0; j < c[1].x.size(); ++j)
        if ((c[0].x[i] - c[1].x[j]).norm() < c[0].r + c[1].r)
          onFirst += pairLaw(c[0].x[i], c[0].v[i], c[0].m[i], c[0].g[i], pairsWith(0, i, 1),
                             c[0].r, c[0].k, c[1].x[j], c[1].v[j], c[1].m[j], c[1].g[j],
                             pairsWith(1, j, 0), c[1].r, c[1].k, zeta, mu, dt)
                         .f;
    EXPECT_LT((contact.pairForce(0, 1) - onFirst).norm(), 1e-12 * scale);
    EXPECT_LT(contact.closest().ratio, 1.0);
    // The velocities kicked: the power of the same forces at the new velocities.
    for (std::size_t a = 0; a < c.size(); ++a) std::swap(c[a].v, kicked[a]);
    contact.computeFrictionPower(dt);
    for (std::size_t a = 0; a < c.size(); ++a) {
      std::vector<Real> p(c[a].x.size(), 7.0);
      contact.frictionPowerTo(static_cast<int>(a), p);
      for (std::size_t i = 0; i < p.size(); ++i)
        EXPECT_NEAR(p[i], pKicked[a][i], 1e-12 * kickedScale) << "body " << a << ", particle " << i;
    }
    for (std::size_t a = 0; a < c.size(); ++a) std::swap(c[a].v, kicked[a]);
    // A second compute starts from zero: it does not add to the first.
    contact.compute(dt);
    std::vector<Vec3> again(c[1].x.size(), Vec3::Zero());
    contact.addTo(1, again);
    for (std::size_t i = 0; i < again.size(); ++i)
      EXPECT_LT((again[i] - fExp[1][i]).norm(), 1e-12 * scale / pairs);
  }
  omp_set_num_threads(before);

  // Two bodies only: the friction power reuses compute()'s candidates instead of collecting
  // them again (computeFrictionPower); at kicked velocities, against the brute-force sum.
  BodyContact two(zeta, mu);
  for (std::size_t a = 0; a < 2; ++a)
    two.add({"b" + std::to_string(a), &c[a].x, &c[a].v, &c[a].m, &c[a].g, c[a].r, c[a].k});
  two.compute(dt);
  for (std::size_t a = 0; a < 2; ++a) std::swap(c[a].v, kicked[a]);
  Real expected = 0.0, total = 0.0;
  for (std::size_t i = 0; i < c[0].x.size(); ++i)
    for (std::size_t j = 0; j < c[1].x.size(); ++j)
      if ((c[0].x[i] - c[1].x[j]).norm() < c[0].r + c[1].r)
        expected -= pairLaw(c[0].x[i], kicked[0][i], c[0].m[i], c[0].g[i], pairsWith(0, i, 1),
                            c[0].r, c[0].k, c[1].x[j], kicked[1][j], c[1].m[j], c[1].g[j],
                            pairsWith(1, j, 0), c[1].r, c[1].k, zeta, mu, dt)
                        .friction.dot(c[0].v[i] - c[1].v[j]);  // kicked[] holds the old v
  EXPECT_NEAR(two.computeFrictionPower(dt), expected, 1e-12 * kickedScale);
  for (std::size_t a = 0; a < 2; ++a) {
    std::vector<Real> p(c[a].x.size(), 7.0);
    two.frictionPowerTo(static_cast<int>(a), p);
    for (Real pi : p) total += pi;
  }
  EXPECT_NEAR(total, expected, 1e-12 * kickedScale);
  EXPECT_NE(expected, 0.0);
  for (std::size_t a = 0; a < 2; ++a) std::swap(c[a].v, kicked[a]);
}

// Two blocks of different materials and sizes, off-centre and oblique, collide under friction
// and damping; no tools, no boundary conditions.
struct Collision {
  Scene scene;
  std::unique_ptr<MechanicsModule> mech;
  explicit Collision(const std::string& section, Real speed = 60.0) {
    scene.bodies.push_back(makeBody(
        "steel", "{type: box, min: [0, 0, 0], max: [0.004, 0.004, 0.003]}", 0.0005,
        elasticSteel()));
    scene.bodies.push_back(makeBody(
        "iron", "{type: box, min: [0.0011, 0.0007, 0.0035], max: [0.0041, 0.0037, 0.0060]}",
        0.0005, armcoIron()));
    mech = makeMechanics(scene, section);
    for (Index i = 0; i < static_cast<Index>(scene.bodies[0]->size()); ++i)
      velocity(*scene.bodies[0], i) = Vec3(5.0, 0.0, speed);
    for (Index i = 0; i < static_cast<Index>(scene.bodies[1]->size()); ++i)
      velocity(*scene.bodies[1], i) = Vec3(-10.0, 3.0, -speed);
  }
  // Mean z of a body's particles.
  Real meanZ(int k) const {
    Real z = 0.0;
    for (const Vec3& x : scene.bodies[static_cast<std::size_t>(k)]->x()) z += x.z();
    return z / static_cast<Real>(scene.bodies[static_cast<std::size_t>(k)]->size());
  }
};

// Requirement: the collision conserves linear momentum to round-off (the contact's pair forces
// are exactly opposite, the internal forces antisymmetric); the energy balance closes (the
// contact's stored and dissipated energy is in contact_energy); the bodies bounce apart without
// interpenetrating (the state check would stop the run), and while they touch the history's
// pair force pushes them apart. Reference: conservation laws. Tolerances: momentum 1e-12 of
// sum m |v| over the ~400 steps; energy within 1 % of the input (the Taylor impact: 0.01 %).
TEST(BodyContact, CollisionConservesMomentumAndEnergy) {
  Collision c("{hourglass_coefficient: 10, viscosity_alpha: 1, contact_damping: 0.2, "
              "body_friction: 0.3}");
  const Vec3 p0 = momenta(c.scene).linear;
  const Real scale = momenta(c.scene).linearScale;
  bool touched = false;
  Real worstMomentum = 0.0;
  run(*c.mech, c.scene, 40e-6, [&] {
    worstMomentum = std::max(worstMomentum, (momenta(c.scene).linear - p0).norm());
    HistoryRow row;
    c.mech->recordHistory(c.scene, row);
    const Real fz = *row.find("contact_steel_iron_force_z");
    if (fz != 0.0) touched = true;
    EXPECT_LE(fz, 0.0) << "the iron block pushes the steel block down, at t = " << c.scene.time;
  });
  std::printf("momentum drift %.3g of sum m|v|, energy balance error %.3g, contact energy %.3g J\n",
              worstMomentum / scale, c.mech->energy().balanceError(), c.mech->energy().contact);
  EXPECT_TRUE(touched);
  EXPECT_LT(worstMomentum, 1e-12 * scale);
  EXPECT_LT(c.mech->energy().balanceError(), 0.01);
  EXPECT_GT(c.mech->energy().contact, 0.0) << "damping and friction dissipate";
  // Bounced: the blocks' centres move apart again (they approached at 120 m/s).
  const Real gap0 = c.meanZ(1) - c.meanZ(0);
  run(*c.mech, c.scene, 60e-6);
  EXPECT_GT(c.meanZ(1) - c.meanZ(0), gap0);
}

// Requirement: without friction the pair forces are central, so the collision also conserves
// angular momentum (to the 1e-8 of MechanicsConservation's free body).
TEST(BodyContact, FrictionlessCollisionConservesAngularMomentum) {
  Collision c("{hourglass_coefficient: 10, viscosity_alpha: 1}");
  const Vec3 l0 = momenta(c.scene).angular;
  const Real scale = momenta(c.scene).angularScale;
  run(*c.mech, c.scene, 40e-6);
  const Vec3 drift = momenta(c.scene).angular - l0;
  std::printf("angular momentum drift %.3g of sum m|x||v|\n", drift.norm() / scale);
  EXPECT_LT(drift.norm(), 1e-8 * scale);
}

// Requirement: two identical elastic bars, one moving at v onto the other at rest, exchange
// their velocities after a contact of 2L / c0 (Saint-Venant's 1D impact: the compression wave
// runs to the far end of each bar and back). Poisson ratio 0 makes the 3D bar exactly 1D.
// Reference: the analytic solution. Tolerances: the contact time within 5 % (the penalty
// spring and the smoothed wave front), the velocities after within 5 % of v (measured: 8.02
// against 7.93 us, 1.2 %; 0.015 and 1.985 m/s at v = 2 m/s).
TEST(BodyContact, ElasticBarsExchangeTheirVelocitiesAfterTwoTransits) {
  const Real L = 0.02, v0 = 2.0, rho = 7850.0, E = 200e9;
  Scene scene;
  const char* moving = "{type: box, min: [0, 0, -0.02], max: [0.002, 0.002, 0]}";
  const char* resting = "{type: box, min: [0, 0, 0], max: [0.002, 0.002, 0.02]}";
  scene.bodies.push_back(makeBody("moving", moving, 0.0005, elasticSteel(0.0)));
  scene.bodies.push_back(makeBody("resting", resting, 0.0005, elasticSteel(0.0)));
  auto mech = makeMechanics(scene, "{viscosity_alpha: 0}");
  for (Index i = 0; i < static_cast<Index>(scene.bodies[0]->size()); ++i)
    velocity(*scene.bodies[0], i) = Vec3(0, 0, v0);
  auto meanVz = [&](int k) {
    const Body& b = *scene.bodies[static_cast<std::size_t>(k)];
    const auto& v = b.fields.require<Vec3>("velocity", "test");
    Real p = 0.0, m = 0.0;
    for (std::size_t i = 0; i < b.size(); ++i) p += b.m()[i] * v[i].z(), m += b.m()[i];
    return p / m;
  };
  const Real c0 = std::sqrt(E / rho), tContact = 2.0 * L / c0;
  Real first = -1.0, last = -1.0;
  run(*mech, scene, 2.0 * tContact, [&] {
    HistoryRow row;
    mech->recordHistory(scene, row);
    if (*row.find("contact_moving_resting_force_z") != 0.0) {
      if (first < 0) first = scene.time;
      last = scene.time;
    }
  });
  std::printf("contact %.4g s (analytic %.4g s); after: moving %.4g m/s, resting %.4g m/s\n",
              last - first, tContact, meanVz(0), meanVz(1));
  EXPECT_NEAR(last - first, tContact, 0.05 * tContact);
  EXPECT_NEAR(meanVz(0), 0.0, 0.05 * v0);
  EXPECT_NEAR(meanVz(1), v0, 0.05 * v0);
}

// Requirement: body_contact: false lets the bodies pass through each other (the iron block's
// centre ends below where contact stops it).
TEST(BodyContact, SwitchedOffTheBodiesPassThrough) {
  Collision on("{}", 100.0), off("{body_contact: false}", 100.0);
  run(*on.mech, on.scene, 20e-6);
  run(*off.mech, off.scene, 20e-6);
  std::printf("centre distance with contact %.3g m, without %.3g m\n", on.meanZ(1) - on.meanZ(0),
              off.meanZ(1) - off.meanZ(0));
  EXPECT_LT(off.meanZ(1) - off.meanZ(0), on.meanZ(1) - on.meanZ(0) - 1e-3);
}

// Requirement: bodies that overlap at the start are refused at set-up, naming the key, both
// bodies, their particles and what is expected; body_friction without contact between bodies
// (one body, or body_contact: false) is refused.
TEST(BodyContact, OverlapAndFrictionWithoutContactAreInputErrors) {
  // Two blocks whose facing layers are 0.1 mm apart (the contact distance is 0.5 mm).
  auto overlapping = [](Scene& scene) {
    scene.bodies.push_back(makeBody(
        "lower", "{type: box, min: [0, 0, 0], max: [0.003, 0.003, 0.003]}", 0.0005,
        elasticSteel()));
    scene.bodies.push_back(makeBody(
        "upper", "{type: box, min: [0, 0, 0.0026], max: [0.003, 0.003, 0.006]}", 0.0005,
        elasticSteel()));
  };
  Scene scene;
  overlapping(scene);
  expectError<InputError>([&] { makeMechanics(scene, "{}"); }, "overlapping bodies",
                          {"body_contact", "'lower'", "'upper'", "particle", "apart at the start",
                           "body_contact: false"});
  Scene scene2;  // a fresh scene: the failed construction declared the fields of the first
  overlapping(scene2);
  EXPECT_NO_THROW(makeMechanics(scene2, "{body_contact: false}"));
  // Faces that touch, but the fill squeezes a 2.5 mm box's layers to 0.83 mm: its top layer is
  // 0.92 of the contact distance from the next box's bottom one (the two left at 100 m/s).
  // Faces that touch with layers of the spacing (2 mm boxes at 1 mm) are accepted.
  auto stacked = [](Scene& scene, const std::string& top) {
    scene.bodies.push_back(makeBody("lower",
                                    "{type: box, min: [0, 0, 0], max: [0.004, 0.004, " + top + "]}",
                                    0.001, elasticSteel()));
    scene.bodies.push_back(makeBody(
        "upper", "{type: box, min: [0, 0, " + top + "], max: [0.004, 0.004, 0.0045]}", 0.001,
        elasticSteel()));
  };
  Scene squeezed, exact;
  stacked(squeezed, "0.0025");
  stacked(exact, "0.002");
  expectError<InputError>([&] { makeMechanics(squeezed, "{}"); },
                          "bodies starting inside their contact distance",
                          {"the default with two or more bodies", "contact_gap 0.5 x (spacing",
                           "move them", "m further apart", "contact_gap to at most"});
  EXPECT_NO_THROW(makeMechanics(exact, "{}"));
  // Spacings more than 2x apart: refused, naming both; 2x is accepted.
  auto mixed = [](Scene& scene, Real coarse) {
    scene.bodies.push_back(makeBody(
        "fine", "{type: box, min: [0, 0, 0], max: [0.003, 0.003, 0.003]}", 0.0005,
        elasticSteel()));
    scene.bodies.push_back(makeBody(
        "coarse", "{type: box, min: [0, 0, 0.006], max: [0.006, 0.006, 0.012]}", coarse,
        elasticSteel()));
  };
  Scene threeTimes, twice;
  mixed(threeTimes, 0.0015);
  mixed(twice, 0.001);
  expectError<InputError>([&] { makeMechanics(threeTimes, "{}"); }, "spacings 3x apart",
                          {"'fine' at spacing 0.0005 m", "'coarse' at 0.0015 m", "(3x)",
                           "within a factor 2"});
  EXPECT_NO_THROW(makeMechanics(twice, "{}"));
  Scene one;
  one.bodies.push_back(makeBody(
      "only", "{type: box, min: [0, 0, 0], max: [0.003, 0.003, 0.003]}", 0.0005, elasticSteel()));
  expectError<InputError>([&] { makeMechanics(one, "{body_friction: 0.2}"); },
                          "body_friction on one body", {"body_friction"});
}

// Requirement: a contact too soft to hold the bodies apart stops the run with the step, both
// bodies, both particles and the quantity (penetration).
TEST(BodyContact, ContactThatDoesNotHoldTheBodiesApartStopsTheRun) {
  Collision c("{contact_penalty: 1.0e-6}", 200.0);
  expectError<InstabilityError>([&] { run(*c.mech, c.scene, 60e-6); },
                                "bodies going through each other",
                                {"step ", "penetration", "'steel'", "'iron'", "particle",
                                 "contact_penalty"});
}

// Requirement: the friction between two bodies heats them by all of its power, half into each
// particle of a pair (body_friction_power); the friction-heating exchange's `partition` (the
// share of a tool contact's heat that enters the body) does not apply to it. What it checks is
// the exchange's bookkeeping: the heat is the sum over the steps of body_friction_power times
// dt, as the mechanics module wrote it, whatever the partition. The power itself is checked
// against the law written out in EveryPairWithinReachGetsTheLawAndItsOpposite.
TEST(BodyContact, FrictionBetweenBodiesHeatsTheBodiesWhateverThePartition) {
  auto frictionHeat = [](const std::string& partition) {
    Simulation sim(Input::loadString(
        "materials:\n"
        "  - name: steel\n"
        "    density: 7800\n"
        "    elastic: {youngs_modulus: 200.0e+9, poisson_ratio: 0.3}\n"
        "    thermal: {conductivity: 50.0, specific_heat: 450.0, expansion: 12.0e-6}\n"
        "bodies:\n"
        "  - {name: lower, material: steel, spacing: 1.0e-3,\n"
        "     geometry: {type: box, min: [0, 0, 0], max: [4.0e-3, 4.0e-3, 2.0e-3]}}\n"
        "  - {name: upper, material: steel, spacing: 1.0e-3, initial_velocity: [20, 0, -30],\n"
        "     geometry: {type: box, min: [0, 0, 2.0e-3], max: [4.0e-3, 4.0e-3, 4.0e-3]}}\n"
        "modules: {mechanics: {body_friction: 0.3}}\n"
        "coupling: {exchanges: [{type: friction-heating, partition: " + partition + "}]}\n"
        "time: {end: 1.0e-6}\n",
        "friction_heat.yaml"));
    Real expected = 0.0;
    for (int k = 0; k < 40; ++k) {
      const Real dt = sim.coupling().proposeStep(sim.scene());
      sim.step(dt, false);
      for (const auto& b : sim.scene().bodies) {
        const auto& p = b->fields.require<Real>("body_friction_power", "test");
        for (Real pi : p) expected += pi * dt;
      }
    }
    nlohmann::json summary;
    sim.coupling().writeSummary(summary);
    return std::make_pair(summary["coupling"]["friction_heat_J"].get<Real>(), expected);
  };
  const auto [heatHalf, expectedHalf] = frictionHeat("0.5");
  const auto [heatAll, expectedAll] = frictionHeat("1.0");
  EXPECT_GT(expectedHalf, 0.0) << "the blocks slide on each other";
  EXPECT_NEAR(heatHalf, expectedHalf, 1e-12 * expectedHalf);
  EXPECT_NEAR(heatAll, expectedAll, 1e-12 * expectedAll);
  EXPECT_EQ(heatHalf, heatAll);
}

// Requirement: the plan says which bodies are in contact, and names a scene body that the
// mechanics module does not move (others pass through it).
TEST(BodyContact, PlanNamesTheContactAndTheBodiesOutsideIt) {
  const std::string scene =
      "materials: [{name: steel, density: 7800, elastic: {youngs_modulus: 200.0e+9, "
      "poisson_ratio: 0.3}}]\n"
      "bodies:\n"
      "  - {name: a, material: steel, spacing: 1.0e-3,\n"
      "     geometry: {type: box, min: [0, 0, 0], max: [2.0e-3, 2.0e-3, 2.0e-3]}}\n"
      "  - {name: b, material: steel, spacing: 1.0e-3,\n"
      "     geometry: {type: box, min: [0, 0, 3.0e-3], max: [2.0e-3, 2.0e-3, 5.0e-3]}}\n"
      "  - {name: c, material: steel, spacing: 1.0e-3,\n"
      "     geometry: {type: box, min: [0, 0, 6.0e-3], max: [2.0e-3, 2.0e-3, 8.0e-3]}}\n"
      "time: {end: 1.0e-6}\n";
  auto plan = [&](const std::string& mechanics) {
    Simulation sim(Input::loadString(scene + "modules: {mechanics: " + mechanics + "}\n", "p"));
    std::ostringstream os;
    sim.printPlan(os);
    return os.str();
  };
  const std::string all = plan("{}"), two = plan("{bodies: 'a, b'}");
  const std::string off = plan("{body_contact: false}");
  EXPECT_NE(all.find("contact between bodies: a, b, c (contact_gap 0.5"), std::string::npos) << all;
  EXPECT_EQ(all.find("not moved"), std::string::npos) << all;
  EXPECT_NE(two.find("contact between bodies: a, b ("), std::string::npos) << two;
  EXPECT_NE(two.find("body 'c' is not moved by mechanics: no contact with it"), std::string::npos)
      << two;
  EXPECT_EQ(off.find("contact between bodies"), std::string::npos) << off;
}

}  // namespace
}  // namespace tlsph
