// `integrator: {type: auto}`: picks arkode-erk or arkode-dirk at the first window from the
// stiffness ratio r = window / explicit stability limit (ThermalRhs::explicitStableStep).
//
// Why the threshold (explicit_up_to, default 300): an explicit method needs about r steps per
// window whatever its tolerance (its step is bounded by stability, not accuracy), the implicit
// one a handful of steps per window once the start-up transient is past, each a Newton-Krylov
// solve (Jacobi-PCG, iterations growing like sqrt of its step) that costs ~20 explicit steps.
// Measured on the copper slab of cases/stability (1296 particles, one core, default
// tolerances, 10 windows of r limits, medians of 3; re-measured in session 21 after arkode-erk
// stopped estimating the limit every window and began restarting on each one): arkode-erk
// takes 0.73-0.79 steps and 0.6-0.8 ms per explicit limit whatever r; arkode-dirk 0.09 / 0.14
// / 0.20 / 0.26 s per window at r = 30 / 100 / 300 / 1000 (growing like log r). Whole runs,
// ERK against DIRK: 0.23 / 0.92 s at 30x, 0.66 / 1.40 s at 100x, 1.86 / 2.05 s at 300x, 5.98
// / 2.60 s at 1000x, with the same L2 error against the Fourier series (0.028, 0.025, 0.006 K;
// under 5e-5 K at 1000x). The crossover is near 350x; below it the explicit method is cheaper
// and has no linear solver to tune. Re-run: `--set coupling.window=W --set time.end=10W --set
// modules.thermal.integrator.type=T` on cases/stability/copper_slab.yaml, W = 7.27e-5 s x r.
//
// The choice is made once: switching integrators between windows would restart the step-size
// history at every switch and make the run depend on where the ratio crossed the threshold.
// What was picked, the ratio and the threshold go to the log (stderr) and summary.json.
#include <cstdio>
#include <sstream>

#include "physics/thermal/thermal_integrator.hpp"

namespace tlsph {
namespace {

class AutoThermalIntegrator : public ThermalIntegrator {
 public:
  static Schema schema() {
    Schema s("auto",
             "Picks the thermal integrator at the first window from the stiffness ratio "
             "r = coupling window / explicit stability limit: arkode-erk when r <= "
             "explicit_up_to, arkode-dirk otherwise. Says which it picked and why (log line and "
             "summary.json thermal.integrator).");
    s.real("explicit_up_to", "1",
           "largest ratio window / explicit stability limit at which the explicit arkode-erk is "
           "picked (it needs ~r steps per window; arkode-dirk a few)")
        .defaultValue(300.0).positive();
    s.real("rtol", "1", "relative tolerance, passed to the picked integrator").defaultValue(1e-6)
        .positive();
    s.real("atol", "K", "absolute tolerance, passed to the picked integrator").defaultValue(1e-8)
        .positive();
    s.integer("max_steps", "maximum internal steps per window").defaultValue(500000).atLeast(1);
    s.boolean("reset_every_window", "passed to the picked integrator (see arkode-dirk)")
        .defaultValue("false");
    return s;
  }
  explicit AutoThermalIntegrator(const Input& in)
      : threshold_(in.real("explicit_up_to")),
        rtol_(in.real("rtol")),
        atol_(in.real("atol")),
        maxSteps_(in.integer("max_steps")),
        resetEveryWindow_(in.boolean("reset_every_window")),
        file_(in.file()),
        path_(in.path()) {}

  std::string name() const override { return "auto"; }

  void advance(ThermalRhs& rhs, Real t, Real dt, std::vector<Real>& T) override {
    if (!picked_) pick(rhs, dt, T);
    picked_->advance(rhs, t, dt, T);
  }
  const std::vector<Real>& temperatureIntegral() const override {
    return picked_ ? picked_->temperatureIntegral() : integral_;
  }
  void problemChanged() override {
    if (picked_) picked_->problemChanged();
  }
  IntegratorStats stats() const override { return picked_ ? picked_->stats() : IntegratorStats{}; }
  bool unconditionallyStable() const override {
    return picked_ && picked_->unconditionallyStable();
  }
  // Before the pick: the first window's limit decides it.
  bool usesExplicitLimit() const override { return !picked_ || picked_->usesExplicitLimit(); }
  Real acceptedError(Real Tscale) const override {
    return picked_ ? picked_->acceptedError(Tscale) : 0.0;
  }
  nlohmann::json summary() const override {
    nlohmann::json j = picked_ ? picked_->summary() : ThermalIntegrator::summary();
    j["type"] = "auto";
    j["picked"] = picked_ ? picked_->name() : "none (no window advanced)";
    if (picked_) {
      j["stiffness_ratio"] = ratio_;
      j["explicit_stable_step_s"] = limit_;
      j["window_s"] = window_;
      j["explicit_up_to"] = threshold_;
      j["reason"] = reason_;
    }
    return j;
  }
  // The choice is restart state: a restarted run must keep the integrator it started with.
  void saveState(ModuleArrays& state) const override {
    StateWriter w(state);
    w.put("implicit", picked_ ? (picked_->unconditionallyStable() ? 1L : 0L) : -1L);
    w.put("ratio", ratio_);
    w.put("limit", limit_);
    w.put("window", window_);
    if (!picked_) return;
    ModuleArrays own;
    picked_->saveState(own);
    for (auto& [name, values] : own) state["picked." + name] = std::move(values);
  }
  void restoreState(const ModuleArrays& state) override {
    const StateReader r(state, "integrator 'auto'");
    const long implicit = r.integer("implicit");
    if (implicit < 0) return;
    ratio_ = r.real("ratio");
    limit_ = r.real("limit");
    window_ = r.real("window");
    create(implicit == 1);
    picked_->restoreState(withPrefix(state, "picked."));
  }

 private:
  void pick(ThermalRhs& rhs, Real dt, const std::vector<Real>& T) {
    limit_ = rhs.explicitStableStep(T.data());
    window_ = dt;
    ratio_ = limit_ > 0.0 ? dt / limit_ : 0.0;  // an infinite limit: nothing is stiff
    create(ratio_ > threshold_);
    std::fprintf(stderr, "thermal: integrator auto picked %s: %s\n", picked_->name().c_str(),
                 reason_.c_str());
  }
  void create(bool implicit) {
    std::ostringstream why;
    why.precision(3);
    why << "the window " << window_ << " s is " << ratio_ << "x the explicit stability limit "
        << limit_ << " s, " << (implicit ? "above" : "at most") << " explicit_up_to = "
        << threshold_ << (implicit ? ": an explicit method would need ~that many steps per window"
                                   : ": explicit steps are cheaper than implicit solves");
    reason_ = why.str();
    YAML::Node node(YAML::NodeType::Map);
    node["type"] = implicit ? "arkode-dirk" : "arkode-erk";
    node["rtol"] = rtol_;
    node["atol"] = atol_;
    node["max_steps"] = maxSteps_;
    node["reset_every_window"] = resetEveryWindow_;
    const Input sub(node, std::make_shared<InputSource>(InputSource{file_, {}, {}}), path_);
    picked_ = ThermalIntegratorRegistry::instance().create(sub);
  }

  Real threshold_, rtol_, atol_;
  long maxSteps_;
  bool resetEveryWindow_;
  std::string file_, path_;
  std::unique_ptr<ThermalIntegrator> picked_;
  Real ratio_ = 0.0, limit_ = 0.0, window_ = 0.0;
  std::string reason_;
};

}  // namespace
TLSPH_REGISTER(ThermalIntegratorRegistry, AutoThermalIntegrator, "auto")
}  // namespace tlsph
