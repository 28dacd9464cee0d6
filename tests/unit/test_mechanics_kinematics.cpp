// Kinematics and the material point update of the mechanics module, driven kinematically
// (positions and velocities prescribed, no dynamics): patch test of F, objectivity of the stress
// update under a rigid rotation, and homogeneous compression against Johnson-Cook.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "physics/mechanics/deformation_gradient.hpp"
#include "physics/mechanics/stress_update.hpp"
#include "unit/test_mechanics_fixtures.hpp"

namespace tlsph {
namespace {

using testing::makeBody;
using testing::yaml;

Mat3 rotationZ(Real a) {
  return Eigen::AngleAxisd(a, Vec3::UnitZ()).toRotationMatrix();
}

// Requirement: F_i reproduces any affine deformation exactly, at the free surface too (the
// patch test of method.md §1). Reference: the imposed affine map; tolerance 1e-12 (round-off of
// sums of ~60 terms of order 1).
// On the lattice (gradients stored compact, one volume: V taken out of the sum) and on
// irregular clouds (plain) of equal and of unequal volumes: the step's pair loop reads either
// form (corrected_gradient.hpp) and either volume case (Body::uniformVolume).
TEST(MechanicsKinematics, AffineDeformationIsExactEverywhere) {
  for (const auto& [jitter, spread] : {std::pair{0.0, 0.0}, {0.1, 0.0}, {0.1, 0.3}}) {
    SCOPED_TRACE(jitter > 0.0 ? (spread > 0.0 ? "irregular cloud, unequal volumes"
                                              : "irregular cloud")
                              : "lattice");
    auto body = makeBody("b", "{type: cylinder, radius: 0.002, length: 0.005}", 0.0005,
                         testing::elasticSteel(), 1.2, 293.0, jitter, spread);
    ASSERT_EQ(body->gradient().compact(), jitter == 0.0);
    ASSERT_EQ(body->uniformVolume() > 0.0, spread == 0.0);
    DeformationGradient dg(*body);
    Mat3 A;
    A << 1.1, 0.2, -0.1, 0.05, 0.9, 0.3, -0.2, 0.1, 1.3;
    const Vec3 c(0.01, -0.02, 0.03);
    std::vector<Vec3> x(body->size()), v(body->size());
    for (std::size_t i = 0; i < x.size(); ++i) {
      x[i] = A * body->X()[i] + c;
      v[i] = (A - Mat3::Identity()) * body->X()[i];
    }
    Real err = 0, errRate = 0;
    for (Index i = 0; i < static_cast<Index>(x.size()); ++i) {
      Mat3 F, Fdot;
      dg.deformation(body->graph(), i, x, F);
      dg.deformation(body->graph(), i, v, Fdot);
      err = std::max(err, (F - A).cwiseAbs().maxCoeff());
      errRate = std::max(errRate, (Fdot - (A - Mat3::Identity())).cwiseAbs().maxCoeff());
    }
    EXPECT_LT(err, 1e-12);
    EXPECT_LT(errRate, 1e-12);
  }
}

// Requirement: the mechanics step's rate of deformation, the chord (F(x^{n+1}) - F(x^n)) / dt
// of a drift x^{n+1} = x^n + dt v, is the velocity gradient sum over v (method.md §2), for a
// non-affine motion where neither is known in closed form. Reference: the velocity gradient
// from the framework's scalar corrected-gradient sum (CorrectedGradient::vectorGradient),
// which shares no code with the vectorised pair loop. Tolerance: the round-off of the difference,
// 1e-15 |F| / (v dt / h) with v dt / h ~ 1e-3 here, so 1e-10 relative to |Fdot|.
TEST(MechanicsKinematics, ChordOfTheDriftIsTheVelocityGradient) {
  auto body = makeBody("b", "{type: cylinder, radius: 0.002, length: 0.005}", 0.0005,
                       testing::elasticSteel());
  DeformationGradient dg(*body);
  const std::size_t n = body->size();
  const Real dt = 2.5e-8;
  std::vector<Vec3> x0(n), x1(n), v(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& X = body->X()[i];
    x0[i] = X + 1e-4 * Vec3(std::sin(900 * X.z()), X.x() * X.y() * 1e4, std::cos(700 * X.x()));
    v[i] = Vec3(20 * std::sin(1300 * X.y()), -15 * std::cos(800 * X.z()), 30 * X.x() / 0.002);
    x1[i] = x0[i] + dt * v[i];
  }
  Real worst = 0;
  for (Index i = 0; i < static_cast<Index>(n); ++i) {
    Mat3 F0, F1;
    dg.deformation(body->graph(), i, x0, F0);
    dg.deformation(body->graph(), i, x1, F1);
    const Mat3 Fdot = body->gradient().vectorGradient(i, v, body->V(), body->graph());
    worst = std::max(worst, ((F1 - F0) / dt - Fdot).norm() / Fdot.norm());
  }
  EXPECT_LT(worst, 1e-10);
}

// Requirement: a pre-stressed block rotated rigidly by 90 degrees carries its stress rotated
// with it, sigma = R sigma0 R^T (objectivity of the Jaumann update). Reference: R sigma0 R^T;
// required error < 1 % of |sigma0| (the bound). The Hughes-Winget update with the
// mid-step F is exact for rigid rotations, so the observed error is round-off.
TEST(MechanicsStressUpdate, RigidRotationRotatesTheStress) {
  auto body = makeBody("b", "{type: box, min: [0, 0, 0], max: [0.004, 0.003, 0.002]}", 0.0005,
                       testing::elasticSteel());
  const MechanicalMaterial mat = MechanicalMaterial::fromBody(*body);
  const StressUpdate update(mat);
  DeformationGradient dg(*body);
  Mat3 sigma0;
  sigma0 << 100e6, 30e6, -20e6, 30e6, -50e6, 10e6, -20e6, 10e6, 40e6;
  const std::size_t n = body->size();
  std::vector<MaterialPoint> mp(n);
  std::vector<Mat3> F(n, Mat3::Identity());
  for (std::size_t i = 0; i < n; ++i) {
    mp[i] = MaterialPoint{sigma0, 0.0, 1.0, 0.0, 0.0};
    mp[i].pressureOffset = -sigma0.trace() / 3.0;  // what the module does for a pre-stress
  }
  const int steps = 100;
  const Real dt = 1e-7, total = std::numbers::pi / 2;
  std::vector<Vec3> x(n), v(n);
  for (int s = 0; s < steps; ++s) {
    const Mat3 R0 = rotationZ(total * s / steps), R1 = rotationZ(total * (s + 1) / steps);
    for (std::size_t i = 0; i < n; ++i) {
      x[i] = R1 * body->X()[i];
      v[i] = (R1 - R0) * body->X()[i] / dt;  // the chord velocity of the drift
    }
    for (Index i = 0; i < static_cast<Index>(n); ++i) {
      Mat3 F1, Fdot;
      dg.deformation(body->graph(), i, x, F1);
      dg.deformation(body->graph(), i, v, Fdot);
      update.advance(mp[i], F[i], F1, Fdot, dt, 293.0, 0.0);
      F[i] = F1;
    }
  }
  const Mat3 R = rotationZ(total);
  const Mat3 expected = R * sigma0 * R.transpose();
  Real err = 0;
  for (std::size_t i = 0; i < n; ++i) err = std::max(err, (mp[i].sigma - expected).norm());
  EXPECT_LT(err / sigma0.norm(), 0.01);
  EXPECT_LT(err / sigma0.norm(), 1e-9) << "Hughes-Winget with mid-step F should be exact";
}

// Requirement: under homogeneous compression at constant true strain rate the von Mises stress
// follows the Johnson-Cook law. The motion is isochoric uniaxial compression
// (F = diag(l^-1/2, l^-1/2, l), l = exp(-rate t)), so the pressure stays zero and the
// equivalent stress is |sigma_zz - sigma_xx|. Reference: the scalar elastic-plastic ODE
//   dq/dt = 3G (rate - epdot), q <= sigma_y(ep, epdot, T)  (equivalent-stress form of J2 flow
// under proportional loading), integrated here independently by backward Euler with a 50x finer
// step and a bisection solve. Tolerance 1 % (the bound); the two integrations differ
// only by their time step.
TEST(MechanicsStressUpdate, HomogeneousCompressionFollowsJohnsonCook) {
  auto body = makeBody("b", "{type: box, min: [0, 0, 0], max: [0.003, 0.003, 0.003]}", 0.0005,
                       testing::armcoIron());
  const MechanicalMaterial mat = MechanicalMaterial::fromBody(*body);
  const StressUpdate update(mat);
  DeformationGradient dg(*body);
  const std::size_t n = body->size();
  const Real rate = 1e3, tEnd = 0.5 / rate;  // to 50 % true strain
  const int steps = 2000;
  const Real dt = tEnd / steps, T = 293.0, G = mat.elastic.shearModulus;
  std::vector<MaterialPoint> mp(n, MaterialPoint{Mat3::Zero(), 0.0, 1.0, 0.0, 0.0});
  std::vector<Mat3> F(n, Mat3::Identity());
  std::vector<Vec3> x(n), v(n);
  auto Fof = [&](Real t) {
    const Real l = std::exp(-rate * t);
    return Eigen::DiagonalMatrix<Real, 3>(1 / std::sqrt(l), 1 / std::sqrt(l), l).toDenseMatrix();
  };
  // Independent reference: scalar backward Euler on a finer grid.
  const int sub = 50;
  Real q = 0, ep = 0;
  auto reference = [&](Real h) {
    const Real qTrial = q + 3 * G * rate * h;
    if (qTrial <= mat.flowStress->stress(ep, 0, T)) {
      q = qTrial;
      return;
    }
    Real lo = 0, hi = qTrial / (3 * G);
    for (int it = 0; it < 200; ++it) {
      const Real mid = 0.5 * (lo + hi);
      (qTrial - 3 * G * mid - mat.flowStress->stress(ep + mid, mid / h, T) > 0 ? lo : hi) = mid;
    }
    ep += 0.5 * (lo + hi);
    q = qTrial - 3 * G * 0.5 * (lo + hi);
  };
  Real worst = 0;
  for (int s = 0; s < steps; ++s) {
    const Mat3 F0 = Fof(s * dt), F1 = Fof((s + 1) * dt);
    for (std::size_t i = 0; i < n; ++i) {
      x[i] = F1 * body->X()[i];
      v[i] = (F1 - F0) * body->X()[i] / dt;
    }
    for (Index i = 0; i < static_cast<Index>(n); ++i) {
      Mat3 Fi, Fdot;
      dg.deformation(body->graph(), i, x, Fi);
      dg.deformation(body->graph(), i, v, Fdot);
      update.advance(mp[i], F[i], Fi, Fdot, dt, T, 0.0);
      F[i] = Fi;
    }
    for (int k = 0; k < sub; ++k) reference(dt / sub);
    const Mat3& sg = mp[n / 2].sigma;
    const Real eq = std::abs(sg(2, 2) - sg(0, 0));
    if ((s + 1) * dt * rate > 0.01)  // past the elastic transient (q > 0 there)
      worst = std::max(worst, std::abs(eq - q) / q);
  }
  EXPECT_LT(worst, 0.01);
  EXPECT_NEAR(mp[n / 2].plasticStrain, ep, 0.01 * ep);
  // 50 % true strain reached, with hardening beyond A.
  EXPECT_GT(q, 175e6 + 380e6 * std::pow(0.45, 0.32));
}

// Requirement: the stable step's cheap stretch bound is a lower bound of the smallest principal
// stretch for any F (else the two-pass minimum could miss the smallest step), exact for a
// C = F^T F diagonal in the reference axes (F = I, stretches along the axes, any rotation of
// them), and within 2 % for small strains (else every undeformed particle needs the eigen
// solve). Reference: Eigen's symmetric eigen solve of C (smallestStretch).
TEST(MechanicsKinematics, StretchBoundIsALowerBoundExactOnAxes) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<Real> u(-1.0, 1.0);
  auto randomMatrix = [&] {
    Mat3 A;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) A(r, c) = u(rng);
    return A;
  };
  // smallestStretch's closed-form eigen solve is good to ~1e-9 relative where two stretches
  // nearly coincide (the stable step allows for it): the bound may exceed it by that much.
  for (int k = 0; k < 2000; ++k) {
    const Mat3 F = Mat3::Identity() + (k % 2 ? 1.5 : 0.3) * randomMatrix();
    const Real exact = smallestStretch(F);
    EXPECT_LE(smallestStretchBound(F), exact * (1.0 + 1e-8) + 1e-15) << F;
  }
  for (int k = 0; k < 200; ++k) {  // two nearly equal stretches, rotated
    const Vec3 d(1.0, 1.0 + 1e-10 * (1 + u(rng)), 1.1);
    const Mat3 F = rotationZ(u(rng)) * d.asDiagonal() * rotationZ(u(rng)).transpose();
    EXPECT_LE(smallestStretchBound(F), smallestStretch(F) * (1.0 + 1e-8)) << F;
  }
  for (const Vec3 d : {Vec3(1, 1, 1), Vec3(1.3, 1.3, 0.2), Vec3(0.5, 2.0, 1.1)}) {
    const Mat3 F = rotationZ(0.7) * d.asDiagonal();
    EXPECT_NEAR(smallestStretchBound(F), d.minCoeff(), 1e-14 * d.maxCoeff()) << d.transpose();
  }
  for (int k = 0; k < 200; ++k) {  // elastic strains of at most 0.5 %
    const Mat3 F = rotationZ(u(rng)) * (Mat3::Identity() + 5e-3 * randomMatrix());
    EXPECT_GE(smallestStretchBound(F), 0.98 * smallestStretch(F)) << F;
  }
}

