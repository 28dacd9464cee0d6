#pragma once
// Equations of state for the pressure p (positive in compression; sigma = s - p I), selected by
// the `type` key of the material's `eos` section (default linear). Constructed with the
// material's reference density and the bulk modulus of its elastic constants.
#include "framework/registry.hpp"

namespace tlsph {

class EquationOfState {
 public:
  static constexpr const char* category = "eos";
  virtual ~EquationOfState() = default;
  // J: volume ratio (mechanical part, thermal expansion removed); e: internal energy per unit
  // reference volume (J/m^3).
  virtual Real pressure(Real J, Real e) const = 0;
  // Tangent bulk modulus -J dp/dJ (Pa), for the wave speed of the stable time step.
  virtual Real tangentBulkModulus(Real J, Real e) const = 0;
};

// Arguments: reference density rho0 (kg/m^3), bulk modulus K of the elastic section (Pa).
using EquationOfStateRegistry = Registry<EquationOfState, Real, Real>;

}  // namespace tlsph
