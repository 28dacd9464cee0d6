#include "framework/reference_curve.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "framework/errors.hpp"

namespace tlsph {

Real Curve::at(Real xq) const {
  if (x.empty() || xq < x.front() || xq > x.back()) return std::numeric_limits<Real>::quiet_NaN();
  const auto hi = std::lower_bound(x.begin(), x.end(), xq);
  const std::size_t k = static_cast<std::size_t>(hi - x.begin());
  if (x[k] == xq || k == 0) return y[k];
  const Real w = (xq - x[k - 1]) / (x[k] - x[k - 1]);
  return y[k - 1] + w * (y[k] - y[k - 1]);
}

namespace {
std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string c;
  while (std::getline(ss, c, ',')) {
    const auto b = c.find_first_not_of(" \t\r"), e = c.find_last_not_of(" \t\r");
    out.push_back(b == std::string::npos ? "" : c.substr(b, e - b + 1));
  }
  return out;
}
}  // namespace

Curve readCurve(const std::string& file, const std::string& xColumn, const std::string& yColumn) {
  std::ifstream in(file);
  if (!in) throw InputError("cannot read the reference curve file '" + file + "'");
  std::string line;
  std::vector<std::string> header;
  while (std::getline(in, line))
    if (!line.empty() && line[0] != '#') {
      header = cells(line);
      break;
    }
  auto column = [&](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) {
      std::string known;
      for (const auto& h : header) known += (known.empty() ? "" : ", ") + h;
      throw InputError(file + ": no column '" + name + "' (columns: " + known + ")");
    }
    return static_cast<std::size_t>(it - header.begin());
  };
  const std::size_t cx = column(xColumn), cy = column(yColumn);
  Curve c;
  long row = 0;
  while (std::getline(in, line)) {
    ++row;
    if (line.empty() || line[0] == '#') continue;
    const auto v = cells(line);
    if (v.size() <= std::max(cx, cy))
      throw InputError(file + ": data row " + std::to_string(row) + " has " +
                       std::to_string(v.size()) + " cells, expected " +
                       std::to_string(header.size()));
    const Real x = std::strtod(v[cx].c_str(), nullptr), y = std::strtod(v[cy].c_str(), nullptr);
    if (std::isfinite(x) && std::isfinite(y)) {
      c.x.push_back(x);
      c.y.push_back(y);
    }
  }
  return c;
}

CurveDiscrepancy discrepancy(const Curve& computed, const Curve& reference) {
  CurveDiscrepancy d;
  d.points = reference.x.size();
  Real sum = 0.0, worst = 0.0;
  for (std::size_t k = 0; k < reference.x.size(); ++k) {
    const Real y = computed.at(reference.x[k]);
    if (!std::isfinite(y)) continue;
    ++d.covered;
    const Real e = y - reference.y[k];
    sum += e * e;
    worst = std::max(worst, std::abs(e));
    d.referencePeak = std::max(d.referencePeak, std::abs(reference.y[k]));
  }
  if (d.covered == 0 || d.referencePeak == 0.0) {
    d.rms = d.max = std::numeric_limits<Real>::quiet_NaN();
    return d;
  }
  d.rms = std::sqrt(sum / static_cast<Real>(d.covered)) / d.referencePeak;
  d.max = worst / d.referencePeak;
  return d;
}

}  // namespace tlsph
