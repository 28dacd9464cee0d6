// Penalty contact with the rigid tools (physics/mechanics/tool_contact.hpp): the screened,
// blocked pass against the contact law evaluated particle by particle from its definition, and
// the tools' batched distances against their signed distances.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "physics/mechanics/tool_contact.hpp"
#include "unit/test_mechanics_fixtures.hpp"

namespace tlsph {
namespace {

using namespace tlsph::testing;

std::unique_ptr<Tool> tool(const std::string& text) {
  return ToolRegistry::instance().create(yaml(text));
}

// Points in a box around the origin, 1 cm across.
std::vector<Vec3> pointsAround(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<Real> u(-5e-3, 5e-3);
  std::vector<Vec3> p(n);
  for (Vec3& x : p) x = Vec3(u(rng), u(rng), u(rng));
  return p;
}

// Requirement: every shape's batched distances are its signed distances (round-off apart:
// the contact screens with them), also after the tool has moved. The box and the cylinder
// use the default (the per-point call): checked as a guard for a future override.
TEST(Tool, BatchedDistancesAreTheSignedDistances) {
  const char* shapes[] = {
      "{type: plane, name: p, point: [1.0e-3, 0, 0], normal: [1, 2, 3], velocity: [1, 0, -2]}",
      "{type: box, name: b, min: [-2.0e-3, -1.0e-3, 0], max: [2.0e-3, 1.0e-3, 3.0e-3]}",
      "{type: cylinder, name: c, base: [0, 0, -2.0e-3], axis: [0, 1, 1], radius: 1.5e-3, "
      "length: 4.0e-3}"};
  const std::vector<Vec3> p = pointsAround(1000, 7);
  for (const char* text : shapes) {
    std::unique_ptr<Tool> t = tool(text);
    t->move(1e-3);  // by (1, 0, -2) mm for the plane; the others stand still
    std::vector<Real> d(p.size());
    t->signedDistances(p.data(), p.size(), d.data());
    for (std::size_t k = 0; k < p.size(); ++k) {
      Vec3 normal;
      EXPECT_NEAR(d[k], t->signedDistance(p[k], normal), 1e-17) << text << ", point " << k;
    }
  }
}

// The contact law of tool_contact.hpp for one particle against one tool, written out: normal
// penalty k delta n with damping on approach, Coulomb friction on the relative tangential
// velocity capped by the force that stops it within dt (sticking: that force always).
struct Expected {
  Vec3 f = Vec3::Zero(), friction = Vec3::Zero();
  Real power = 0.0;  // of the friction at v
  bool touches = false;
};
// trial: the particle's trial velocity (the friction acts against its part relative to the
// tool).
Expected contactLaw(const Tool& tool, const Vec3& x, const Vec3& v, Real m, const Vec3& trial,
                    Real dt, Real k, Real radius, Real zeta) {
  Expected e;
  Vec3 n;
  const Real delta = radius - tool.signedDistance(x, n);
  if (delta <= 0.0) return e;
  e.touches = true;
  const Vec3 w = v - tool.velocity();
  const Real approach = -w.dot(n);  // > 0 towards the tool
  const Real fn = k * delta + (approach > 0.0 ? 2.0 * zeta * std::sqrt(k * m) * approach : 0.0);
  const Vec3 wTrial = trial - tool.velocity();
  const Vec3 wt = wTrial - wTrial.dot(n) * n;
  const Real slip = wt.norm();
  Real ft = 0.0;
  if (slip > 0.0 && tool.friction() != 0.0) {
    const Real stopping = m * slip / dt;
    ft = tool.friction() < 0.0 ? stopping : std::min(tool.friction() * fn, stopping);
  }
  e.friction = -(slip > 0.0 ? ft / slip : 0.0) * wt;
  e.f = fn * n + e.friction;
  e.power = -e.friction.dot(w);
  return e;
}

// Requirement: compute() gives every particle the sum over the tools of the contact law, its
// friction part (against the trial velocity, with random internal forces) and its power at the
// velocity of the compute and at another, each tool the sum of its forces, and counts the
// contacts, on any number of
// threads; the blocks of its screening (256 particles) do not show: 1000 particles (a partial
// last block), many of them near the tools, some just inside and just outside the contact
// radius. Tolerance: round-off (the compiler may fuse the law's multiply-adds differently
// here and in the library; whole runs check that the forces kept their bits).
TEST(ToolContact, EveryParticleGetsTheContactLawOfEveryTool) {
  std::vector<std::unique_ptr<Tool>> tools;
  tools.push_back(tool("{type: plane, name: wall, point: [0, 0, -4.0e-3], normal: [0.2, 0, 1], "
                       "velocity: [0, 0, 3], friction: 0.3}"));
  tools.push_back(tool("{type: cylinder, name: bar, base: [0, -5.0e-3, 2.0e-3], axis: [0, 1, 0], "
                       "radius: 1.0e-3, length: 1.0e-2, friction: -1}"));
  tools.push_back(tool("{type: box, name: die, min: [3.0e-3, -1, -1], max: [4.0e-3, 1, 1]}"));
  const ContactParameters params{1.5, 0.5, 0.1};
  const Real E = 200e9, spacing = 0.5e-3, dt = 2e-8;
  const ToolContact contact(params, E, spacing);
  const Real k = params.penalty * E * spacing, radius = params.gap * spacing;

  const std::size_t n = 1000;
  std::vector<Vec3> x = pointsAround(n, 11), v(n);
  std::mt19937 rng(5);
  std::uniform_real_distribution<Real> u(-20.0, 20.0);
  for (Vec3& vi : v) vi = Vec3(u(rng), u(rng), u(rng));
  std::vector<Real> mass(n);
  for (std::size_t i = 0; i < n; ++i) mass[i] = 1e-6 * (1.0 + 0.001 * i);
  std::vector<Vec3> g(n);  // trial velocities: v changed by up to 20 m/s by internal forces
  for (std::size_t i = 0; i < n; ++i) g[i] = v[i] + Vec3(u(rng), u(rng), u(rng));
  // Particles just inside and just outside the contact radius of the wall.
  const Vec3 wallNormal = Vec3(0.2, 0, 1).normalized();
  for (std::size_t i = 0; i < 40; ++i) {
    const Real d = radius * (1.0 + (i % 2 ? 1e-12 : -1e-12) * (1 + i));
    const Vec3 onWall = Vec3(0, 0, -4.0e-3) + Vec3(1e-4 * i, 2e-4 * i, 0);
    x[100 + 7 * i] = onWall + (d - (onWall - Vec3(0, 0, -4.0e-3)).dot(wallNormal)) * wallNormal;
  }

  std::vector<Vec3> fExpected(n, Vec3::Zero()), frictionExpected(n, Vec3::Zero());
  std::vector<Real> powerExpected(n, 0.0), powerLater(n, 0.0);
  const Vec3 later(1.0, -2.0, 0.5);  // a velocity of every particle after a kick
  std::vector<Vec3> toolExpected(tools.size(), Vec3::Zero());
  long contactsExpected = 0;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t t = 0; t < tools.size(); ++t) {
      const Expected e =
          contactLaw(*tools[t], x[i], v[i], mass[i], g[i], dt, k, radius, params.damping);
      fExpected[i] += e.f;
      frictionExpected[i] += e.friction;
      powerExpected[i] += e.power;
      powerLater[i] -= e.friction.dot(later - tools[t]->velocity());
      toolExpected[t] += e.f;
      contactsExpected += e.touches;
    }
  ASSERT_GT(contactsExpected, 60);  // the test means something
  ASSERT_LT(contactsExpected, static_cast<long>(n) / 2);

