// Coulomb's law of friction at the penalty contacts (contact_law.hpp), against the law itself:
// a contact that slides carries mu times its normal force, and one whose tangential force stays
// below that does not slide. A steel block (elastic, 4 x 4 x 2 mm at 0.5 mm spacing) is held at
// its top layer while what is under it, a rigid die or a second block, moves sideways and
// presses up at 0.02 m/s. The friction's trial velocity includes the particles' internal
// forces; without them (before session 25) the friction was capped at the particles' momentum
// m |v| / dt: measured ratios of 0.02 for 0.3 at 0.05 m/s on the die, 0.01 for 0.3 between
// the bodies, and a block that should stick slid. Then the trial's prescribed components, and
// particles with several pairs.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "framework/simulation.hpp"
#include "history_column.hpp"
#include "run_quietly.hpp"
#include "scratch_path.hpp"

using namespace tlsph;

namespace {

const std::string kHeldBlock =
    "materials:\n"
    "  - name: steel\n"
    "    density: 7850\n"
    "    elastic: {youngs_modulus: 200.0e+9, poisson_ratio: 0.3}\n"
    "bodies:\n"
    "  - name: block\n"
    "    material: steel\n"
    "    geometry: {type: box, min: [0, 0, 0], max: [4.0e-3, 4.0e-3, 2.0e-3]}\n"
    "    spacing: 0.5e-3\n"
    "    sets:\n"
    "      - {name: top, region: {type: box, min: [-1, -1, 1.75e-3], max: [1, 1, 1]}}\n"
    "      - {name: bottom, region: {type: box, min: [-1, -1, -1], max: [1, 1, 0.25e-3]}}\n"
    "      - {name: y0, region: {type: box, min: [-1, -1, -1], max: [1, 0.25e-3, 1]}}\n"
    "      - {name: y1, region: {type: box, min: [-1, 3.75e-3, -1], max: [1, 1, 1]}}\n";
// A second block under the held one, exactly touching it (its sets follow in each test).
const std::string kBase =
    "  - name: base\n"
    "    material: steel\n"
    "    geometry: {type: box, min: [0, 0, -2.0e-3], max: [4.0e-3, 4.0e-3, 0]}\n"
    "    spacing: 0.5e-3\n";
const std::string kRun =
    "time: {end: 1.0e-4}\n"
    "output: {frames: false, checkpoint: false, history_every_steps: 20}\n";

// A plane die under the held block, moving at (vx, 0, 0.02) m/s with friction mu; `more`: more
// boundary conditions.
std::string dieCase(double vx, double mu, const std::string& more = "") {
  return kHeldBlock +
         "tools:\n"
         "  - {type: plane, name: die, point: [0, 0, 0], normal: [0, 0, 1],\n"
         "     velocity: [" + std::to_string(vx) + ", 0, 0.02], friction: " +
         std::to_string(mu) + "}\n"
         "modules:\n"
         "  mechanics:\n"
         "    boundary_conditions:\n"
         "      - {body: block, set: top, fixed: true}\n" +
         more + kRun;
}

// A run and its history's ratio of the force columns x / z from the second quarter of the
// run on (by then the normal force has grown to 1 kN or more).
struct FrictionRun {
  std::unique_ptr<Simulation> sim;
  std::vector<double> ratio;
};
FrictionRun forceRatios(const std::string& c, const std::string& name, const std::string& column) {
  FrictionRun run{std::make_unique<Simulation>(Input::loadString(c, name + ".yaml")), {}};
  tlsph::testing::runQuietly(*run.sim, name);
  const auto out = tlsph::testing::scratchPath("test_" + name);
  const auto fx = tlsph::testing::historyColumn(out, column + "_force_x [N]");
  const auto fz = tlsph::testing::historyColumn(out, column + "_force_z [N]");
  for (std::size_t r = fx.size() / 4; r < fx.size(); ++r) run.ratio.push_back(fx[r] / fz[r]);
  return run;
}

// The largest x-slip of the block's bottom layer against a surface that moved by `shift` along
// x, and the layer's particle count.
std::pair<Real, int> bottomSlip(const Body& b, Real shift) {
  Real slip = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < b.size(); ++i)
    if (b.X()[i].z() < 0.3e-3) {
      slip = std::max(slip, std::abs(b.x()[i].x() - b.X()[i].x() - shift));
      ++n;
    }
  return {slip, n};
}

