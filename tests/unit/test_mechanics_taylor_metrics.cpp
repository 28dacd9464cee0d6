// The Taylor specimen measures of physics/mechanics/taylor_metrics.hpp on known shapes.
#include <gtest/gtest.h>

#include "physics/mechanics/taylor_metrics.hpp"
#include "unit/test_mechanics_fixtures.hpp"

namespace tlsph {
namespace {

using namespace tlsph::testing;

std::unique_ptr<Body> rod(Real dr) {
  return makeBody("rod", "{type: cylinder, radius: 0.0038, length: 0.0254}", dr, armcoIron());
}

// Requirement: the section measure returns the true dimensions of the undeformed rod.
// Reference: D = W = 7.6 mm, H = 25.4 mm. Tolerance 0.5 % (the lattice's discrete moment).
TEST(MechanicsTaylorMetrics, SectionMeasureOfTheUndeformedRod) {
  for (Real dr : {0.51e-3, 1.0e-3}) {
    auto b = rod(dr);
    const TaylorMetrics m = measureTaylorSpecimen(*b, Vec3::UnitZ(), 0.0254);
    EXPECT_NEAR(m.length, 0.0254, 0.005 * 0.0254) << dr;
    EXPECT_NEAR(m.faceDiameter, 0.0076, 0.005 * 0.0076) << dr;
    EXPECT_NEAR(m.diameterAt, 0.0076, 0.005 * 0.0076) << dr;
    const TaylorMetrics e =
        measureTaylorSpecimen(*b, Vec3::UnitZ(), 0.0254, 0.2, TaylorExtent::HalfSpacing);
    std::printf("dr %.2f mm: envelope D %.3f W %.3f H %.3f mm; section D %.3f W %.3f H %.3f\n",
                dr * 1e3, e.faceDiameter * 1e3, e.diameterAt * 1e3, e.length * 1e3,
                m.faceDiameter * 1e3, m.diameterAt * 1e3, m.length * 1e3);
    EXPECT_NEAR(e.length, 0.0254, 0.005 * 0.0254);  // flat ends: near exact axially
  }
}

// Requirement: a homogeneous lateral expansion by 1.5 with axial shortening is measured
// exactly (section measure scales with the section). Reference: 1.5 x 7.6 mm, 25.4 / 1.5^2.
TEST(MechanicsTaylorMetrics, SectionMeasureFollowsHomogeneousDeformation) {
  auto b = rod(0.51e-3);
  const Real s = 1.5;
  Mat3 F = Mat3::Identity();
  F(0, 0) = F(1, 1) = s;
  F(2, 2) = 1 / (s * s);
  auto& Ff = b->fields.declare<Mat3>("deformation_gradient", "test", "1", F);
  (void)Ff;
  for (std::size_t i = 0; i < b->size(); ++i) b->x()[i] = F * b->X()[i];
  const TaylorMetrics m = measureTaylorSpecimen(*b, Vec3::UnitZ(), 0.0254);
  EXPECT_NEAR(m.faceDiameter, s * 0.0076, 0.005 * s * 0.0076);
  EXPECT_NEAR(m.diameterAt, s * 0.0076, 0.005 * s * 0.0076);
  EXPECT_NEAR(m.length, 0.0254 / (s * s), 0.005 * 0.0254 / (s * s));
  // Eq. 73 against itself is zero and symmetric in the three terms.
  EXPECT_EQ(m.error(m), 0.0);
}

}  // namespace
}  // namespace tlsph