  const int before = omp_get_max_threads();
  for (int threads : {1, 2, 3}) {
    omp_set_num_threads(threads);
    std::vector<Vec3> f(n, Vec3::Constant(7.0));  // overwritten, not added to
    std::vector<Real> toolSum(3 * tools.size(), 7.0);
    ToolFriction friction;
    friction.force.assign(n, Vec3::Constant(7.0));
    friction.toolPower.assign(n, 7.0);
    const long contacts = contact.compute(tools, x, v, mass, g, dt, f, toolSum.data(), friction);
    EXPECT_EQ(contacts, contactsExpected) << threads << " threads";
    for (std::size_t i = 0; i < n; ++i) {
      EXPECT_LE((f[i] - fExpected[i]).norm(), 1e-13 * (1.0 + fExpected[i].norm()))
          << "particle " << i << ", " << threads << " threads";
      EXPECT_LE((friction.force[i] - frictionExpected[i]).norm(),
                1e-13 * (1.0 + frictionExpected[i].norm())) << i;
      EXPECT_NEAR(friction.power(i, v[i]), powerExpected[i],
                  1e-12 * (1.0 + std::abs(powerExpected[i]))) << i;
      EXPECT_NEAR(friction.power(i, later), powerLater[i], 1e-12 * (1.0 + std::abs(powerLater[i])))
          << i;
    }
    for (std::size_t t = 0; t < tools.size(); ++t)
      EXPECT_LE((Vec3(toolSum[3 * t], toolSum[3 * t + 1], toolSum[3 * t + 2]) - toolExpected[t])
                    .norm(),
                1e-10 * (1.0 + toolExpected[t].norm()))
          << "tool " << t << ", " << threads << " threads";
  }
  omp_set_num_threads(before);
}

// A plane z = 0 whose batched distances read `bias` farther than its exact ones: the most a
// shape's signedDistances may be off by is round-off; this one is off by far more.
class BiasedPlane : public Tool {
 public:
  explicit BiasedPlane(Real bias)
      : Tool(yaml("{name: biased, friction: 0.2}")
                 .validated(Tool::baseSchema("biased-plane", "a test plane"))),
        bias_(bias) {}
  Real signedDistance(const Vec3& p, Vec3& normal) const override {
    normal = Vec3(0, 0, 1);
    return p.z();
  }
  void signedDistances(const Vec3* p, std::size_t n, Real* d) const override {
    for (std::size_t k = 0; k < n; ++k) d[k] = p[k].z() + bias_;
  }

