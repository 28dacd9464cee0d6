// Thermal expansion, thermal -> mechanics: the mechanical rate of deformation is
// d - alpha dT/dt I (method.md §4). The rate is taken from the change of the temperature the
// thermal module's temperature since the last update, after every thermal window; in adiabatic
// scenes (no thermal module) from the locally heated material_temperature, after every step. The thermal
// strain of a window is applied during the next one (staggered coupling); its integral, the
// total thermal strain alpha (T - T0), is exact.
#include "coupling/exchange.hpp"
#include "physics/thermal/thermal_material.hpp"

namespace tlsph {
namespace {

class ThermalExpansion : public Exchange {
 public:
  static Schema schema() {
    Schema s("thermal-expansion",
             "Thermal strain rate alpha dT/dt removed from the mechanical rate of deformation.");
    s.real("alpha", "1/K", "linear expansion coefficient; default: the material's thermal.expansion")
        .optional().nonNegative();
    return s;
  }
  ThermalExpansion(const Input& in, Scene& scene) {
    if (in.has("alpha")) alpha_ = in.real("alpha");
    perStep_ = !scene.bodies.empty() && !scene.bodies.front()->fields.has("temperature");
  }
  std::string name() const override { return "thermal-expansion"; }
  std::vector<std::string> reads() const override {
    return {perStep_ ? "material_temperature" : "temperature"};
  }
  std::vector<std::string> writes() const override { return {"thermal_strain_rate"}; }

  void initialize(Scene& scene) override {
    for (auto& b : scene.bodies) {
      Link l;
      l.alpha = alpha_ >= 0 ? alpha_ : ThermalMaterial::of(*b, name()).expansion();
      l.T = &b->fields.require<Real>(reads().front(), name());
      l.rate = &b->fields.require<Real>("thermal_strain_rate", name());
      l.previous = *l.T;
      links_.push_back(std::move(l));
    }
  }
  void afterStep(Scene&, Real dt) override {
    if (perStep_) update(dt);
  }
  void afterWindow(Scene&, Real window) override {
    if (!perStep_) update(window);
  }
  // The temperatures of the last update, from which the next rate is taken.
  void saveState(ModuleArrays& state) const override {
    StateWriter w(state);
    for (std::size_t k = 0; k < links_.size(); ++k)
      w.put("previous_temperature." + std::to_string(k), links_[k].previous);
  }
  void restoreState(const ModuleArrays& state) override {
    StateReader r(state, "exchange '" + name() + "'");
    for (std::size_t k = 0; k < links_.size(); ++k)
      r.get("previous_temperature." + std::to_string(k), links_[k].previous);
  }

 private:
  struct Link {
    Real alpha;
    const std::vector<Real>* T;
    std::vector<Real>* rate;
    std::vector<Real> previous;
  };
  void update(Real dt) {
    for (auto& l : links_)
      for (std::size_t i = 0; i < l.previous.size(); ++i) {
        (*l.rate)[i] = l.alpha * ((*l.T)[i] - l.previous[i]) / dt;
        l.previous[i] = (*l.T)[i];
      }
  }
  Real alpha_ = -1.0;
  bool perStep_ = false;
  std::vector<Link> links_;
};

}  // namespace
TLSPH_REGISTER(ExchangeRegistry, ThermalExpansion, "thermal-expansion")
}  // namespace tlsph
