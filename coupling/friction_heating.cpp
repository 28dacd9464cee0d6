// Friction heating, mechanics -> thermal: the power dissipated by Coulomb friction at each
// contacting particle is heat. At a tool (friction_power, W) the fraction `partition` goes into
// the body and the rest into the tool (the heat partition of forging codes: Abaqus' gap heat
// generation fraction, LS-DYNA's contact FRCENG); between two bodies (body_friction_power, W)
// each particle of a pair already holds its half, and all of it stays in the bodies.
//  - With a thermal module: the heat of the window's steps is added to heat_source (per unit
//    reference volume) before the thermal window.
//  - Adiabatic scenes: the particle heats locally, dT = partition P dt / (m c(T)).
#include <optional>

#include "coupling/exchange.hpp"
#include "coupling/window_heat.hpp"
#include "physics/thermal/thermal_material.hpp"

namespace tlsph {
namespace {

class FrictionHeating : public Exchange {
 public:
  static Schema schema() {
    Schema s("friction-heating",
             "Heat from Coulomb friction at tool contacts (a fraction enters the body) and "
             "between bodies (half into each).");
    s.real("partition", "1", "fraction of the friction heat at a tool that enters the body")
        .defaultValue(0.5).nonNegative().atMost(1.0);
    return s;
  }
  FrictionHeating(const Input& in, Scene& scene) : partition_(in.real("partition")) {
    adiabatic_ = !scene.bodies.empty() && !scene.bodies.front()->fields.has("heat_source");
  }
  std::string name() const override {
    return adiabatic_ ? "friction-heating (adiabatic)" : "friction-heating";
  }
  std::vector<std::string> reads() const override {
    return {"friction_power", "body_friction_power"};
  }
  std::vector<std::string> writes() const override {
    return {adiabatic_ ? "material_temperature" : "heat_source"};
  }

  void initialize(Scene& scene) override {
    for (auto& b : scene.bodies) {
      Link l;
      l.body = b.get();
      l.material = ThermalMaterial::of(*b, name());
      l.power = &b->fields.require<Real>("friction_power", name());
      l.bodyPower = &b->fields.require<Real>("body_friction_power", name());
      l.target = &b->fields.require<Real>(writes().front(), name());
      if (!adiabatic_) heat_.addBody(*b, *l.target);
      links_.push_back(std::move(l));
    }
  }

  void afterStep(Scene&, Real dt) override {
    for (std::size_t k = 0; k < links_.size(); ++k) {
      Link& l = links_[k];
      const auto& P = *l.power;
      const auto& Pb = *l.bodyPower;
      auto& target = *l.target;
      const auto& m = l.body->m();
      const auto& V = l.body->V();
      for (std::size_t i = 0; i < P.size(); ++i) {
        if (P[i] == 0.0 && Pb[i] == 0.0) continue;
        const Real q = (partition_ * P[i] + Pb[i]) * dt;  // J into particle i
        if (adiabatic_)
          target[i] += q / (m[i] * l.material->specificHeat(target[i]));
        else
          heat_.heat(k)[i] += q / V[i];  // J/m^3 of reference volume
        generated_ += q;
      }
    }
  }

  void beforeWindow(Scene&, Real, Real window) override { heat_.flush(window); }

  void recordHistory(const Scene&, HistoryRow& row) const override {
    row.set("friction_heat", "J", generated_);
  }
  void writeSummary(nlohmann::json& s) const override {
    s["coupling"]["friction_heat_J"] = generated_;
  }
  // The heat accumulated in the current window (a checkpoint may fall inside one) and the total.
  void saveState(ModuleArrays& state) const override {
    StateWriter w(state);
    w.put("heat_generated", generated_);
    heat_.save(w);
  }
  void restoreState(const ModuleArrays& state) override {
    StateReader r(state, "exchange '" + name() + "'");
    generated_ = r.real("heat_generated");
    heat_.restore(r);
  }

 private:
  struct Link {
    Body* body;
    std::optional<ThermalMaterial> material;
    const std::vector<Real>* power;      // at tools
    const std::vector<Real>* bodyPower;  // between bodies
    std::vector<Real>* target;
  };
  Real partition_;
  bool adiabatic_ = false;
  std::vector<Link> links_;
  WindowHeat heat_;  // with a thermal module: the heat of the current window
  Real generated_ = 0.0;
};

}  // namespace
TLSPH_REGISTER(ExchangeRegistry, FrictionHeating, "friction-heating")
}  // namespace tlsph
