// Linear equation of state p = -K (J - 1) (method.md §2), K from the elastic constants unless
// given here.
#include "physics/mechanics/equation_of_state.hpp"

namespace tlsph {
namespace {

class LinearEquationOfState : public EquationOfState {
 public:
  static Schema schema() {
    Schema s("linear", "Linear pressure p = -K (J - 1).");
    s.real("bulk_modulus", "Pa", "bulk modulus K (default: from the elastic section)")
        .optional().positive();
    return s;
  }
  LinearEquationOfState(const Input& in, Real /*rho0*/, Real K)
      : K_(in.has("bulk_modulus") ? in.real("bulk_modulus") : K) {}
  Real pressure(Real J, Real) const override { return -K_ * (J - 1.0); }
  Real tangentBulkModulus(Real J, Real) const override { return K_ * J; }

 private:
  Real K_;
};

}  // namespace
TLSPH_REGISTER(EquationOfStateRegistry, LinearEquationOfState, "linear")
}  // namespace tlsph
