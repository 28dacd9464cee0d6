#include "physics/thermal/thermal_material.hpp"

#include <algorithm>

#include "framework/registry.hpp"

namespace tlsph {

namespace {
// The material section is validated by the thermal module, not by a registry: register its
// schema with the help index by hand so that `tlsph help thermal-material` documents it.
[[maybe_unused]] const bool registeredHelp = [] {
  HelpIndex::instance().add(HelpEntry{"material-section", "thermal-material",
                                      &ThermalMaterial::schema});
  HelpIndex::instance().add(HelpEntry{"material-section", "thermal-table",
                                      [] { return ThermalMaterial::tableSchema("unit"); }});
  return true;
}();
}  // namespace

Schema ThermalMaterial::tableSchema(const std::string& unit) {
  Schema s("thermal-table",
           "A property tabulated over temperature: linear between the points, constant beyond "
           "the first and the last.");
  s.reals("temperature", "K", "temperatures, strictly increasing").positive();
  s.reals("value", unit, "the property at each temperature").positive();
  return s;
}

Schema ThermalMaterial::schema() {
  Schema s("thermal-material",
           "Thermal properties of a material (the `thermal` subsection of a material). Give "
           "each of conductivity and specific_heat either as a constant or as a table over "
           "temperature.");
  s.real("conductivity", "W/(m K)", "thermal conductivity k").positive().optional();
  s.section("conductivity_table", "k(T) as {temperature: [K...], value: [W/(m K)...]}")
      .optional().documentedBy("thermal-table");
  s.real("specific_heat", "J/(kg K)", "specific heat capacity c").positive().optional();
  s.section("specific_heat_table", "c(T) as {temperature: [K...], value: [J/(kg K)...]}")
      .optional().documentedBy("thermal-table");
  s.real("expansion", "1/K", "linear thermal expansion coefficient (read by the exchanges)")
      .defaultValue(0.0).nonNegative();
  s.real("taylor_quinney", "1", "fraction of plastic work converted to heat (beta)")
      .defaultValue(0.9).nonNegative().atMost(1.0);
  return s;
}

TemperatureTable::TemperatureTable(const Input& raw, const std::string& unit,
                                   const std::string& what) {
  Input in = raw.validated(ThermalMaterial::tableSchema(unit));
  T_ = in.reals("temperature");
  v_ = in.reals("value");
  if (T_.empty() || T_.size() != v_.size())
    in.fail("value", std::to_string(v_.size()) + " values for " + std::to_string(T_.size()) +
                         " temperatures",
            "one " + what + " per temperature (and at least one)");
  for (std::size_t i = 1; i < T_.size(); ++i)
    if (!(T_[i] > T_[i - 1]))
      in.fail("temperature", std::to_string(T_[i]) + " after " + std::to_string(T_[i - 1]),
              "strictly increasing temperatures");
}

Real TemperatureTable::operator()(Real T) const {
  if (v_.size() == 1 || T <= T_.front()) return v_.front();
  if (T >= T_.back()) return v_.back();
  const auto it = std::upper_bound(T_.begin(), T_.end(), T);
  const std::size_t i = static_cast<std::size_t>(it - T_.begin());
  const Real w = (T - T_[i - 1]) / (T_[i] - T_[i - 1]);
  return (1.0 - w) * v_[i - 1] + w * v_[i];
}

Real TemperatureTable::integral(Real a, Real b) const {
  if (v_.size() == 1) return v_.front() * (b - a);
  // Within one piece (a segment, or beyond an end) the property is linear in T, so the
  // trapezoid is exact, and it keeps the digits of a small step that a difference of two
  // primitives would lose.
  auto piece = [&](Real T) { return std::upper_bound(T_.begin(), T_.end(), T) - T_.begin(); };
  if (piece(a) == piece(b)) return 0.5 * ((*this)(a) + (*this)(b)) * (b - a);
  // The primitive from the first point: constant below it, the trapezoids of the segments.
  auto primitive = [&](Real T) {
    if (T <= T_.front()) return v_.front() * (T - T_.front());
    Real s = 0.0;
    for (std::size_t i = 1; i < T_.size(); ++i) {
      const Real top = std::min(T, T_[i]);
      s += 0.5 * (v_[i - 1] + (*this)(top)) * (top - T_[i - 1]);
      if (T <= T_[i]) return s;
    }
    return s + v_.back() * (T - T_.back());
  };
  return primitive(b) - primitive(a);
}

Real TemperatureTable::maxValue() const { return *std::max_element(v_.begin(), v_.end()); }
Real TemperatureTable::minValue() const { return *std::min_element(v_.begin(), v_.end()); }

ThermalMaterial::ThermalMaterial(const Input& in)
    : expansion_(in.real("expansion")), taylorQuinney_(in.real("taylor_quinney")) {
  auto property = [&](const char* key, const char* tableKey, const char* unit,
                      const char* what) {
    const bool constant = in.has(key), table = in.has(tableKey);
    if (constant == table)
      in.fail(constant ? tableKey : key, constant ? "both a constant and a table" : "neither",
              std::string("exactly one of '") + key + "' or '" + tableKey + "' (" + what + ")");
    return constant ? TemperatureTable(in.real(key))
                    : TemperatureTable(in.section(tableKey), unit, what);
  };
  conductivity_ = property("conductivity", "conductivity_table", "W/(m K)", "conductivity");
  specificHeat_ = property("specific_heat", "specific_heat_table", "J/(kg K)", "specific heat");
}

ThermalMaterial ThermalMaterial::of(const Body& body, const std::string& who) {
  const Input& material = body.material();
  if (!material.has("thermal"))
    throw SetupError("'" + who + "' needs the thermal properties of body '" + body.name() +
                     "', but its material (" + material.where() +
                     ") has no `thermal:` section. Add one (see tlsph help thermal-material) "
                     "or take '" + who + "' out of the case.");
  return ThermalMaterial(material.section("thermal").validated(schema()));
}

}  // namespace tlsph