// The smallest and largest |ratio|.
std::pair<double, double> range(const std::vector<double>& ratio) {
  double lo = 1e9, hi = -1e9;
  for (double r : ratio) lo = std::min(lo, std::abs(r)), hi = std::max(hi, std::abs(r));
  return {lo, hi};
}

}  // namespace

// Requirement: a die sliding under the block drags it with mu times the normal force, however
// slowly it slides: 1 m/s and 0.05 m/s (the particles' momentum m v / dt at 0.05 m/s is 1/20
// of mu f_n by the end). Coulomb's law bounds the ratio by mu; sliding all over the face it
// reaches it. Tolerance 1 %: the face's trailing edge, where the particles stick for a while
// (measured 0.3 % below mu at 0.05 m/s, 1e-5 at 1 m/s).
TEST(CoulombFriction, SlidingDieDragsWithMuTimesTheNormalForce) {
  const double mu = 0.3;
  for (double vx : {1.0, 0.05}) {
    const FrictionRun run = forceRatios(dieCase(vx, mu), "coulomb_die", "die");
    ASSERT_GT(run.ratio.size(), 10u);
    const auto [lo, hi] = range(run.ratio);
    std::printf("die at %.2f m/s: |F_x| / F_z from %.5f to %.5f (mu %.2f)\n", vx, lo, hi, mu);
    EXPECT_LE(hi, mu * (1.0 + 1e-9)) << vx << " m/s: above Coulomb's bound";
    EXPECT_GE(lo, 0.99 * mu) << vx << " m/s";
  }
}

// Requirement: below the friction limit the contact sticks. The die moves sideways at 0.01 m/s
// with friction 1.0: the shear the held block puts up stays near 0.2 of the normal force, so
// the block's bottom layer must move with the die, 1 um by the end. Measured slip: 7e-4 of
// that, in the first steps while the normal force is still building up; asserted below 1 %
// (the old law let the face slide, with the force ratio falling to 0.004).
TEST(CoulombFriction, DieBelowTheFrictionLimitCarriesTheBlockWithIt) {
  const FrictionRun run = forceRatios(dieCase(0.01, 1.0), "coulomb_stick", "die");
  const double hi = range(run.ratio).second;
  const Real dieShift = 0.01 * 1e-4;
  const auto [slipMax, n] = bottomSlip(*run.sim->scene().bodies[0], dieShift);
  std::printf("stick: |F_x| / F_z at most %.4f (mu 1), bottom layer (%d particles) slips at "
              "most %.3g m against the die's %.3g m\n", hi, n, slipMax, dieShift);
  ASSERT_EQ(n, 64);
  EXPECT_LT(hi, 0.5) << "the test needs the tangential force well below the limit";
  EXPECT_LT(slipMax, 1e-2 * dieShift);
}

// Requirement: the same law between two bodies: the held block over a second block whose
// bottom layer moves at (0.05, 0, 0.02) m/s, body_friction 0.3. The pair forces are between
// particles, so the face is a lattice sliding over a lattice; in the 2.5 um it slides the
// bumps tilt the pair normals by a few tenths of a degree. Tolerance 3 % (measured 0.292 to
// 0.299).
TEST(CoulombFriction, SlidingBodyDragsWithMuTimesTheNormalForce) {
  const std::string c =
      kHeldBlock + kBase +
      "    sets: [{name: feet, region: {type: box, min: [-1, -1, -1], max: [1, 1, -1.75e-3]}}]\n"
      "modules:\n"
      "  mechanics:\n"
      "    body_friction: 0.3\n"
      "    boundary_conditions:\n"
      "      - {body: block, set: top, fixed: true}\n"
      "      - {body: base, set: feet, velocity: [0.05, 0, 0.02]}\n" +
      kRun;
  const auto [lo, hi] = range(forceRatios(c, "coulomb_bodies", "contact_block_base").ratio);
  std::printf("bodies: |F_x| / F_z from %.5f to %.5f (mu 0.3)\n", lo, hi);
  EXPECT_LE(hi, 0.3 * 1.03);
  EXPECT_GE(lo, 0.3 * 0.97);
}

