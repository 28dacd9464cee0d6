// Kernels: normalisation, gradient, compact support (issue: foundation).
#include <gtest/gtest.h>

#include <cmath>

#include "framework/kernel.hpp"

using namespace tlsph;

namespace {
const KernelType kTypes[] = {KernelType::WendlandC2, KernelType::CubicSpline};

// Lattice sum of W over a cubic lattice of spacing dr: approximates the integral of W, which is
// 1 by construction. With h = 1.5 dr the lattice quadrature error of these smooth kernels is far
// below the 1e-3 the requirement asks for.
double latticeSum(const Kernel& k, double dr, const Vec3& offset) {
  const int n = static_cast<int>(std::ceil(k.support() / dr)) + 1;
  double sum = 0;
  for (int a = -n; a <= n; ++a)
    for (int b = -n; b <= n; ++b)
      for (int c = -n; c <= n; ++c) sum += k.value((dr * Vec3(a, b, c) + offset).norm());
  return sum * dr * dr * dr;
}
}  // namespace

// Requirement: the kernel integrates to 1. Exactly (to quadrature accuracy) as a radial
// integral 4 pi int r^2 W dr, and within 1e-3 as a lattice sum once the support holds enough
// lattice points (h >= 2 dr; at h = 1.2 dr the Wendland lattice sum is off by 1.7 %, which is
// the known lattice error of the kernel, not a normalisation error).
TEST(Kernel, IntegratesToOne) {
  for (auto t : kTypes) {
    const double h = 1e-3;
    Kernel k(t, h);
    const int n = 200000;
    double sum = 0;
    for (int i = 0; i < n; ++i) {  // midpoint rule on [0, 2h]
      const double r = (i + 0.5) * k.support() / n;
      sum += 4 * M_PI * r * r * k.value(r);
    }
    EXPECT_NEAR(sum * k.support() / n, 1.0, 1e-9) << kernelName(t);
  }
}

TEST(Kernel, NormalisedOnLattice) {
  for (auto t : kTypes)
    for (double ratio : {2.0, 2.5}) {
      const double dr = 1e-3;
      Kernel k(t, ratio * dr);
      EXPECT_NEAR(latticeSum(k, dr, Vec3::Zero()), 1.0, 1e-3) << kernelName(t) << " h/dr " << ratio;
      EXPECT_NEAR(latticeSum(k, dr, Vec3(0.3e-3, 0.1e-3, 0.45e-3)), 1.0, 1e-3) << kernelName(t);
    }
}

// Requirement: the analytic derivative agrees with central finite differences of W. Step 1e-6 h
// gives a truncation error ~1e-12 relative, far below the 1e-6 tolerance.
TEST(Kernel, GradientMatchesFiniteDifferences) {
  for (auto t : kTypes) {
    const double h = 2e-3;
    Kernel k(t, h);
    for (double q = 0.05; q < 2.0; q += 0.0731) {
      const double r = q * h, e = 1e-6 * h;
      const double fd = (k.value(r + e) - k.value(r - e)) / (2 * e);
      const double scale = std::abs(k.derivative(0.5 * h)) + 1e-30;
      EXPECT_NEAR(k.derivative(r), fd, 1e-6 * scale) << kernelName(t) << " q=" << q;
    }
    // The vector gradient is dW/dr times the unit vector, for rij = X_i - X_j.
    const Vec3 rij(0.7e-3, -0.4e-3, 1.1e-3);
    const Vec3 g = k.gradient(rij);
    for (int d = 0; d < 3; ++d) {
      Vec3 ep = rij, em = rij;
      ep[d] += 1e-9;
      em[d] -= 1e-9;
      EXPECT_NEAR(g[d], (k.value(ep.norm()) - k.value(em.norm())) / 2e-9,
                  1e-6 * g.norm());
    }
  }
}

// Requirement: compact support of radius 2h; W and its gradient vanish on and beyond it, and W
// is continuous there (no jump the particles would feel).
TEST(Kernel, CompactSupport) {
  for (auto t : kTypes) {
    Kernel k(t, 1e-3);
    EXPECT_DOUBLE_EQ(k.support(), 2e-3);
    EXPECT_EQ(k.value(2e-3), 0.0);
    EXPECT_EQ(k.value(3e-3), 0.0);
    EXPECT_EQ(k.derivative(2.5e-3), 0.0);
    EXPECT_TRUE(k.gradient(Vec3(0, 0, 2.0e-3)).isZero());
    EXPECT_LT(k.value(2e-3 * (1 - 1e-6)), 1e-12 * k.value(0));
    EXPECT_GT(k.value(0), 0.0);
    EXPECT_TRUE(k.gradient(Vec3::Zero()).isZero());
  }
}
