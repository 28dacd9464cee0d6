#pragma once
// Isotropic linear elastic constants, read from the material's `elastic` section.
#include "framework/input.hpp"

namespace tlsph {

struct ElasticConstants {
  Real youngsModulus = 0.0;  // E (Pa)
  Real poissonRatio = 0.0;   // nu (1)
  Real shearModulus = 0.0;   // G = E / (2 (1 + nu)) (Pa)
  Real bulkModulus = 0.0;    // K = E / (3 (1 - 2 nu)) (Pa)

  // P-wave (constrained) modulus K + 4G/3: the dilatational wave speed is sqrt(M / rho).
  Real dilatationalModulus() const { return bulkModulus + 4.0 * shearModulus / 3.0; }

  static ElasticConstants fromModuli(Real E, Real nu);
  // Validates the raw `elastic` section (file:line errors for bad values).
  static ElasticConstants fromInput(const Input& raw);
  static Schema schema();
};

}  // namespace tlsph