 private:
  Real bias_;
};

// Requirement: the screening misses no contact when the batched distances are off by up to
// 1e-7 spacings (round-off is 10^-16 of the coordinates), also with a zero contact gap,
// where the contact radius gives no margin: particles 1e-9 spacings inside the contact
// radius and 1e-9 outside, against the contact law. (A bias of 1e-5 spacings, beyond that
// margin, does hide the inner ones: the test reaches the screening.)
TEST(ToolContact, ScreeningMissesNoContactWithinItsMargin) {
  const Real E = 200e9, spacing = 0.5e-3, dt = 2e-8;
  for (Real gap : {0.5, 0.0}) {
    const ContactParameters params{1.0, gap, 0.0};
    const ToolContact contact(params, E, spacing);
    const Real k = params.penalty * E * spacing, radius = gap * spacing;
    std::vector<Vec3> x;
    for (int i = 0; i < 300; ++i)  // alternately just inside and just outside
      x.emplace_back(1e-5 * i, 0.0, radius + (i % 2 ? 1e-9 : -1e-9) * spacing);
    const std::vector<Vec3> v(x.size(), Vec3(1.0, 0.0, -2.0));
    const std::vector<Real> mass(x.size(), 1e-6);
    const std::vector<Vec3> g(x.size(), Vec3(-49.0, 20.0, -2.0));  // trial velocities
    for (Real bias : {0.0, 1e-7 * spacing, 1e-5 * spacing}) {
      std::vector<std::unique_ptr<Tool>> tools;
      tools.push_back(std::make_unique<BiasedPlane>(bias));
      std::vector<Vec3> f(x.size());
      std::vector<Real> toolSum(3);
      ToolFriction friction;
      friction.resize(x.size());
      const long contacts = contact.compute(tools, x, v, mass, g, dt, f, toolSum.data(), friction);
      long expected = 0;
      for (std::size_t i = 0; i < x.size(); ++i) {
        const Expected e = contactLaw(*tools[0], x[i], v[i], mass[i], g[i], dt, k, radius, 0.0);
        expected += e.touches;
        if (bias < 1e-6 * spacing) {
          EXPECT_LE((f[i] - e.f).norm(), 1e-13 * (1.0 + e.f.norm()))
              << "gap " << gap << ", bias " << bias << ", particle " << i;
          EXPECT_NEAR(friction.power(i, v[i]), e.power, 1e-12 * (1.0 + std::abs(e.power)))
              << gap << " " << bias << " " << i;
        }
      }
      ASSERT_EQ(expected, 150) << "gap " << gap;
      if (bias < 1e-6 * spacing)
        EXPECT_EQ(contacts, expected) << "gap " << gap << ", bias " << bias;
      else
        EXPECT_EQ(contacts, 0) << "gap " << gap << ", bias " << bias;
    }
  }
}

// Requirement: without tools every particle's contact force is zero.
TEST(ToolContact, NoToolsNoForces) {
  const ToolContact contact(ContactParameters{}, 200e9, 1e-3);
  const std::vector<std::unique_ptr<Tool>> none;
  const std::vector<Vec3> x = pointsAround(300, 3), v(300, Vec3(1, 2, 3));
  const std::vector<Real> mass(300, 1e-6);
  std::vector<Vec3> f(300, Vec3::Constant(1.0));
  ToolFriction noFriction;
  const std::vector<Vec3> internal(300, Vec3(4, 5, 6));
  EXPECT_EQ(contact.compute(none, x, v, mass, internal, 1e-8, f, nullptr, noFriction), 0);
  for (std::size_t i = 0; i < x.size(); ++i) EXPECT_EQ(f[i], Vec3::Zero()) << i;
}

}  // namespace
}  // namespace tlsph
