// The force pass over undirected pairs (internal_force.cpp) against the pair formulas of
// method.md §2 evaluated directly, per particle over every directed pair of the graph: the
// stress term V_i V_j (P_i L_i^-1 + P_j L_j^-1) g_ij, and the hourglass and viscosity terms
// written out from their definitions (hourglass_control.hpp, artificial_viscosity.hpp). Also:
// with 2, 3 and 4 threads the result is the same, to round-off.
#include <gtest/gtest.h>
#include <omp.h>

#include <random>
#include <stdexcept>
#include <string>
#include <utility>

#include "framework/row_blocks.hpp"
#include "framework/undirected_pairs.hpp"
#include "physics/mechanics/deformation_gradient.hpp"
#include "physics/mechanics/internal_force.hpp"
#include "test_mechanics_fixtures.hpp"

namespace tlsph {
namespace {

using testing::elasticSteel;
using testing::makeBody;

TEST(UndirectedPairs, EveryDirectedPairOnceFromItsSmallerIndex) {
  auto body = makeBody("b", "{type: box, min: [0, 0, 0], max: [3e-3, 2e-3, 2e-3]}", 0.5e-3,
                       elasticSteel());
  const NeighbourGraph& g = body->graph();
  const UndirectedPairs u = UndirectedPairs::build(g);
  ASSERT_EQ(2 * u.numPairs(), g.numPairs());
  Offset expect = 0;
  std::size_t seen = 0;
  u.forEach(g, [&](Index i, Index j, Offset k, Offset p) {
    EXPECT_LT(i, j);
    EXPECT_EQ(g.neighbours[k], j);
    EXPECT_EQ(p, expect++);  // numbered in order, no gaps
    ++seen;
  });
  EXPECT_EQ(seen, u.numPairs());
}

// The loops' prefetch schedules follow the rows each loop reads: the force pass its undirected
// rows, the deformation gradient its whole rows (prefetch_schedule.hpp). A mix-up would only
// cost time, so it is checked here. The body is a lattice in fill order (x fastest) with
// layers of 4900 particles, so that the rows one layer apart, which share neighbours, are
// further apart than the window (4096): on a smaller body both schedules list each particle
// at its first read and would agree.
TEST(PrefetchSchedule, EachPairLoopPrefetchesForTheRowsItReads) {
  auto body = makeBody("b", "{type: box, min: [0, 0, 0], max: [35e-3, 35e-3, 1.5e-3]}", 0.5e-3,
                       elasticSteel());
  const NeighbourGraph& g = body->graph();
  ASSERT_GT(g.numParticles(), static_cast<std::size_t>(PrefetchSchedule::kDefaultWindow));
  const UndirectedPairs u = UndirectedPairs::build(g);
  const PrefetchSchedule undirected = PrefetchSchedule::build(g, u.first.data());
  const PrefetchSchedule directed = PrefetchSchedule::build(g, nullptr);
  ASSERT_NE(undirected.particles, directed.particles);  // the checks below can tell them apart
  const InternalForce force(*body, HourglassControl(*body, 0.0),
                            ArtificialViscosity(*body, 1.0, 0.0));
  EXPECT_EQ(force.prefetchSchedule().particles, undirected.particles);
  EXPECT_EQ(DeformationGradient(*body).prefetchSchedule().particles, directed.particles);
}

struct Forces {
  std::vector<Vec3> stress, hourglass, viscous;
};

// Direct evaluation over directed pairs, from the formulas (no undirected view, no sharing).
Forces reference(const Body& body, const ForceState& s, Real alphaHg, Real alphaAv, Real betaAv) {
  const NeighbourGraph& g = body.graph();
  const auto& X = body.X();
  const auto& V = body.V();
  const Real h = body.h();
  const Index n = static_cast<Index>(body.size());
  Forces f{std::vector<Vec3>(n, Vec3::Zero()), std::vector<Vec3>(n, Vec3::Zero()),
           std::vector<Vec3>(n, Vec3::Zero())};
  for (Index i = 0; i < n; ++i)
    for (Offset k = g.begin(i); k < g.end(i); ++k) {
      const Index j = g.neighbours[k];
      const Vec3 gij = body.gradient().g(k);
      f.stress[i] += (V[j] * s.B[i] + V[i] * s.B[j]) * gij;  // B = V P L^-1
      const Vec3 Xij = X[j] - X[i], xij = s.x[j] - s.x[i];
      const Real r0 = Xij.norm(), r = xij.norm();
      const Real M = 0.5 * (s.hourglassModulus[i] + s.hourglassModulus[j]);
      const Real delta = ((s.F[i] + s.F[j]) * Xij - 2.0 * xij).dot(xij) / r;
      f.hourglass[i] += -(0.5 * alphaHg) * M * V[i] * V[j] * body.kernel().value(r0) /
                        (r0 * r0) * delta * xij / r;
      const Vec3 xr = -xij, vr = s.v[i] - s.v[j];  // x_i - x_j, v_i - v_j
      const Real dot = vr.dot(xr);
      if (dot < 0.0) {
        const Real mu = h * dot / (r * r + 0.01 * h * h);
        const Real rho = 0.5 * (s.rho[i] + s.rho[j]), c = 0.5 * (s.c[i] + s.c[j]);
        const Real Pi = (-alphaAv * c * mu + betaAv * mu * mu) / rho;
        f.viscous[i] += s.mass[i] * s.mass[j] * Pi * gij.norm() * xr / r;
      }
    }
  return f;
}

// Parameter: an irregular cloud of unequal volumes (true), whose gradients the body stores one
// per pair, or the lattice (false), of one volume, whose gradients it stores as one-byte
// indices into a table (corrected_gradient.hpp): the pair loops are run on both forms, and
// with V_j inside the sum and taken out of it (Body::uniformVolume).
class InternalForcePairs : public ::testing::TestWithParam<bool> {
 protected:
  void SetUp() override {
    body = makeBody("b", "{type: cylinder, radius: 1.5e-3, length: 3e-3}", 0.4e-3,
                    elasticSteel(), 1.2, 293.0, GetParam() ? 0.1 : 0.0, GetParam() ? 0.3 : 0.0);
    ASSERT_EQ(body->gradient().compact(), !GetParam());
    ASSERT_EQ(body->uniformVolume() > 0.0, !GetParam());
    ASSERT_EQ(commonValue(body->m()) > 0.0, !GetParam());  // one mass: the force pass's constant
    const std::size_t n = body->size();
    std::mt19937 gen(7);
    std::uniform_real_distribution<Real> u(-1.0, 1.0);
    x = body->X();
    v.resize(n);
    F.resize(n);
    B.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      Mat3 G;
      for (int a = 0; a < 9; ++a) G(a) = 0.05 * u(gen);
      F[i] = Mat3::Identity() + G;
      x[i] = F[i] * body->X()[i] + 0.02 * body->spacing() * Vec3(u(gen), u(gen), u(gen));
      v[i] = Vec3(u(gen), u(gen), u(gen));
      for (int a = 0; a < 9; ++a) B[i](a) = u(gen);
    }
    mass = body->m();
    c.assign(n, 5000.0);
    rho.resize(n);
    M.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      rho[i] = 7850.0 * (1.0 + 0.1 * u(gen));
      M[i] = 2e11 * (1.0 + 0.5 * u(gen));
    }
  }
  ForceState state() const { return ForceState{x, v, F, B, mass, c, rho, M, commonValue(mass)}; }

