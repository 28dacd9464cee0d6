// Friction heating at tool contacts, mechanics -> thermal: the power dissipated by Coulomb
// friction at each contacting particle (friction_power, W) is heat, of which the fraction
// `partition` goes into the body and the rest into the tool (the heat partition of forging
// codes: Abaqus' gap heat generation fraction, LS-DYNA's contact FRCENG).
//  - With a thermal module: the heat of the window's steps is added to heat_source (per unit
//    reference volume) before the thermal window.
//  - Adiabatic scenes: the particle heats locally, dT = partition P dt / (m c(T)).
#include <optional>

#include "coupling/exchange.hpp"
#include "physics/thermal/thermal_material.hpp"

namespace tlsph {
namespace {

class FrictionHeating : public Exchange {
 public:
  static Schema schema() {
    Schema s("friction-heating",
             "Heat from Coulomb friction at tool contacts; a fraction enters the body.");
    s.real("partition", "1", "fraction of the friction heat that enters the body")
        .defaultValue(0.5).nonNegative().atMost(1.0);
    return s;
  }
  FrictionHeating(const Input& in, Scene& scene) : partition_(in.real("partition")) {
    adiabatic_ = !scene.bodies.empty() && !scene.bodies.front()->fields.has("heat_source");
  }
  std::string name() const override {
    return adiabatic_ ? "friction-heating (adiabatic)" : "friction-heating";
  }
  std::vector<std::string> reads() const override { return {"friction_power"}; }
  std::vector<std::string> writes() const override {
    return {adiabatic_ ? "material_temperature" : "heat_source"};
  }

  void initialize(Scene& scene) override {
    for (auto& b : scene.bodies) {
      Link l;
      l.body = b.get();
      l.material = ThermalMaterial::of(*b, name());
      l.power = &b->fields.require<Real>("friction_power", name());
      l.target = &b->fields.require<Real>(writes().front(), name());
      if (!adiabatic_) l.heat.assign(b->size(), 0.0);
      links_.push_back(std::move(l));
    }
  }

  void afterStep(Scene&, Real dt) override {
    for (auto& l : links_) {
      const auto& P = *l.power;
      auto& target = *l.target;
      const auto& m = l.body->m();
      const auto& V = l.body->V();
      for (std::size_t i = 0; i < P.size(); ++i) {
        if (P[i] == 0.0) continue;
        const Real q = partition_ * P[i] * dt;  // J into particle i
        if (adiabatic_)
          target[i] += q / (m[i] * l.material->specificHeat(target[i]));
        else
          l.heat[i] += q / V[i];  // J/m^3 of reference volume
        generated_ += q;
      }
    }
  }

  void beforeWindow(Scene&, Real, Real window) override {
    if (adiabatic_) return;
    for (auto& l : links_)
      for (std::size_t i = 0; i < l.heat.size(); ++i) {
        (*l.target)[i] += l.heat[i] / window;  // adds to the other sources of the window
        l.heat[i] = 0.0;
      }
  }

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
    for (const auto& l : links_)
      if (!adiabatic_) w.put("heat." + l.body->name(), l.heat);
  }
  void restoreState(const ModuleArrays& state) override {
    StateReader r(state, "exchange '" + name() + "'");
    generated_ = r.real("heat_generated");
    for (auto& l : links_)
      if (!adiabatic_) r.get("heat." + l.body->name(), l.heat);
  }

 private:
  struct Link {
    Body* body;
    std::optional<ThermalMaterial> material;
    const std::vector<Real>* power;
    std::vector<Real>* target;
    std::vector<Real> heat;  // J/m^3 accumulated over the current window
  };
  Real partition_;
  bool adiabatic_ = false;
  std::vector<Link> links_;
  Real generated_ = 0.0;
};

}  // namespace
TLSPH_REGISTER(ExchangeRegistry, FrictionHeating, "friction-heating")
}  // namespace tlsph
