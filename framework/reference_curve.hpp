#pragma once
// A curve y(x) read from a reference CSV (e.g. an FEM result) and the discrepancy of a computed
// curve against it. The CSV: `#` comment lines, one header line of column names, then numbers
// separated by commas (`nan` allowed).
//
// Discrepancy over the reference's range (the definition summary.json and the README state):
// the computed curve is interpolated linearly at each reference abscissa x_k inside the
// computed curve's x range, and
//   rms = sqrt(mean_k (y(x_k) - y_ref,k)^2) / max_k |y_ref,k|,
//   max = max_k |y(x_k) - y_ref,k| / max_k |y_ref,k|,
// both over the reference points that the computed curve covers (`covered` of `points`); a
// computed curve that stops early is therefore compared on its range only, and says so.
#include <string>
#include <vector>

#include "framework/types.hpp"

namespace tlsph {

struct Curve {
  std::vector<Real> x, y;
  // Linear interpolation; x must be non-decreasing; outside the range: NaN.
  Real at(Real x) const;
};

// The columns `xColumn`, `yColumn` of a CSV file, rows where both are finite. Throws InputError
// naming the file and the missing column.
Curve readCurve(const std::string& file, const std::string& xColumn, const std::string& yColumn);

struct CurveDiscrepancy {
  Real rms = 0.0, max = 0.0;       // relative to the largest |y_ref| (1)
  Real referencePeak = 0.0;        // max |y_ref| over the compared points
  std::size_t covered = 0, points = 0;
};

CurveDiscrepancy discrepancy(const Curve& computed, const Curve& reference);

}  // namespace tlsph
