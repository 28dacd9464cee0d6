// Plastic heating, mechanics -> thermal (Taylor-Quinney): the heat per unit reference volume of
// one step is beta * J * sigma_y * dep (sigma_y dep is the plastic work per unit current volume,
// J converts it to the reference volume the thermal module works in).
//  - With a thermal module (field heat_source exists): the heat of the window's steps is
//    accumulated and handed over as the source rate heat/W before the thermal window.
//  - Adiabatic scenes (no thermal module): the particle heats locally,
//    dT = beta J sigma_y dep / (rho0 c(T)), straight into the temperature the flow stress reads.
#include <optional>
#include <vector>

#include "coupling/exchange.hpp"
#include "coupling/window_heat.hpp"
#include "physics/thermal/thermal_material.hpp"

namespace tlsph {
namespace {

class PlasticHeating : public Exchange {
 public:
  static Schema schema() {
    Schema s("plastic-heating",
             "Plastic work to heat (Taylor-Quinney). With a thermal module it feeds heat_source; "
             "without one it heats each particle locally (adiabatic, no ODE solve).");
    s.real("beta", "1",
           "Taylor-Quinney factor; default: the material's thermal.taylor_quinney")
        .optional().nonNegative().atMost(1.0);
    return s;
  }
  PlasticHeating(const Input& in, Scene& scene) {
    if (in.has("beta")) beta_ = in.real("beta");
    adiabatic_ = !scene.bodies.empty() && !scene.bodies.front()->fields.has("heat_source");
  }
  std::string name() const override { return adiabatic_ ? "plastic-heating (adiabatic)" : "plastic-heating"; }
  std::vector<std::string> reads() const override {
    return {"flow_stress", "plastic_strain_increment", "jacobian"};
  }
  std::vector<std::string> writes() const override {
    return {adiabatic_ ? "material_temperature" : "heat_source"};
  }

  void initialize(Scene& scene) override {
    for (auto& b : scene.bodies) {
      Link l;
      l.body = b.get();
      l.material = ThermalMaterial::of(*b, "plastic-heating");
      l.beta = beta_ >= 0 ? beta_ : l.material->taylorQuinney();
      l.sigmaY = &b->fields.require<Real>("flow_stress", "plastic-heating");
      l.dep = &b->fields.require<Real>("plastic_strain_increment", "plastic-heating");
      l.J = &b->fields.require<Real>("jacobian", "plastic-heating");
      l.target = &b->fields.require<Real>(writes().front(), "plastic-heating");
      if (!adiabatic_) heat_.addBody(*b, *l.target);
      links_.push_back(std::move(l));
    }
  }

  void afterStep(Scene&, Real) override {
    for (std::size_t k = 0; k < links_.size(); ++k) {
      Link& l = links_[k];
      const Index n = static_cast<Index>(l.body->size());
      const Real rho0 = l.body->density();
      const auto &sy = *l.sigmaY, &dep = *l.dep, &J = *l.J;
      auto& target = *l.target;
      Real total = 0.0;
      if (adiabatic_) {
#pragma omp parallel for reduction(+ : total)
        for (Index i = 0; i < n; ++i) {
          if (dep[i] == 0.0) continue;  // elastic: no heat (most particles of most steps)
          const Real q = l.beta * J[i] * sy[i] * dep[i];  // J/m^3 of reference volume
          target[i] += q / (rho0 * l.material->specificHeat(target[i]));
          total += q * l.body->V()[i];
        }
      } else {
        std::vector<Real>& heat = heat_.heat(k);
#pragma omp parallel for reduction(+ : total)
        for (Index i = 0; i < n; ++i) {
          // An elastic particle makes no heat; an elastic-only material (flow_stress none) has
          // sigma_y = inf, and inf * 0 put NaN into the heat source of a deformable die.
          const Real q = dep[i] == 0.0 ? 0.0 : l.beta * J[i] * sy[i] * dep[i];
          heat[i] += q;
          total += q * l.body->V()[i];
        }
      }
      heatGenerated_ += total;
    }
  }

  void beforeWindow(Scene&, Real, Real window) override { heat_.flush(window); }

  void recordHistory(const Scene&, HistoryRow& row) const override {
    row.set("plastic_heat", "J", heatGenerated_);
  }
  // The heat accumulated in the current window (a checkpoint may fall inside one) and the total.
  void saveState(ModuleArrays& state) const override {
    StateWriter w(state);
    w.put("heat_generated", heatGenerated_);
    heat_.save(w);
  }
  void restoreState(const ModuleArrays& state) override {
    StateReader r(state, "exchange '" + name() + "'");
    heatGenerated_ = r.real("heat_generated");
    heat_.restore(r);
  }
  void writeSummary(nlohmann::json& s) const override {
    s["coupling"]["plastic_heat_J"] = heatGenerated_;
    s["coupling"]["plastic_heating_mode"] = adiabatic_ ? "adiabatic" : "conduction";
  }

 private:
  struct Link {
    Body* body;
    std::optional<ThermalMaterial> material;
    Real beta;
    const std::vector<Real>*sigmaY, *dep, *J;
    std::vector<Real>* target;
  };
  Real beta_ = -1.0;
  bool adiabatic_ = false;
  std::vector<Link> links_;
  WindowHeat heat_;  // with a thermal module: the heat of the current window
  Real heatGenerated_ = 0.0;
};

}  // namespace
TLSPH_REGISTER(ExchangeRegistry, PlasticHeating, "plastic-heating")
}  // namespace tlsph
