// The surface particles of a body and the area each carries (framework/surface.hpp), against
// the shapes' exact areas: the areas the heat flux and convection conditions act through.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <set>
#include <tuple>

#include "framework/body.hpp"
#include "framework/geometry.hpp"
#include "framework/surface.hpp"
#include "test_jitter.hpp"

namespace tlsph {
namespace {

constexpr Real kPi = std::numbers::pi;

Input yaml(const std::string& text, const std::string& path = "test") {
  return Input(YAML::Load(text), std::make_shared<InputSource>(InputSource{"<test>", {}, {}}),
               path);
}

std::unique_ptr<Body> makeBody(ParticleCloud cloud, Real dr) {
  Input material = yaml("{name: steel, density: 7800}", "material")
                       .validated(Body::materialSchema());
  auto body = std::make_unique<Body>("b", std::move(cloud), dr, 1.2, KernelType::WendlandC2,
                                     material, 300.0);
  body->buildReference();
  return body;
}

ParticleCloud fill(const std::string& shape, Real dr) {
  return GeometryRegistry::instance().create(yaml(shape))->fill(dr);
}

std::string cylinder(const std::string& axis) {
  return "{type: cylinder, base: [0, 0, 0], axis: " + axis +
         ", radius: 5.0e-3, length: 15.0e-3}";
}

// Requirement: a box's area is exact, also when its lattice steps differ (6.5 mm in layers of
// 0.929 mm, 1 mm along the others: V^(2/3) per face was 5 % off on the side faces), and its
// surface particles are exactly its outer layer, with 1, 2 and 3 faces on faces, edges and
// corners.
TEST(SurfaceArea, BoxIsExactWithUnequalSteps) {
  const Real a = 10e-3, b = 8e-3, c = 6.5e-3, dr = 1e-3;
  auto body = makeBody(fill("{type: box, min: [0, 0, 0], max: [10.0e-3, 8.0e-3, 6.5e-3]}", dr),
                       dr);
  const SurfaceParticles s = SurfaceParticles::detect(*body);
  const Real exact = 2 * (a * b + b * c + c * a);
  std::printf("box: area %.9e m^2, exact %.9e\n", s.totalArea(), exact);
  EXPECT_TRUE(s.lattice);
  EXPECT_NEAR(s.totalArea(), exact, 1e-12 * exact);
  const long nz = std::lround(c / dr);
  EXPECT_EQ(s.indices.size(), static_cast<std::size_t>(10 * 8 * nz - 8 * 6 * (nz - 2)));
  for (Index i : s.indices) {
    const Vec3 X = body->X()[i];
    const int onX = X.x() < dr || X.x() > a - dr, onY = X.y() < dr || X.y() > b - dr,
              onZ = X.z() < c / nz || X.z() > c - c / nz;
    EXPECT_EQ(s.faces[i], onX + onY + onZ) << "particle " << i;
  }
}

// Requirement: a cylinder's area is the shape's within 0.5 % at 10 and 20 cells per radius
// (measured 0.24 % and 0.22 % below), the same whatever the direction of its axis (the fill
// follows it), and every cell with an exposed face is a surface particle. The kernel-gradient
// detection with a face count gave 2.4 % over and 7.7 % under, and missed the cells a step of
// the staircase sets back (448 at 0.5 mm); counting the staircase's faces gives 1.20x.
TEST(SurfaceArea, CylinderIsTheShapesWhateverItsAxis) {
  const Real R = 5e-3, L = 15e-3, exact = 2 * kPi * R * L + 2 * kPi * R * R;
  for (Real dr : {0.5e-3, 0.25e-3}) {
    auto aligned = makeBody(fill(cylinder("[0, 0, 1]"), dr), dr);
    auto tilted = makeBody(fill(cylinder("[0.3, 0.2, 1]"), dr), dr);
    const SurfaceParticles s = SurfaceParticles::detect(*aligned);
    const SurfaceParticles t = SurfaceParticles::detect(*tilted);
    std::printf("cylinder at %.2e m: area %.6e m^2 aligned, %.6e tilted, exact %.6e (%+.3f %%)\n",
                dr, s.totalArea(), t.totalArea(), exact, 100 * (s.totalArea() / exact - 1));
    EXPECT_TRUE(s.lattice);
    EXPECT_TRUE(t.lattice);
    EXPECT_NEAR(s.totalArea(), exact, 5e-3 * exact);
    EXPECT_NEAR(t.totalArea(), s.totalArea(), 1e-9 * exact);
    // Every cell without all six lattice neighbours, found from the fill's lattice indices.
    std::set<std::tuple<long, long, long>> cells;
    auto index = [&](const Vec3& X) {
      return std::make_tuple(std::lround(X.x() / dr - 0.5), std::lround(X.y() / dr - 0.5),
                             std::lround(X.z() / dr - 0.5));
    };
    for (const Vec3& X : aligned->X()) cells.insert(index(X));
    std::size_t shell = 0;
    for (std::size_t i = 0; i < aligned->size(); ++i) {
      const auto [x, y, z] = index(aligned->X()[i]);
      const bool inner = cells.count({x + 1, y, z}) && cells.count({x - 1, y, z}) &&
                         cells.count({x, y + 1, z}) && cells.count({x, y - 1, z}) &&
                         cells.count({x, y, z + 1}) && cells.count({x, y, z - 1});
      shell += inner ? 0 : 1;
      EXPECT_EQ(s.isSurface[i] != 0, !inner) << "particle " << i;
    }
    EXPECT_EQ(s.indices.size(), shell);
  }
}

// Requirement: a short cylinder whose layers are thinner than the spacing (R 3 mm, 0.76 mm
// long at 0.5 mm: two layers of 0.38 mm) keeps its mantle: a mantle face of an end layer lies
// nearer the end face than the mantle, and taking the nearest surface's normal gave it the
// end's (no area: 3.8 % short of the total). Within 1 % (0.1 % by a copy of the fill).
TEST(SurfaceArea, ShortCylinderKeepsItsMantle) {
  const Real R = 3e-3, L = 0.76e-3, dr = 0.5e-3, exact = 2 * kPi * R * (L + R);
  auto body = makeBody(fill("{type: cylinder, base: [0, 0, 0], axis: [0, 0, 1], radius: 3.0e-3, "
                            "length: 0.76e-3}", dr), dr);
  const Real area = SurfaceParticles::detect(*body).totalArea();
  std::printf("short cylinder: area %.6e m^2, exact %.6e (%+.3f %%)\n", area, exact,
              100 * (area / exact - 1));
  EXPECT_NEAR(area, exact, 0.01 * exact);
}

// Requirement: a sphere's area converges to the shape's: within 2.5 %, 0.5 % and 0.1 % at 5,
// 10 and 20 cells per radius (measured 1.93 %, 0.33 % and 0.054 % below), the error falling
// at each step. The kernel-gradient detection gave 1.33x, 1.44x and 1.22x.
TEST(SurfaceArea, SphereConvergesToTheShapes) {
  const Real R = 5e-3, exact = 4 * kPi * R * R;
  const Real dr[] = {1e-3, 0.5e-3, 0.25e-3}, bound[] = {0.025, 5e-3, 1e-3};
  Real previous = 1.0;
  for (int k = 0; k < 3; ++k) {
    auto body = makeBody(fill("{type: sphere, center: [0, 0, 0], radius: 5.0e-3}", dr[k]), dr[k]);
    const Real error = SurfaceParticles::detect(*body).totalArea() / exact - 1;
    std::printf("sphere at %.2e m: area %+.3f %% from 4 pi R^2\n", dr[k], 100 * error);
    EXPECT_LT(std::abs(error), bound[k]);
    EXPECT_LT(std::abs(error), previous);
    previous = std::abs(error);
  }
}

// Requirement: a particle file carries no shape. On a lattice its faces count whole, exact on
// a box, also when the file was written with 6 significant digits (%g) 0.1 m from the origin,
// 300 spacings of 1/3 mm, where the rounding is 3e-3 of a step; off a lattice (jittered by 5 %
// of a spacing) the kernel-gradient detection takes over (measured exactly the box's area: its
// face count on the outer layer of an aligned box).
TEST(SurfaceArea, ParticleFilesOnAndOffALattice) {
  const Real dr = 1e-3, exact = 2 * (10 * 8 + 8 * 6 + 6 * 10) * dr * dr;
  ParticleCloud cloud = fill("{type: box, min: [0, 0, 0], max: [10.0e-3, 8.0e-3, 6.0e-3]}", dr);
  cloud.outwardNormal = nullptr;
  ParticleCloud jittered = cloud;
  testing::jitter(jittered, 0.05 * dr, 7);
  const SurfaceParticles on = SurfaceParticles::detect(*makeBody(cloud, dr));
  const SurfaceParticles off = SurfaceParticles::detect(*makeBody(jittered, dr));
  std::printf("particle file: area %.6e m^2 on the lattice, %.6e off it, exact %.6e\n",
              on.totalArea(), off.totalArea(), exact);
  EXPECT_TRUE(on.lattice);
  EXPECT_NEAR(on.totalArea(), exact, 1e-12 * exact);
  EXPECT_FALSE(off.lattice);
  EXPECT_NEAR(off.totalArea(), exact, 1e-9 * exact);
  // 5 x 5 x 5 mm in 15 layers of 1/3 mm, 0.1 m up, as a CSV with %g would hold it.
  const Real step = 1e-3 / 3;
  ParticleCloud rounded = fill("{type: box, min: [0, 0, 0.1], max: [5.0e-3, 5.0e-3, 0.105]}",
                               step);
  rounded.outwardNormal = nullptr;
  for (Vec3& X : rounded.X)
    for (int d = 0; d < 3; ++d) {
      char text[32];
      std::snprintf(text, sizeof text, "%g", X[d]);
      X[d] = std::strtod(text, nullptr);
    }
  const SurfaceParticles written = SurfaceParticles::detect(*makeBody(rounded, step));
  EXPECT_TRUE(written.lattice);
  EXPECT_NEAR(written.totalArea(), 6 * 25e-6, 5e-3 * 6 * 25e-6);  // to the rounding
}

}  // namespace
}  // namespace tlsph
