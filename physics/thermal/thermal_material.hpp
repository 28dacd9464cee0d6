#pragma once
// Thermal properties of a material: the `thermal` subsection of a material (schema
// "thermal-material", see `tlsph help thermal-material`). Conductivity and specific heat are
// constants or tables over temperature (linear interpolation, constant beyond the ends).
#include <string>
#include <vector>

#include "framework/body.hpp"
#include "framework/input.hpp"

namespace tlsph {

// A property tabulated over temperature: piecewise linear, held constant outside the table.
class TemperatureTable {
 public:
  TemperatureTable() = default;
  explicit TemperatureTable(Real constant) : T_{0.0}, v_{constant} {}
  // Reads {temperature: [...], value: [...]}; InputError on unsorted or mismatched lists.
  TemperatureTable(const Input& raw, const std::string& unit, const std::string& what);
  Real operator()(Real T) const;
  // The integral of the property from a to b (its unit times K), exact for the table.
  Real integral(Real a, Real b) const;
  bool constant() const { return v_.size() == 1; }
  Real maxValue() const;
  Real minValue() const;

 private:
  std::vector<Real> T_, v_;
};

class ThermalMaterial {
 public:
  static Schema schema();
  static Schema tableSchema(const std::string& unit);
  ThermalMaterial() = default;
  explicit ThermalMaterial(const Input& validated);
  // The thermal section of a body's material; SetupError naming the body when it has none.
  static ThermalMaterial of(const Body& body, const std::string& who);

  Real conductivity(Real T) const { return conductivity_(T); }  // W/(m K)
  Real specificHeat(Real T) const { return specificHeat_(T); }  // J/(kg K)
  // The enthalpy change from T0 to T1, int c dT (J/kg): what the temperature ODE, m c(T)
  // dT/dt = heat rate, conserves, and so the heat balance's measure of a particle's heat.
  Real enthalpyChange(Real T0, Real T1) const { return specificHeat_.integral(T0, T1); }
  Real expansion() const { return expansion_; }                  // 1/K
  Real taylorQuinney() const { return taylorQuinney_; }          // 1
  // True when conductivity and specific heat do not depend on temperature (a linear ODE).
  bool constantProperties() const {
    return conductivity_.constant() && specificHeat_.constant();
  }
  Real maxConductivity() const { return conductivity_.maxValue(); }
  Real minSpecificHeat() const { return specificHeat_.minValue(); }

 private:
  TemperatureTable conductivity_, specificHeat_;
  Real expansion_ = 0.0, taylorQuinney_ = 0.9;
};

}  // namespace tlsph
