// Patch test of the corrected gradient (method.md §1): for any affine map x = A X + b the
// corrected deformation gradient is A exactly (to round-off) at every particle, free-surface,
// edge and corner particles included. This is the consistency the total-Lagrangian scheme
// relies on; the reference is the exact gradient of the affine map.
#include <gtest/gtest.h>

#include <array>
#include <cstring>
#include <random>
#include <set>

#include "framework/body.hpp"
#include "framework/geometry.hpp"
#include "unit/test_jitter.hpp"

using namespace tlsph;

namespace {
// jitter > 0: every lattice point moved by up to jitter x spacing per direction (an irregular
// cloud, as from a particle file: test_jitter.hpp).
Body makeBody(const std::string& geometryYaml, double spacing, double ratio, KernelType kernel,
              double jitter = 0.0) {
  auto geo = GeometryRegistry::instance().create(Input::loadString(geometryYaml));
  Input mat = Input::loadString("name: m\ndensity: 1000\n").validated(Body::materialSchema());
  ParticleCloud cloud = geo->fill(spacing);
  if (jitter > 0.0) tlsph::testing::jitter(cloud, jitter * spacing, 5);
  Body b("b", std::move(cloud), spacing, ratio, kernel, mat, 293.15);
  b.buildReference();
  return b;
}

void checkAffine(Body& b, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  Mat3 A;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) A(r, c) = (r == c ? 1.0 : 0.0) + u(rng);
  const Vec3 t(u(rng), u(rng), u(rng));
  for (std::size_t i = 0; i < b.size(); ++i) b.x()[i] = A * b.X()[i] + t;
  double worst = 0;
  for (Index i = 0; i < static_cast<Index>(b.size()); ++i) {
    const Mat3 F = b.gradient().vectorGradient(i, b.x(), b.V(), b.graph());
    worst = std::max(worst, (F - A).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 1e-12) << "worst entry error of F over all particles";
}
}  // namespace

TEST(PatchTest, AffineMapGivesExactGradientInBox) {
  Body b = makeBody("type: box\nmin: [0, 0, 0]\nmax: [4e-3, 3e-3, 2e-3]\n", 0.5e-3, 1.5,
                    KernelType::WendlandC2);
  checkAffine(b, 1);
  checkAffine(b, 2);
}

TEST(PatchTest, AffineMapGivesExactGradientInCylinderWithCubicSpline) {
  Body b = makeBody("type: cylinder\nradius: 2e-3\nlength: 5e-3\naxis: [1, 1, 0]\n", 0.4e-3, 1.3,
                    KernelType::CubicSpline);
  checkAffine(b, 3);
}

// The correction holds on an irregular cloud too, whose gradients are stored one per pair.
TEST(PatchTest, AffineMapGivesExactGradientOnAnIrregularCloud) {
  Body b = makeBody("type: box\nmin: [0, 0, 0]\nmax: [4e-3, 3e-3, 2e-3]\n", 0.5e-3, 1.5,
                    KernelType::WendlandC2, 0.15);
  ASSERT_FALSE(b.gradient().compact());
  checkAffine(b, 4);
}

// The two storage forms of the raw gradients (corrected_gradient.hpp): a lattice gets the
// compact one (a table of at most 256 distinct values and a byte per pair), an irregular cloud
// the plain one. Either way every pair reads the kernel's gradient at X_i - X_j rounded to
// single precision, recomputed here from the kernel (to one float ulp: this inlined copy may
// contract differently from the build's), and g(k), the view and its component() (the compact
// form's table in double precision) read the same bits. The table holds exactly the distinct
// values the pairs read.
TEST(CorrectedGradientForms, EveryPairReadsTheKernelGradientInEitherForm) {
  for (const double jitter : {0.0, 0.15}) {
    SCOPED_TRACE(jitter > 0.0 ? "irregular cloud" : "lattice");
    Body b = makeBody("type: cylinder\nradius: 2e-3\nlength: 5e-3\naxis: [1, 1, 0]\n", 0.4e-3,
                      1.3, KernelType::CubicSpline, jitter);
    const CorrectedGradient& cg = b.gradient();
    const NeighbourGraph& graph = b.graph();
    const auto pairs = static_cast<std::size_t>(graph.numPairs());
    if (jitter == 0.0) {
      ASSERT_TRUE(cg.compact());
      EXPECT_EQ(cg.id.size(), pairs);
      EXPECT_TRUE(cg.grad.empty());
    } else {
      ASSERT_FALSE(cg.compact());
      EXPECT_EQ(cg.grad.size(), pairs);
      EXPECT_TRUE(cg.table.empty());
    }
    std::size_t wrong = 0, unlike = 0;
    std::set<std::array<std::uint32_t, 3>> distinct;
    cg.withGradients([&](const auto& view) {
      for (Index i = 0; i < static_cast<Index>(b.size()); ++i)
        for (Offset k = graph.begin(i); k < graph.end(i); ++k) {
          const Vec3 expect =
              b.kernel().gradient(b.X()[i] - b.X()[graph.neighbours[k]]).cast<float>().cast<Real>();
          const Vec3 stored = view[k].template cast<Real>();
          if ((stored - expect).cwiseAbs().maxCoeff() > 0x1p-23 * expect.cwiseAbs().maxCoeff())
            ++wrong;
          if (!(cg.g(k) == stored)) ++unlike;
          for (int c = 0; c < 3; ++c)  // what the AVX2 pair loops broadcast
            if (view.component(k, c) != stored[c]) ++unlike;
          const GradientVector value = view[k];
          std::array<std::uint32_t, 3> bits;
          std::memcpy(bits.data(), value.data(), sizeof bits);
          distinct.insert(bits);
        }
    });
    EXPECT_EQ(wrong, 0u) << "of " << pairs << " directed pairs";
    EXPECT_EQ(unlike, 0u);
    if (cg.compact()) EXPECT_EQ(distinct.size(), cg.table.size());
  }
}

// The correction matrix of a corner particle is far from the identity (half its neighbourhood
// is missing) yet the gradient is exact: this is what the correction is for.
TEST(PatchTest, CornerParticleCorrectionIsNontrivial) {
  Body b = makeBody("type: box\nmin: [0, 0, 0]\nmax: [2e-3, 2e-3, 2e-3]\n", 0.5e-3, 1.5,
                    KernelType::WendlandC2);
  EXPECT_GT((b.gradient().Linv[0] - Mat3::Identity()).norm(), 0.5);
}

// A body one particle thick has a singular correction matrix: the error names the particle and
// its neighbour count.
TEST(PatchTest, SingularCorrectionIsReported) {
  auto geo = GeometryRegistry::instance().create(
      Input::loadString("type: box\nmin: [0, 0, 0]\nmax: [4e-3, 4e-3, 0.5e-3]\n"));
  Input mat = Input::loadString("name: m\ndensity: 1000\n").validated(Body::materialSchema());
  Body b("plate", geo->fill(0.5e-3), 0.5e-3, 1.5, KernelType::WendlandC2, mat, 293.15);
  try {
    b.buildReference();
    FAIL() << "expected a SetupError";
  } catch (const SetupError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("particle 0"), std::string::npos) << msg;
    EXPECT_NE(msg.find("neighbours"), std::string::npos) << msg;
    EXPECT_NE(msg.find("plate"), std::string::npos) << msg;
  }
}
