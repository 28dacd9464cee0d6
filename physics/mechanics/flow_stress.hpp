#pragma once
// Flow stress models sigma_y(ep, epdot, T) for J2 plasticity, selected by the `type` key of the
// material's `flow_stress` section. Each model registers itself from its own source file:
//   TLSPH_REGISTER(FlowStressRegistry, JohnsonCookFlowStress, "johnson-cook")
#include <limits>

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
  Real stress(Real ep, Real epdot, Real T) const { return evaluate(ep, epdot, T).stress; }
  // True for the linear elastic "model" (no yield): the stress update skips the return.
  virtual bool elastic() const { return false; }
  // True if sigma_y(ep + d, epdot, T) >= sigma_y(ep, 0, T) for all d, epdot >= 0 (no strain or
  // rate softening): the return mapping may then decide plasticity from the law at its first
  // guess and skip the yield test. False unless a model guarantees it.
  virtual bool neverSoftens() const { return false; }
};

using FlowStressRegistry = Registry<FlowStress>;

}  // namespace tlsph
