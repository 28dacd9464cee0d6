#pragma once
// Flow stress models sigma_y(ep, epdot, T) for J2 plasticity, selected by the `type` key of the
// material's `flow_stress` section. Each model registers itself from its own source file:
//   TLSPH_REGISTER(FlowStressRegistry, JohnsonCookFlowStress, "johnson-cook")
#include <limits>

#include "framework/lanes.hpp"
#include "framework/registry.hpp"

namespace tlsph {

class FlowStress {
 public:
  static constexpr const char* category = "flow-stress";
  virtual ~FlowStress() = default;

  // The flow stress and its partial derivatives, which the radial return's Newton iteration
  // uses (analytic, so the return costs one evaluation per iteration).
  struct Value {
    Real stress = 0.0;       // sigma_y (Pa)
    Real dStrain = 0.0;      // d sigma_y / d ep (Pa)
    Real dRate = 0.0;        // d sigma_y / d epdot (Pa s)
  };
  // ep: equivalent plastic strain (1); epdot: equivalent plastic strain rate (1/s); T (K).
  virtual Value evaluate(Real ep, Real epdot, Real T) const = 0;
#if TLSPH_SIMD
  // Four evaluations, lane k at (ep[k], epdot[k], T[k]), for the stress update's four-particle
  // return mapping; only the lanes whose bit is set in `lanes` are used (the others may hold
  // anything). The default calls evaluate for those lanes; a law whose cost matters overrides
  // it with vector arithmetic (Johnson-Cook: one 4-lane log/exp for the four pow and log).
  struct Value4 {
    Lanes4 stress, dStrain, dRate;
  };
  virtual Value4 evaluate4(Lanes4 ep, Lanes4 epdot, Lanes4 T, int lanes) const {
    alignas(32) double e[4], r[4], t[4], s[4] = {}, ds[4] = {}, dr[4] = {};
    store4(e, ep), store4(r, epdot), store4(t, T);
    for (int k = 0; k < 4; ++k) {
      if (!(lanes >> k & 1)) continue;
      const Value v = evaluate(e[k], r[k], t[k]);
      s[k] = v.stress, ds[k] = v.dStrain, dr[k] = v.dRate;
    }
    return Value4{load4(s), load4(ds), load4(dr)};
  }
#endif
  Real stress(Real ep, Real epdot, Real T) const { return evaluate(ep, epdot, T).stress; }
  // The temperature (K) from which the law has no strength left (sigma_y = 0), for a law that
  // has one (its case key is then `melt_temperature`); infinity otherwise. A body must start
  // below it (MechanicalMaterial::fromBody): a body that starts liquid is not a solid problem.
  virtual Real meltTemperature() const { return std::numeric_limits<Real>::infinity(); }
  // True for the linear elastic "model" (no yield): the stress update skips the return.
  virtual bool elastic() const { return false; }
  // True if sigma_y(ep + d, epdot, T) >= sigma_y(ep, 0, T) for all d, epdot >= 0 (no strain or
  // rate softening): the return mapping may then decide plasticity from the law at its first
  // guess and skip the yield test. False unless a model guarantees it.
  virtual bool neverSoftens() const { return false; }
};

using FlowStressRegistry = Registry<FlowStress>;

}  // namespace tlsph
