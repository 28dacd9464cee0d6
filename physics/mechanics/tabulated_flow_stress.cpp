// Tabulated flow stress sigma_y(ep, T): bilinear interpolation in a table, held constant beyond
// its ends (no extrapolation: a hot-forming table rarely covers the whole range and a linear
// extrapolation of the last segment can go negative).
#include <algorithm>

#include "physics/mechanics/flow_stress.hpp"

namespace tlsph {
namespace {

class TabulatedFlowStress : public FlowStress {
 public:
  static Schema schema() {
    Schema s("tabulated",
             "Flow stress table sigma_y(ep, T), bilinear between the points, constant beyond.");
    s.reals("plastic_strain", "1", "increasing plastic strains of the table's rows").nonNegative();
    s.reals("temperature", "K", "increasing temperatures of the table's columns (one value: "
                                "no temperature dependence)")
        .defaultValue("[293.15]").positive();
    s.reals("stress", "Pa",
            "flow stresses, row by row: stress[i * n_temperature + j] = sigma_y(ep_i, T_j)")
        .positive();
    return s;
  }

  explicit TabulatedFlowStress(const Input& in)
      : ep_(in.reals("plastic_strain")), T_(in.reals("temperature")), s_(in.reals("stress")) {
    auto increasing = [&](const std::vector<Real>& v, const char* key) {
      if (v.empty()) in.fail(key, "an empty list", "at least one value");
      for (std::size_t i = 1; i < v.size(); ++i)
        if (!(v[i] > v[i - 1]))
          in.fail(key, "values not strictly increasing at index " + std::to_string(i),
                  "strictly increasing values");
    };
    increasing(ep_, "plastic_strain");
    increasing(T_, "temperature");
    if (s_.size() != ep_.size() * T_.size())
      in.fail("stress", std::to_string(s_.size()) + " values",
              std::to_string(ep_.size() * T_.size()) + " values (" +
                  std::to_string(ep_.size()) + " strains x " + std::to_string(T_.size()) +
                  " temperatures)");
  }

  Value evaluate(Real ep, Real, Real T) const override {
    Real we, wt;
    const std::size_t i = locate(ep_, ep, we);
    const std::size_t j = locate(T_, T, wt);
    const std::size_t nT = T_.size();
    const std::size_t i1 = std::min(i + 1, ep_.size() - 1), j1 = std::min(j + 1, nT - 1);
    auto at = [&](std::size_t a, std::size_t b) { return s_[a * nT + b]; };
    const Real lo = (1 - wt) * at(i, j) + wt * at(i, j1);
    const Real hi = (1 - wt) * at(i1, j) + wt * at(i1, j1);
    Value v;
    v.stress = (1 - we) * lo + we * hi;
    // Slope of the strain segment (zero outside the table, where the value is held).
    if (i1 != i && ep > ep_.front() && ep < ep_.back()) v.dStrain = (hi - lo) / (ep_[i1] - ep_[i]);
    return v;
  }

 private:
  // Index of the segment holding x and the weight of its upper end (clamped to [0, 1]).
  static std::size_t locate(const std::vector<Real>& t, Real x, Real& w) {
    if (t.size() == 1 || x <= t.front()) {
      w = 0.0;
      return 0;
    }
    if (x >= t.back()) {
      w = 0.0;
      return t.size() - 1;
    }
    const std::size_t i =
        static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), x) - t.begin()) - 1;
    w = (x - t[i]) / (t[i + 1] - t[i]);
    return i;
  }

  std::vector<Real> ep_, T_, s_;
};

}  // namespace
TLSPH_REGISTER(FlowStressRegistry, TabulatedFlowStress, "tabulated")
}  // namespace tlsph