// Requirement: prescribed velocity components do not bend the friction. With vy = 0 on the
// block's two y faces (symmetry planes across the sliding), those particles' internal forces
// in y are reactions that the kick overrides; the friction's trial velocity has the same
// components imposed. Before the constraints entered the trial, the ratio was 0.265-0.277 at
// 0.05 m/s.
TEST(CoulombFriction, PrescribedComponentsLeaveTheFrictionAtMu) {
  const std::string planes = "      - {body: block, set: y0, vy: 0}\n"
                             "      - {body: block, set: y1, vy: 0}\n";
  const auto [lo, hi] =
      range(forceRatios(dieCase(0.05, 0.3, planes), "coulomb_planes", "die").ratio);
  std::printf("die at 0.05 m/s, vy = 0 on the y faces: |F_x| / F_z from %.5f to %.5f\n", lo, hi);
  EXPECT_LE(hi, 0.3 * (1.0 + 1e-9));
  EXPECT_GE(lo, 0.99 * 0.3);
}

// Requirement: friction only dissipates, also where a particle has several pairs. A block at
// 0.5 mm over a base at 0.25 mm, staggered, so that each of the block's face particles touches
// four of the base's, with body_friction 1 (the base dragged at 0.01 m/s and pressed at
// 0.05 m/s): the friction dissipation must never fall. With each pair given the particle's
// whole mass for its stick force, the four pairs stopped the sliding about three times over:
// it reversed and grew, and the dissipation fell to -7.1e-4 J.
TEST(CoulombFriction, FrictionOnlyDissipatesWithSeveralPairsPerParticle) {
  const std::string c =
      kHeldBlock +
      "  - name: base\n"
      "    material: steel\n"
      "    geometry: {type: box, min: [0, 0, -0.9595e-3], max: [4.0e-3, 4.0e-3, 0.0405e-3]}\n"
      "    spacing: 0.25e-3\n"
      "    sets: [{name: feet, region: {type: box, min: [-1, -1, -1], max: [1, 1, -0.7595e-3]}}]\n"
      "modules:\n"
      "  mechanics:\n"
      "    body_friction: 1.0\n"
      "    boundary_conditions:\n"
      "      - {body: block, set: top, fixed: true}\n"
      "      - {body: base, set: feet, velocity: [0.01, 0, 0.05]}\n" +
      kRun;
  Simulation sim(Input::loadString(c, "coulomb_several.yaml"));
  tlsph::testing::runQuietly(sim, "coulomb_several");
  const auto out = tlsph::testing::scratchPath("test_coulomb_several");
  const auto d = tlsph::testing::historyColumn(out, "friction_dissipation [J]");
  ASSERT_GT(d.size(), 10u);
  double fall = 0.0;
  for (std::size_t r = 1; r < d.size(); ++r) fall = std::max(fall, d[r - 1] - d[r]);
  std::printf("several pairs: friction dissipation %.4g J at the end, largest fall %.3g J\n",
              d.back(), fall);
  EXPECT_GT(d.back(), 0.0);
  EXPECT_LE(fall, 1e-9 * d.back());
}

// Requirement: a body whose contact particles have their velocity prescribed in full drags like
// a tool: the held block over a base moving as a whole at (0.01, 0, 0.02) m/s, body_friction 1,
// sticks, as on the die of DieBelowTheFrictionLimitCarriesTheBlockWithIt. The friction cannot
// move a prescribed particle, so the force that stops the sliding takes only the free one's
// mass; with the reduced mass of both it was half that, and the face slid: its bottom layer
// moved 0.012 um of the base's 1 um.
TEST(CoulombFriction, BodyWithAPrescribedFaceCarriesTheBlockWithIt) {
  const std::string c =
      kHeldBlock + kBase +
      "modules:\n"
      "  mechanics:\n"
      "    body_friction: 1.0\n"
      "    boundary_conditions:\n"
      "      - {body: block, set: top, fixed: true}\n"
      "      - {body: base, set: all, velocity: [0.01, 0, 0.02]}\n" +
      kRun;
  const FrictionRun run = forceRatios(c, "coulomb_prescribed", "contact_block_base");
  const Real shift = 0.01 * 1e-4;
  const auto [slipMax, n] = bottomSlip(*run.sim->scene().bodies[0], shift);
  ASSERT_EQ(n, 64);
  std::printf("prescribed base: |F_x| / F_z at most %.4f (mu 1), bottom layer slips at most "
              "%.3g m against the base's %.3g m\n", range(run.ratio).second, slipMax, shift);
  EXPECT_LT(range(run.ratio).second, 0.5);
  EXPECT_LT(slipMax, 1e-2 * shift);
}
