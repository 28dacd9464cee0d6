// The two simplest flow stress "models": a constant yield stress (perfect plasticity) and none
// at all (linear elastic, the default when a material has no flow_stress section).
#include "physics/mechanics/flow_stress.hpp"

namespace tlsph {
namespace {

class PerfectlyPlasticFlowStress : public FlowStress {
 public:
  static Schema schema() {
    Schema s("perfectly-plastic", "Constant yield stress, no hardening (elastic-perfectly plastic).");
    s.real("yield_stress", "Pa", "yield stress sigma_y").positive();
    return s;
  }
  explicit PerfectlyPlasticFlowStress(const Input& in) : sigmaY_(in.real("yield_stress")) {}
  Value evaluate(Real, Real, Real) const override { return Value{sigmaY_, 0.0, 0.0}; }
  bool neverSoftens() const override { return true; }

 private:
  Real sigmaY_;
};

class ElasticOnlyFlowStress : public FlowStress {
 public:
  static Schema schema() {
    return Schema("none", "No plasticity: the material stays linear elastic (hypoelastic).");
  }
  explicit ElasticOnlyFlowStress(const Input&) {}
  Value evaluate(Real, Real, Real) const override {
    return Value{std::numeric_limits<Real>::infinity(), 0.0, 0.0};
  }
  bool elastic() const override { return true; }
};

}  // namespace
TLSPH_REGISTER(FlowStressRegistry, PerfectlyPlasticFlowStress, "perfectly-plastic")
TLSPH_REGISTER(FlowStressRegistry, ElasticOnlyFlowStress, "none")
}  // namespace tlsph
