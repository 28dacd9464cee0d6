// Temperature-dependent yield, thermal -> mechanics: after each thermal window the flow stress
// reads the new temperature. The mechanics module's flow stress reads `material_temperature`;
// this exchange copies the thermal module's `temperature` into it (once at set-up, so both start
// equal, and after every window).
#include "coupling/exchange.hpp"

namespace tlsph {
namespace {

class TemperatureDependentYield : public Exchange {
 public:
  static Schema schema() {
    return Schema("temperature-dependent-yield",
                  "The flow stress follows the thermal module's temperature (copied into the "
                  "mechanics' material_temperature after every thermal window).");
  }
  TemperatureDependentYield(const Input&, Scene&) {}
  std::string name() const override { return "temperature-dependent-yield"; }
  std::vector<std::string> reads() const override { return {"temperature"}; }
  std::vector<std::string> writes() const override { return {"material_temperature"}; }

  void initialize(Scene& scene) override {
    for (auto& b : scene.bodies)
      pairs_.push_back({&b->fields.require<Real>("temperature", name()),
                        &b->fields.require<Real>("material_temperature", name())});
    copy();
  }
  void afterWindow(Scene&, Real) override { copy(); }

 private:
  void copy() {
    for (auto& [from, to] : pairs_) *to = *from;
  }
  std::vector<std::pair<const std::vector<Real>*, std::vector<Real>*>> pairs_;
};

}  // namespace
TLSPH_REGISTER(ExchangeRegistry, TemperatureDependentYield, "temperature-dependent-yield")
}  // namespace tlsph