  std::unique_ptr<Body> body;
  std::vector<Vec3> x, v;
  std::vector<Mat3> F, B;
  std::vector<Real> mass, c, rho, M;
};

Real worst(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  Real scale = 0.0, err = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    scale = std::max(scale, b[i].norm());
    err = std::max(err, (a[i] - b[i]).norm());
  }
  return err / scale;
}

// Both row loops of InternalForce::compute: the general one (hourglass on) and the two-phase
// one for viscosity without hourglass control (the shipped Taylor case), whose coefficients
// take a shorter form without the quadratic term (beta = 0, the default).
TEST_P(InternalForcePairs, MatchesTheDirectedPairFormulas) {
  for (const auto& [alphaHg, betaAv] : {std::pair{10.0, 2.0}, {0.0, 2.0}, {0.0, 0.0}}) {
    SCOPED_TRACE("hourglass " + std::to_string(alphaHg) + ", beta " + std::to_string(betaAv));
    const Real alphaAv = 0.7;
    const InternalForce force(*body, HourglassControl(*body, alphaHg),
                              ArtificialViscosity(*body, alphaAv, betaAv));
    ParticleForces out;
    out.resize(body->size());
    force.compute(*body, state(), out);
    const Forces ref = reference(*body, state(), alphaHg, alphaAv, betaAv);
    std::vector<Vec3> stress(body->size());
    for (std::size_t i = 0; i < stress.size(); ++i)
      stress[i] = out.total[i] - out.hourglass[i] - out.viscous[i];
    // Single-precision pair coefficients (hourglass, viscosity): 1e-7 relative at most.
    EXPECT_LT(worst(stress, ref.stress), 1e-12) << alphaHg;
    if (alphaHg > 0.0) EXPECT_LT(worst(out.hourglass, ref.hourglass), 1e-6);
    else
      for (const Vec3& h : out.hourglass) EXPECT_EQ(h.norm(), 0.0);
    EXPECT_LT(worst(out.viscous, ref.viscous), 1e-6) << alphaHg;
    // Each pair applied antisymmetrically: the forces sum to zero to round-off.
    Vec3 sum = Vec3::Zero();
    Real scale = 0.0;
    for (const Vec3& f : out.total) {
      sum += f;
      scale += f.norm();
    }
    EXPECT_LT(sum.norm(), 1e-13 * scale) << alphaHg;
  }
}