#if TLSPH_SIMD
// Requirement: the four-lane bound the stable step's first pass uses is the scalar bound of
// each lane up to FMA contraction, a lower bound of the smallest stretch, and exact where the
// scalar one is. References: the scalar smallestStretchBound of the same matrices (the same
// template: this checks the lanes' gather, operators and order), smallestStretch as above, and
// the stretches of diagonal matrices.
TEST(MechanicsKinematics, FourLaneStretchBoundIsTheScalarBoundOfEachLane) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<Real> u(-1.0, 1.0);
  for (int k = 0; k < 500; ++k) {
    Mat3 F[4];
    const Mat3* Fp[4];
    for (int l = 0; l < 4; ++l) {
      Mat3 A;
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) A(r, c) = u(rng);
      F[l] = Mat3::Identity() + (l % 2 ? 1.5 : 0.3) * A;
      Fp[l] = &F[l];
    }
    alignas(32) double lanes[4];
    store4(lanes, smallestStretchBound(gather(Fp)));
    for (int l = 0; l < 4; ++l) {
      EXPECT_NEAR(lanes[l], smallestStretchBound(F[l]), 1e-14) << F[l];
      EXPECT_LE(lanes[l], smallestStretch(F[l]) * (1.0 + 1e-8) + 1e-15) << F[l];
    }
  }
  // Exact on rotated axis-aligned stretches, zero for F = 0 (the floor of tr C) and for a
  // singular F, in every lane.
  const Mat3 F[4] = {rotationZ(0.7) * Vec3(1.3, 1.3, 0.2).asDiagonal(),
                     rotationZ(-0.4) * Vec3(0.5, 2.0, 1.1).asDiagonal(), Mat3::Zero(),
                     Vec3(1.0, 0.0, 2.0).asDiagonal()};
  const Real expect[4] = {0.2, 0.5, 0.0, 0.0};
  const Mat3* Fp[4] = {&F[0], &F[1], &F[2], &F[3]};
  alignas(32) double lanes[4];
  store4(lanes, smallestStretchBound(gather(Fp)));
  for (int l = 0; l < 4; ++l) EXPECT_NEAR(lanes[l], expect[l], 1e-14) << "lane " << l;
}
#endif

}  // namespace
}  // namespace tlsph
