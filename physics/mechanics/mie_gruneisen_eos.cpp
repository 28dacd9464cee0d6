// Mie-Gruneisen equation of state with a linear shock Hugoniot (us = c0 + s up), in the usual
// explicit-code form with mu = rho/rho0 - 1 = 1/J - 1 and e the internal energy per reference
// volume:
//   compression: p = rho0 c0^2 mu (1 + (1 - gamma0/2) mu) / (1 - (s - 1) mu)^2 + gamma0 e
//   tension:     p = rho0 c0^2 mu + gamma0 e
#include <algorithm>

#include "physics/mechanics/equation_of_state.hpp"

namespace tlsph {
namespace {

class MieGruneisenEquationOfState : public EquationOfState {
 public:
  static Schema schema() {
    Schema s("mie-gruneisen", "Mie-Gruneisen pressure on a linear us-up shock Hugoniot.");
    s.real("c0", "m/s", "bulk sound speed (intercept of the us-up line)").positive();
    s.real("s", "1", "slope of the us-up line").nonNegative();
    s.real("gamma0", "1", "Gruneisen coefficient").nonNegative();
    return s;
  }
  MieGruneisenEquationOfState(const Input& in, Real rho0, Real /*K*/)
      : k_(rho0 * in.real("c0") * in.real("c0")), s_(in.real("s")), g_(in.real("gamma0")) {}

  Real pressure(Real J, Real e) const override {
    const Real mu = 1.0 / J - 1.0;
    if (mu <= 0.0) return k_ * mu + g_ * e;
    const Real a = 1.0 - 0.5 * g_, D = 1.0 - (s_ - 1.0) * mu;
    return k_ * mu * (1.0 + a * mu) / (D * D) + g_ * e;
  }
  // -J dp/dJ = (1 + mu) dp/dmu at constant e.
  Real tangentBulkModulus(Real J, Real e) const override {
    const Real mu = 1.0 / J - 1.0;
    if (mu <= 0.0) return k_ * (1.0 + mu);
    const Real a = 1.0 - 0.5 * g_, b = s_ - 1.0;
    const Real D = std::max(1.0 - b * mu, 1e-3);  // beyond the Hugoniot's limit compression
    const Real N = mu * (1.0 + a * mu), dN = 1.0 + 2.0 * a * mu;
    const Real dD = -2.0 * b * D;  // d(D^2)/dmu
    const Real dp = k_ * (dN * D * D - N * dD) / (D * D * D * D);
    return std::max(dp, k_) * (1.0 + mu);
  }

 private:
  Real k_, s_, g_;
};

}  // namespace
TLSPH_REGISTER(EquationOfStateRegistry, MieGruneisenEquationOfState, "mie-gruneisen")
}  // namespace tlsph