// Threads: both loops' shared accumulators with the threads' spills (internal_force.hpp),
// against one thread and against the formulas. With 4 threads the first block's rows reach
// past the next block, so its spill feeds two later threads (checked). Changing the team
// rebuilds the split; a second call with a team reuses it and must zero what the first left,
// and give the same bits (the sum's order does not depend on scheduling).
TEST_P(InternalForcePairs, AnyThreadCountGivesTheSameForces) {
  for (const Real alphaHg : {10.0, 0.0}) {
    const InternalForce force(*body, HourglassControl(*body, alphaHg),
                              ArtificialViscosity(*body, 0.7, 2.0));
    const Forces ref = reference(*body, state(), alphaHg, 0.7, 2.0);
    const UndirectedPairs pairs = UndirectedPairs::build(body->graph());
    const RowBlocks four = RowBlocks::build(body->graph(), pairs, 4, 4);
    ASSERT_GT(four.spillInto(0, 1).second, four.spillInto(0, 1).first);
    ASSERT_GT(four.spillInto(0, 2).second, four.spillInto(0, 2).first);
    ParticleForces one;
    const int before = omp_get_max_threads();
    omp_set_num_threads(1);
    force.compute(*body, state(), one);
    for (const int threads : {2, 3, 4, 2}) {
      SCOPED_TRACE("hourglass " + std::to_string(alphaHg) + ", " + std::to_string(threads) +
                   " threads");
      ParticleForces first, many;
      omp_set_num_threads(threads);
      force.compute(*body, state(), first);
      many = first;
      force.compute(*body, state(), many);
      omp_set_num_threads(before);
      for (std::size_t i = 0; i < many.total.size(); ++i) {
        ASSERT_EQ(many.total[i], first.total[i]) << "particle " << i;
        ASSERT_EQ(many.viscous[i], first.viscous[i]) << "particle " << i;
      }
      EXPECT_LT(worst(many.total, one.total), 1e-13);
      if (alphaHg > 0.0) EXPECT_LT(worst(many.hourglass, one.hourglass), 1e-13);
      EXPECT_LT(worst(many.viscous, one.viscous), 1e-13);
      // And the formulas, independently (tolerances of MatchesTheDirectedPairFormulas).
      std::vector<Vec3> stress(many.total.size());
      for (std::size_t i = 0; i < stress.size(); ++i)
        stress[i] = many.total[i] - many.hourglass[i] - many.viscous[i];
      EXPECT_LT(worst(stress, ref.stress), 1e-12);
      if (alphaHg > 0.0) EXPECT_LT(worst(many.hourglass, ref.hourglass), 1e-6);
      EXPECT_LT(worst(many.viscous, ref.viscous), 1e-6);
    }
  }
}

// The pass indexes the body it was built for: another body is refused, not run out of bounds.
TEST_P(InternalForcePairs, AnotherBodyIsRefused) {
  const InternalForce force(*body, HourglassControl(*body, 0.0),
                            ArtificialViscosity(*body, 0.7, 0.0));
  auto other = makeBody("other", "{type: box, min: [0, 0, 0], max: [1e-3, 1e-3, 1e-3]}", 0.4e-3,
                        elasticSteel());
  ASSERT_NE(other->size(), body->size());
  ParticleForces out;
  try {
    force.compute(*other, state(), out);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("'other' has " + std::to_string(other->size())), std::string::npos)
        << what;
    EXPECT_NE(what.find("built for a body of " + std::to_string(body->size())),
              std::string::npos)
        << what;
  }
}

INSTANTIATE_TEST_SUITE_P(GradientForms, InternalForcePairs, ::testing::Values(false, true),
                         [](const ::testing::TestParamInfo<bool>& p) {
                           return p.param ? "IrregularPlainGradients" : "LatticeCompactGradients";
                         });

}  // namespace
}  // namespace tlsph
