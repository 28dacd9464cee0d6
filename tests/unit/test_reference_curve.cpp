// Reference curves (framework/reference_curve.hpp): reading an FEM-style CSV and the discrepancy
// definition the forging metric reports, checked on curves whose discrepancy is known in closed
// form.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "framework/errors.hpp"
#include "framework/reference_curve.hpp"
#include "scratch_path.hpp"

namespace tlsph {
namespace {

std::string writeCsv(const std::string& name, const std::string& text) {
  const auto path = tlsph::testing::scratchPath("test_" + name + ".csv");
  std::ofstream(path) << text;
  return path.string();
}

// Requirement: comment lines are skipped, columns are found by name, rows with nan are dropped,
// and a missing column is an error naming the file and the columns there are.
TEST(ReferenceCurve, ReadsNamedColumnsOfAnFemCsv) {
  const std::string f = writeCsv("curve", "# a comment, with a comma\nt_s,T_K, F_N\n0,nan,1\n"
                                          "0.5,300,2\n1.0,310,4\n");
  const Curve c = readCurve(f, "t_s", "F_N");
  ASSERT_EQ(c.x.size(), 3u);
  EXPECT_EQ(c.y[2], 4.0);
  EXPECT_EQ(readCurve(f, "t_s", "T_K").x.size(), 2u);
  EXPECT_DOUBLE_EQ(c.at(0.75), 3.0);  // linear interpolation
  EXPECT_TRUE(std::isnan(c.at(1.5)));  // outside: no extrapolation
  try {
    readCurve(f, "t_s", "sigma");
    FAIL() << "no error for a missing column";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'sigma'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("T_K"), std::string::npos) << e.what();
  }
  EXPECT_THROW(readCurve(f + ".absent", "t_s", "F_N"), InputError);
}

// Requirement: the discrepancy is the RMS (and the max) of the difference at the reference
// abscissae over the reference peak. A constant offset d on y_ref = 100 x (x in [0, 1]) gives
// rms = max = d / 100 exactly; a linear error e(x) = d x gives max d / 100 and rms
// d sqrt(mean x_k^2) / 100, with mean x_k^2 = (2n + 1) / (6 n) on x_k = k / n, k = 0..n.
TEST(ReferenceCurve, DiscrepancyIsRmsOverTheReferencePeak) {
  const int n = 10;
  Curve ref, offset, tilted, half;
  for (int k = 0; k <= n; ++k) {
    const Real x = Real(k) / n;
    ref.x.push_back(x);
    ref.y.push_back(100.0 * x);
  }
  for (int k = 0; k <= 40; ++k) {  // a finer computed curve
    const Real x = Real(k) / 40;
    offset.x.push_back(x);
    offset.y.push_back(100.0 * x + 2.0);
    tilted.x.push_back(x);
    tilted.y.push_back(100.0 * x + 3.0 * x);
    if (x <= 0.5) {
      half.x.push_back(x);
      half.y.push_back(100.0 * x + 2.0);
    }
  }
  const CurveDiscrepancy a = discrepancy(offset, ref);
  EXPECT_NEAR(a.rms, 0.02, 1e-14);
  EXPECT_NEAR(a.max, 0.02, 1e-14);
  EXPECT_EQ(a.covered, 11u);
  const CurveDiscrepancy b = discrepancy(tilted, ref);
  EXPECT_NEAR(b.max, 0.03, 1e-14);
  EXPECT_NEAR(b.rms, 0.03 * std::sqrt((2.0 * n + 1.0) / (6.0 * n)),
              1e-14);
  // A computed curve covering half the range is compared there only, against that part's peak.
  const CurveDiscrepancy c = discrepancy(half, ref);
  EXPECT_EQ(c.covered, 6u);
  EXPECT_EQ(c.points, 11u);
  EXPECT_NEAR(c.referencePeak, 50.0, 1e-12);
  EXPECT_NEAR(c.rms, 2.0 / 50.0, 1e-14);
}

}  // namespace
}  // namespace tlsph
