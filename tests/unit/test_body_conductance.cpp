// Unit tests of the pairs of the contact conductance between two bodies
// (physics/thermal/body_conductance.hpp), on flat faces laid out by hand: the contact area
// against the faces' true overlap, the conservation and symmetry of the exchange, the gap, and
// the series resistance.
#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <random>

#include "physics/thermal/body_conductance.hpp"

namespace tlsph {
namespace {

// One layer of particles of spacing s filling the square [-L/2, L/2]^2 (shifted by `shift` in
// x and y) at height z, all on the face whose outward normal is (0, 0, up).
struct Face {
  std::vector<Vec3> x, normal;
  std::vector<Real> patch, resistance;
  std::vector<int> faces;
  std::vector<Index> particles;
  Real spacing = 0.0;
  Face(Real L, Real s, Real z, Real up, Real shift = 0.0, Real conductivity = 50.0) : spacing(s) {
    const int n = static_cast<int>(std::lround(L / s));
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b) {
        particles.push_back(static_cast<Index>(x.size()));
        x.emplace_back((a + 0.5) * s - L / 2 + shift, (b + 0.5) * s - L / 2 + shift, z);
        normal.emplace_back(0.0, 0.0, up);
        patch.push_back(s * s);
        faces.push_back(1);
        resistance.push_back(s / (2.0 * conductivity));
      }
  }
  BodyConductance::Side side() const {
    BodyConductance::Side d;
    d.x = &x, d.normal = &normal, d.patch = &patch, d.faces = &faces, d.resistance = &resistance;
    d.particles = &particles, d.spacing = spacing, d.size = x.size();
    return d;
  }
};

// A face of side La at spacing sa resting on one of side Lb at sb (touching: the centres half a
// spacing either side of z = 0).
struct Contact {
  Face top, bottom;
  Contact(Real La, Real sa, Real Lb, Real sb, Real shift = 0.0)
      : top(La, sa, 0.5 * sa, -1.0), bottom(Lb, sb, -0.5 * sb, 1.0, shift) {}
};

// Requirement: the contact area is the faces' overlap (the smaller face here) within 2.5 %, on
// matched, shifted, nested and unrelated lattices with spacings at most 2 apart (the mechanics'
// limit for bodies in contact), the lower face as wide or wider. The reference is the geometry
// itself: the face's area L^2. Measured: exact on a wider base for matched, shifted and nested
// lattices, 0.9992 and 0.9952 on a base of the same size, 0.988 and 0.978 for 0.25 mm on 0.2 mm
// and on 0.3 mm.
TEST(BodyConductance, ContactAreaIsTheFacesOverlap) {
  struct Case { const char* name; Real La, sa, Lb, sb, shift; };
  const Case cases[] = {
      {"matched", 2e-3, 0.25e-3, 2e-3, 0.25e-3, 0.0},
      {"matched, wider", 2e-3, 0.25e-3, 4e-3, 0.25e-3, 0.0},
      {"shifted half a spacing, wider", 2e-3, 0.25e-3, 4e-3, 0.25e-3, 0.125e-3},
      {"nested 2:1", 2e-3, 0.25e-3, 2e-3, 0.125e-3, 0.0},
      {"nested 2:1, wider", 2e-3, 0.25e-3, 4e-3, 0.125e-3, 0.0},
      {"0.25 on 0.2, wider", 2e-3, 0.25e-3, 4e-3, 0.2e-3, 0.0},
      {"0.25 on 0.3, wider", 2e-3, 0.25e-3, 4.2e-3, 0.3e-3, 0.0},
  };
  for (const Case& c : cases) {
    Contact k(c.La, c.sa, c.Lb, c.sb, c.shift);
    for (Face* f : {&k.top, &k.bottom}) std::fill(f->resistance.begin(), f->resistance.end(), 0.0);
    BodyConductance conductance(1000.0, 0.0);
    conductance.update(k.top.side(), k.bottom.side());
    const Real area = conductance.area(), face = c.La * c.La;
    std::printf("%-30s %4zu pairs, area / face %.5f\n", c.name, conductance.pairs().size(),
                area / face);
    EXPECT_NEAR(area / face, 1.0, 0.025) << c.name;
    // No particle conducts through more than its patch.
    std::vector<Real> a(k.top.x.size(), 0.0), b(k.bottom.x.size(), 0.0);
    for (const auto& p : conductance.pairs()) {
      const Real share = p.g / 1000.0;  // the pair's area (m^2): g = h a with r = 0
      a[p.i] += share, b[p.j] += share;
    }
    for (std::size_t i = 0; i < a.size(); ++i) EXPECT_LE(a[i], k.top.patch[i] * (1 + 1e-12));
    for (std::size_t j = 0; j < b.size(); ++j) EXPECT_LE(b[j], k.bottom.patch[j] * (1 + 1e-12));
  }
}

// Requirement: the exchange conserves heat (the diagonal and coupling parts sum to zero over
// both bodies for any temperatures), is the same whichever body is named first, and the heat
// rate is sum g (T_i - T_j).
TEST(BodyConductance, ExchangeConservesHeatAndIsSymmetric) {
  Contact k(2e-3, 0.25e-3, 4e-3, 0.2e-3, 0.03e-3);
  BodyConductance ab(5000.0, 0.0), ba(5000.0, 0.0);
  ab.update(k.top.side(), k.bottom.side());
  ba.update(k.bottom.side(), k.top.side());
  ASSERT_FALSE(ab.pairs().empty());
  EXPECT_EQ(ab.pairs().size(), ba.pairs().size());
  EXPECT_NEAR(ab.conductance(), ba.conductance(), 1e-12 * ab.conductance());
  std::mt19937 rng(7);
  std::uniform_real_distribution<Real> u(300.0, 900.0);
  std::vector<Real> Ta(k.top.x.size()), Tb(k.bottom.x.size());
  for (Real& t : Ta) t = u(rng);
  for (Real& t : Tb) t = u(rng);
  std::vector<Real> ca(Ta.size(), 0.0), cb(Tb.size(), 0.0), qa(Ta.size(), 0.0), qb(Tb.size(), 0.0);
  ab.addDiagonal(ca.data(), cb.data());
  ab.addCoupling(Ta.data(), Tb.data(), qa.data(), qb.data());
  Real intoA = 0.0, intoB = 0.0, scale = 0.0;
  for (std::size_t i = 0; i < Ta.size(); ++i) intoA += qa[i] - ca[i] * Ta[i], scale += qa[i];
  for (std::size_t j = 0; j < Tb.size(); ++j) intoB += qb[j] - cb[j] * Tb[j];
  EXPECT_NEAR(intoA + intoB, 0.0, 1e-13 * scale);
  EXPECT_NEAR(-intoA, ab.heatRate(Ta.data(), Tb.data()), 1e-12 * scale);
  // From B's side the same heat flows the other way.
  EXPECT_NEAR(ba.heatRate(Tb.data(), Ta.data()), -ab.heatRate(Ta.data(), Tb.data()), 1e-9 * scale);
}

// Requirement: faces apart by less than `gap` conduct, faces farther apart do not, touching
// faces conduct at gap 0, and overlapping ones (the mechanics' penalty presses them into each
// other) conduct too.
TEST(BodyConductance, GapDecidesWhichFacesConduct) {
  const Real s = 0.25e-3, gap = 0.05e-3;
  for (const Real apart : {-0.3 * s, 0.0, 0.5 * gap, 2.0 * gap}) {
    Face top(2e-3, s, 0.5 * s + apart, -1.0), bottom(2e-3, s, -0.5 * s, 1.0);
    BodyConductance withGap(1000.0, gap), touching(1000.0, 0.0);
    withGap.update(top.side(), bottom.side());
    touching.update(top.side(), bottom.side());
    EXPECT_EQ(withGap.pairs().empty(), apart > gap) << "faces " << apart << " m apart";
    EXPECT_EQ(touching.pairs().empty(), apart > 0.0) << "faces " << apart << " m apart";
  }
}

// Requirement: the conductance of a pair is its area over 1/h plus the two half-particle
// conduction resistances: for matched lattices and h -> infinity, the face's k / s.
TEST(BodyConductance, LargeConductanceGivesTheConductionBetweenTheCentres) {
  const Real s = 0.25e-3, k = 50.0, L = 2e-3;
  Contact c(L, s, L, s);
  for (const Real h : {1e3, 1e12}) {
    BodyConductance conductance(h, 0.0);
    conductance.update(c.top.side(), c.bottom.side());
    const Real series = conductance.area() / (1.0 / h + s / k);  // r = s / (2 k) each side
    EXPECT_NEAR(conductance.conductance(), series, 1e-12 * series) << "h " << h;
  }
}

// Requirement: once the buffers hold the run's largest interface, an update allocates nothing
// (it runs every coupling window): the pair list keeps its storage.
TEST(BodyConductance, UpdateKeepsItsBuffers) {
  Contact c(2e-3, 0.25e-3, 4e-3, 0.125e-3);
  BodyConductance conductance(1000.0, 0.0);
  conductance.update(c.top.side(), c.bottom.side());
  const void* storage = conductance.pairs().data();
  const std::size_t pairs = conductance.pairs().size();
  for (Vec3& p : c.top.x) p.z() += 1e-5;  // lifted apart, then back
  conductance.update(c.top.side(), c.bottom.side());
  EXPECT_TRUE(conductance.pairs().empty());
  for (Vec3& p : c.top.x) p.z() -= 1e-5;
  conductance.update(c.top.side(), c.bottom.side());
  EXPECT_EQ(conductance.pairs().size(), pairs);
  EXPECT_EQ(static_cast<const void*>(conductance.pairs().data()), storage);
}

}  // namespace
}  // namespace tlsph
