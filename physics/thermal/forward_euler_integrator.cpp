// The paper's explicit scheme (eq. 63-65): T^{n+1} = T^n + dt C^-1 (h_ext - h_int), sub-stepped
// inside each window at the explicit stability limit times a safety factor. A fixed `substep`
// beyond the limit is allowed (to reproduce the paper's behaviour) but the growing odd-even
// oscillation it causes is detected and stopped with an InstabilityError.
#include <cmath>
#include <sstream>
#include <vector>

#include "framework/errors.hpp"
#include "physics/thermal/thermal_integrator.hpp"

namespace tlsph {
namespace {

class ForwardEulerIntegrator : public ThermalIntegrator {
 public:
  static Schema schema() {
    Schema s("forward-euler",
             "Explicit forward Euler (the paper's eq. 63), sub-stepped inside each window at "
             "safety * the explicit stability limit 2 / (1.1 lambda_max), lambda_max of the "
             "conduction Jacobian estimated by Lanczos every window (about dr^2/(2 d alpha)). "
             "Cheap per step but needs ~window/dt_T steps: for stiff cases use arkode-dirk.");
    s.real("safety", "1", "fraction of the stability limit used as the substep")
        .defaultValue(0.9).positive().atMost(1.0);
    s.real("substep", "s",
           "fixed substep instead of the stability limit; beyond the limit the run becomes "
           "unstable and is stopped with an error naming the particle")
        .optional().positive();
    s.integer("growth_steps", "consecutive steps of growing sign-alternating change at one "
                              "particle that are reported as an instability")
        .defaultValue(8).atLeast(2);
    return s;
  }
  explicit ForwardEulerIntegrator(const Input& in)
      : safety_(in.real("safety")), growthSteps_(in.integer("growth_steps")) {
    if (in.has("substep")) substep_ = in.real("substep");
  }
  std::string name() const override { return "forward-euler"; }
  bool usesExplicitLimit() const override { return true; }  // the substep and the guard

  void advance(ThermalRhs& rhs, Real t, Real dt, std::vector<Real>& T) override {
    const std::size_t n = T.size();
    const Real limit = rhs.explicitStableStep(T.data());
    const Real h = substep_ > 0.0 ? substep_ : safety_ * limit;
    const long count = std::max(1L, static_cast<long>(std::ceil(dt / h * (1.0 - 1e-12))));
    const Real step = dt / static_cast<Real>(count);
    rate_.resize(n);
    change_.assign(n, 0.0);
    growth_.assign(n, 0);
    integral_.assign(n, 0.0);
    for (long s = 0; s < count; ++s) {
      rhs.rhs(t + s * step, T.data(), rate_.data());
      ++stats_.rhsEvaluations;
      ++stats_.steps;
      for (std::size_t i = 0; i < n; ++i) {
        const Real d = step * rate_[i];
        integral_[i] += step * T[i];  // the rate at the step's start held over the step
        T[i] += d;
        if (!std::isfinite(T[i])) fail(rhs, s, t + (s + 1) * step, i, d, step, limit);
        // A forward Euler step beyond the limit amplifies the highest mode by |1 - dt lambda|
        // > 1 with alternating sign; a stable run never shows that for long.
        const bool growing = d * change_[i] < 0.0 && std::abs(d) > std::abs(change_[i]) &&
                             std::abs(d) > 1e-12 * (1.0 + std::abs(T[i]));
        growth_[i] = growing ? growth_[i] + 1 : 0;
        change_[i] = d;
        if (growth_[i] >= growthSteps_) fail(rhs, s, t + (s + 1) * step, i, d, step, limit);
      }
    }
  }
  IntegratorStats stats() const override { return stats_; }
  // One-step method: rate_, change_ and growth_ are reset at every window, so the statistics
  // are all there is to restore (a restart is bit-exact, unless the limit's floor binds: it
  // reads the kept diagonal, which a checkpoint does not hold; see estimateStableStep).
  void saveState(ModuleArrays& state) const override {
    StateWriter w(state);
    stats_.save(w);
  }
  void restoreState(const ModuleArrays& state) override {
    stats_.restore(StateReader(state, "integrator 'forward-euler'"));
  }
  nlohmann::json summary() const override {
    nlohmann::json j = ThermalIntegrator::summary();
    j["safety"] = safety_;
    if (substep_ > 0.0) j["substep"] = substep_;
    return j;
  }

 private:
  [[noreturn]] void fail(ThermalRhs& rhs, long s, Real t, std::size_t i, Real d, Real step,
                         Real limit) const {
    std::ostringstream os;
    os << "forward-euler: the temperature became unstable at substep " << s + 1
       << " (t = " << t << " s) at " << rhs.describe(i)
       << ": temperature oscillates with growing amplitude (change " << d
       << " K in one substep). The substep " << step
       << " s exceeds the explicit stability limit " << limit << " s. "
       << (substep_ > 0.0 ? "Remove `substep` (forward Euler then sub-steps at the limit) or "
                          : "")
       << "use `integrator: {type: arkode-dirk}`, which is stable at any step.";
    throw InstabilityError(os.str());
  }

  Real safety_;
  long growthSteps_;
  Real substep_ = 0.0;
  std::vector<Real> rate_, change_;
  std::vector<int> growth_;
  IntegratorStats stats_;
};

}  // namespace
TLSPH_REGISTER(ThermalIntegratorRegistry, ForwardEulerIntegrator, "forward-euler")
}  // namespace tlsph
