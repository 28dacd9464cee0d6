#include "coupling/coupling_manager.hpp"

#include "coupling/exchange_order.hpp"
#include "framework/errors.hpp"

#include <algorithm>
#include <cmath>
#include <ostream>
#include <set>

namespace tlsph {

namespace {
[[maybe_unused]] const bool registeredHelp = [] {
  HelpIndex::instance().add({"case", "coupling", &CouplingManager::schema});
  return true;
}();
}  // namespace

Schema CouplingManager::schema() {
  Schema s("coupling",
           "The coupling manager: which exchanges run and how often the windowed modules "
           "(thermal) advance relative to the stepped ones (mechanics).");
  s.sectionList("exchanges",
                "exchanges between modules, each {type: NAME, ...}: plastic-heating, "
                "thermal-expansion, temperature-dependent-yield, friction-heating")
      .defaultValue("[]").documentedBy("plastic-heating");
  s.integer("thermal_every_steps",
            "mechanics steps per thermal window (0: automatic, the window follows the thermal "
            "module's stable step, at most 1000 steps)")
      .defaultValue(1).nonNegative();
  s.real("window", "s", "window length when no stepped module runs (pure conduction)")
      .defaultValue(0.0).nonNegative();
  return s;
}

CouplingManager::CouplingManager(const Input& raw, Scene& scene,
                                 const std::vector<std::unique_ptr<Module>>& modules) {
  const Input in = raw.validated(schema());
  for (const auto& m : modules)
    (m->role() == ModuleRole::Stepped ? stepped_ : windowed_).push_back(m.get());
  stepsPerWindow_ = in.integer("thermal_every_steps");
  automaticWindow_ = stepsPerWindow_ == 0;
  fixedWindow_ = in.real("window");
  if (stepped_.empty() && !windowed_.empty() && fixedWindow_ <= 0.0)
    in.fail("window", "nothing",
            "a window length > 0 (s): no stepped module (mechanics) runs, so the coupling "
            "window sets the thermal module's step");
  // Each of the two keys has effect only with or only without a stepped module: given for
  // the other kind of scene it would be ignored while the user expects it to act.
  if (!stepped_.empty() && fixedWindow_ > 0.0)
    in.fail("window", yamlText(in.node()["window"]) + " s with the stepped module '" +
                          stepped_.front()->name() + "'",
            "no window: with a stepped module the windows are thermal_every_steps of its steps "
            "(0: automatic); window sets the step only when no stepped module runs");
  if (stepped_.empty() && in.has("thermal_every_steps"))
    in.fail("thermal_every_steps",
            yamlText(in.node()["thermal_every_steps"]) + " with no stepped module",
            "no thermal_every_steps: without a stepped module (mechanics) the windows are "
            "coupling.window long");
  std::set<std::string> types;
  for (const auto& e : in.sectionList("exchanges")) {
    // An exchange acts on every body it finds fields on: listed twice, it would apply twice
    // (plastic heat put in twice, say).
    if (!types.insert(e.typeName()).second)
      e.fail("type", "'" + e.typeName() + "' a second time",
             "each exchange once (it acts on every body)");
    exchanges_.push_back(ExchangeRegistry::instance().create(e, scene));
  }
}

CouplingManager::~CouplingManager() = default;

void CouplingManager::initialize(Scene& scene) {
  // An exchange whose fields are missing on the first body has nothing to exchange: leave it
  // out and say so in the plan, rather than fail (a scene builds only what it needs).
  std::vector<std::unique_ptr<Exchange>> kept;
  for (auto& e : exchanges_) {
    std::string missing;
    for (const auto& b : scene.bodies) {
      for (const auto& f : e->reads())
        if (!b->fields.has(f)) missing = f;
      for (const auto& f : e->writes())
        if (!b->fields.has(f)) missing = f;
    }
    if (missing.empty()) {
      e->initialize(scene);
      kept.push_back(std::move(e));
    } else {
      leftOut_.push_back(e->name() + " (no module provides the field '" + missing + "')");
    }
  }
  exchanges_ = std::move(kept);
  orderByDataFlow(exchanges_);
  // Timing sections, in the order of the loop: the step, each module, each exchange, checks.
  if (!stepped_.empty()) stableStepSlot_ = timer_.section("stable step");  // else fixed windows
  for (const auto* m : stepped_) steppedSlots_.push_back(timer_.section(m->name()));
  for (const auto* m : windowed_) windowedSlots_.push_back(timer_.section(m->name()));
  for (const auto& e : exchanges_) exchangeSlots_.push_back(timer_.section(e->name()));
  checkSlot_ = timer_.section("state checks");
}

Real CouplingManager::proposeStep(const Scene& scene) const {
  if (stepped_.empty()) return fixedWindow_;
  const SectionTimer::Scope timed(timer_, stableStepSlot_);
  return stepEstimate(scene);
}

Real CouplingManager::stepEstimate(const Scene& scene) const {
  if (stepped_.empty()) return fixedWindow_;
  Real dt = std::numeric_limits<Real>::infinity();
  for (const auto* m : stepped_) dt = std::min(dt, m->stableStep(scene));
  return dt;
}

void CouplingManager::advance(Scene& scene, Real dt, bool last) {
  // Rigid tools follow their prescribed motion whatever the modules: to t + dt before the
  // step, so that contact within the step sees them where they are at its end.
  for (auto& tool : scene.tools) tool->move(dt);
  // The exchanges' hooks and the modules' advances, each timed in its own section.
  auto exchangesDo = [&](auto&& hook) {
    for (std::size_t i = 0; i < exchanges_.size(); ++i) {
      const SectionTimer::Scope timed(timer_, exchangeSlots_[i]);
      hook(*exchanges_[i]);
    }
  };
  auto windowedAdvance = [&](Real t0, Real length) {
    for (std::size_t i = 0; i < windowed_.size(); ++i) {
      const SectionTimer::Scope timed(timer_, windowedSlots_[i]);
      windowed_[i]->advance(scene, t0, length);
    }
  };
  if (stepped_.empty()) {
    exchangesDo([&](Exchange& e) { e.beforeWindow(scene, scene.time, dt); });
    windowedAdvance(scene.time, dt);
    exchangesDo([&](Exchange& e) { e.afterWindow(scene, dt); });
    ++windows_;
    return;
  }
  if (stepInWindow_ == 0) {
    windowStart_ = scene.time;
    windowLength_ = 0.0;
    if (automaticWindow_ && !windowed_.empty()) {
      const SectionTimer::Scope timed(timer_, stableStepSlot_);
      Real limit = std::numeric_limits<Real>::infinity();
      for (const auto* m : windowed_) limit = std::min(limit, m->stableStep(scene));
      stepsPerWindow_ = std::isfinite(limit)
                            ? std::clamp(static_cast<long>(limit / dt), 1L, 1000L)
                            : 1000L;
    }
  }
  for (std::size_t i = 0; i < stepped_.size(); ++i) {
    const SectionTimer::Scope timed(timer_, steppedSlots_[i]);
    stepped_[i]->advance(scene, scene.time, dt);
  }
  exchangesDo([&](Exchange& e) { e.afterStep(scene, dt); });
  ++stepInWindow_;
  windowLength_ += dt;
  if (windowed_.empty()) {
    stepInWindow_ = 0;
    return;
  }
  if (stepInWindow_ >= stepsPerWindow_ || last) {
    exchangesDo([&](Exchange& e) { e.beforeWindow(scene, windowStart_, windowLength_); });
    windowedAdvance(windowStart_, windowLength_);
    exchangesDo([&](Exchange& e) { e.afterWindow(scene, windowLength_); });
    stepInWindow_ = 0;
    ++windows_;
  }
}

void CouplingManager::checkState(const Scene& scene) const {
  const SectionTimer::Scope timed(timer_, checkSlot_);
  for (const auto* m : stepped_) m->checkState(scene);
  for (const auto* m : windowed_) m->checkState(scene);
}

std::vector<std::string> CouplingManager::exchangeNames() const {
  std::vector<std::string> n;
  for (const auto& e : exchanges_) n.push_back(e->name());
  return n;
}

void CouplingManager::printPlan(std::ostream& os) const {
  os << "modules:";
  for (const auto* m : stepped_) os << " " << m->name() << " (every step)";
  for (const auto* m : windowed_) os << " " << m->name() << " (per coupling window)";
  if (stepped_.empty() && windowed_.empty()) os << " none";
  os << "\n";
  for (const auto* m : stepped_) m->printPlan(os);
  for (const auto* m : windowed_) m->printPlan(os);
  os << "exchanges:";
  if (exchanges_.empty()) os << " none";
  for (const auto& e : exchanges_) {
    os << "\n  " << e->name() << ": reads";
    for (const auto& f : e->reads()) os << " " << f;
    os << "; writes";
    for (const auto& f : e->writes()) os << " " << f;
  }
  for (const auto& l : leftOut_) os << "\n  left out: " << l;
  os << "\n";
  if (!windowed_.empty() && !stepped_.empty())
    os << "coupling window: "
       << (automaticWindow_ ? std::string("automatic")
                            : std::to_string(stepsPerWindow_) + " step(s)")
       << "\n";
}

void CouplingManager::recordHistory(const Scene& scene, HistoryRow& row) const {
  for (const auto& e : exchanges_) e->recordHistory(scene, row);
}

void CouplingManager::saveState(ModuleArrays& state) const {
  StateWriter w(state);
  w.put("steps_per_window", stepsPerWindow_);  // changes in automatic mode
  w.put("step_in_window", stepInWindow_);
  w.put("window_start", windowStart_);
  w.put("window_length", windowLength_);
  w.put("windows", windows_);
  w.put("exchanges", static_cast<long>(exchanges_.size()));
  for (std::size_t i = 0; i < exchanges_.size(); ++i) {
    ModuleArrays own;
    exchanges_[i]->saveState(own);
    for (auto& [name, values] : own)
      state["exchange_" + std::to_string(i) + "." + name] = std::move(values);
  }
}

void CouplingManager::restoreState(const ModuleArrays& state) {
  const StateReader r(state, "the coupling manager");
  if (r.integer("exchanges") != static_cast<long>(exchanges_.size()))
    throw InputError("checkpoint: it was written with " + std::to_string(r.integer("exchanges")) +
                     " coupling exchanges, the case has " + std::to_string(exchanges_.size()) +
                     " (was the case changed?)");
  stepsPerWindow_ = r.integer("steps_per_window");
  stepInWindow_ = r.integer("step_in_window");
  windowStart_ = r.real("window_start");
  windowLength_ = r.real("window_length");
  windows_ = r.integer("windows");
  for (std::size_t i = 0; i < exchanges_.size(); ++i)
    exchanges_[i]->restoreState(withPrefix(state, "exchange_" + std::to_string(i) + "."));
}

void CouplingManager::writeSummary(nlohmann::json& summary) const {
  summary["coupling"]["windows"] = windows_;
  summary["coupling"]["exchanges"] = exchangeNames();
  summary["coupling"]["left_out"] = leftOut_;
  for (const auto& e : exchanges_) e->writeSummary(summary);
}

}  // namespace tlsph
