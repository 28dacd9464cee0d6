// The SUNDIALS ARKODE integrators of the temperature ODE. This is the only file of tlsph that
// includes SUNDIALS headers, so the API churn of SUNDIALS 7 (ARKStep*/ERKStep* -> ARKode*,
// SUNContext_Create(SUN_COMM_NULL, ...), sunrealtype) stays here. Written against 6.4.
//
//  arkode-erk   ERKStep, adaptive, Butcher table by name.
//  arkode-dirk  ARKStep fully implicit: matrix-free Newton-Krylov, analytic J*v, PCG (default)
//               or SPGMR, preconditioned (see below).
//  arkode-imex  ARKStep with conduction and the linear surface exchange implicit, the sources
//               (heat_source, prescribed flux) explicit.
//
// PCG needs a symmetric positive definite Newton matrix. The ODE is C dT/dt = -A T + b with A
// symmetric, so J = -C^-1 A and I - gamma J are symmetric only in the C-weighted inner product.
// The implicit integrators therefore integrate the scaled state u = S T with S = diag(sqrt(C)):
// du/dt = S g(S^-1 u), whose Jacobian S J S^-1 = -C^-1/2 A C^-1/2 is symmetric, so
// I - gamma S J S^-1 is SPD for every gamma > 0. The Jacobi preconditioner is unchanged by the
// similarity (same diagonal). The absolute tolerance is scaled by S too, so the error test is
// exactly the one on T. With temperature-dependent c, S is refreshed (with a restart) when C
// has drifted by more than 1 %.
//
// Preconditioners. The conduction operator A couples two rings of neighbours and is not
// assembled. `jacobi` (the default) uses its exact diagonal. The factorised ones factorise
// P = I + gamma S^-1 M S^-1 by Eigen's SimplicialLLT with AMD ordering (or its
// IncompleteCholesky: `*-incomplete-cholesky`, bounded fill), in single precision, for one of
// two matrices M on the one-ring pattern:
//  - `pairwise-*`: A1, the pairwise approximation (ConductionOperator::pairConductance), an
//    M-matrix, cheap to assemble (one pass over the pairs); the Newton matrices' generalised
//    eigenvalues against A's span [0.67, 2.3] on the copper slab;
//  - `truncated-*`: A2, A's own Galerkin entries truncated to one ring plus the
//    stabilisation's pair term, the second ring lumped on the diagonal
//    (ThermalRhs::truncatedOperator): [0.79, 1.25] on the slab, for an assembly of O(deg^2)
//    per particle (7 ms, about 25 right-hand sides, on the slab) at every fresh set-up (a new
//    window's operator, and ARKODE's own Jacobian updates).
//    Not definite by construction: if its factorisation fails, the run falls back to A1
//    (fallBack).
// A factorisation is made for every gamma ARKODE sets up with (it does when gamma has moved
// by more than 20 %), except while gamma times every diagonal
// entry of S^-1 M S^-1 is below 1 (P's diagonal then serves: the start of a window, where
// ARKODE's steps are small). Measured (one core, integration_time_s in summary.json):
//  - copper slab, 1296 particles, one window of 1000 explicit limits, order 3, rtol 1e-2:
//    Krylov iterations 479 (jacobi) / 150 (pairwise) / 111 (truncated), integration time
//    0.165 / 0.096 / 0.085 s against 0.679 s for arkode-erk (medians of 7-9, alternating:
//    bench/README.md, twenty-fifth pass); at rtol 1e-4 0.304 / 0.218 / 0.184 s;
//  - the same slab at half the spacing (10304 particles, 3660 limits; session 4, double
//    precision, pairwise): 889 -> 168 iterations but 7.4 -> 7.7 s, the factorisation
//    dominating (incomplete: 517 iterations, 6.4 s);
//  - hot forging coupled (1280 particles, 688 steps over many short windows, rtol 1e-6;
//    session 4, pairwise): 17873 -> 10302 iterations but 9.4 -> 33.3 s (incomplete: 11.6 s),
//    one factorisation per gamma change and per window outweighing the iterations saved.
// Hence jacobi stays the default and the factorisations are for long stiff windows on
// moderate bodies.
#include <arkode/arkode_arkstep.h>
#include <arkode/arkode_butcher_dirk.h>
#include <arkode/arkode_butcher_erk.h>
#include <arkode/arkode_erkstep.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_pcg.h>
#include <sunlinsol/sunlinsol_spgmr.h>

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <sstream>
#include <utility>
#include <vector>

#include "framework/errors.hpp"
#include "physics/thermal/rhs_memo.hpp"
#include "physics/thermal/thermal_integrator.hpp"

namespace tlsph {
namespace {

void addToleranceKeys(Schema& s) {
  s.real("rtol", "1", "relative tolerance of the local error test").defaultValue(1e-6)
      .positive()
      .atMost(1.0);
  s.real("atol", "K", "absolute tolerance of the local error test").defaultValue(1e-8)
      .positive();
  s.integer("max_steps", "maximum internal steps per window").defaultValue(500000).atLeast(1);
  s.boolean("reset_every_window",
            "start every window from a fresh integrator whose first step is the step the "
            "previous window would have taken next: the run then depends only on the state at "
            "window boundaries, so a restart from a checkpoint is bit-exact (otherwise the "
            "step-size controller's error history, which ARKODE does not expose, is lost at a "
            "restart and the restarted run differs at the level of the tolerances)")
      .defaultValue("false");
}

// Owns the SUNContext and one serial N_Vector; frees them in the right order.
class SundialsState {
 public:
  SundialsState() = default;
  SundialsState(const SundialsState&) = delete;
  SundialsState& operator=(const SundialsState&) = delete;
  ~SundialsState() { release(); }
  void create(std::size_t n) {
    release();
    if (SUNContext_Create(nullptr, &ctx) != 0) throw SetupError("SUNContext_Create failed");
    y = N_VNew_Serial(static_cast<sunindextype>(n), ctx);
    atol = N_VNew_Serial(static_cast<sunindextype>(n), ctx);
  }
  void release() {
    if (ls) SUNLinSolFree(ls);
    if (y) N_VDestroy(y);
    if (atol) N_VDestroy(atol);
    if (ctx) SUNContext_Free(&ctx);
    ls = nullptr;
    y = atol = nullptr;
    ctx = nullptr;
  }
  SUNContext ctx = nullptr;
  N_Vector y = nullptr, atol = nullptr;
  SUNLinearSolver ls = nullptr;
};

// Routes ARKODE's own error text into the exception instead of stderr.
void captureError(int, const char* module, const char* function, char* msg, void* data) {
  *static_cast<std::string*>(data) = std::string(module) + "::" + function + ": " + msg;
}

// Common part: restart detection, stop time, error reporting.
class ArkodeIntegratorBase : public ThermalIntegrator {
 protected:
  explicit ArkodeIntegratorBase(const Input& in)
      : rtol_(in.real("rtol")),
        atol_(in.real("atol")),
        maxSteps_(in.integer("max_steps")),
        resetEveryWindow_(in.boolean("reset_every_window")) {}

  // Restart state: the restart detection (time and state at the end of the last window), the
  // step ARKODE would take next, the statistics. Without reset_every_window the controller's
  // error history is not saved (not reachable through the ARKODE 6.4 API): a restarted run
  // starts a fresh integrator with the saved next step, which is close but not bit-exact.
  void saveState(ModuleArrays& state) const override {
    StateWriter w(state);
    w.put("started", started_);
    w.put("last_time", lastTime_);
    w.put("last_state", lastT_);
    w.put("next_step", nextStep_);
    stats_.save(w);
  }
  void restoreState(const ModuleArrays& state) override {
    const StateReader r(state, "integrator '" + name() + "'");
    started_ = r.boolean("started");
    lastTime_ = r.real("last_time");
    r.getResized("last_state", lastT_);
    nextStep_ = r.real("next_step");
    stats_.restore(r);
    restored_ = true;
  }
  Real acceptedError(Real Tscale) const override { return 10.0 * (rtol_ * Tscale + atol_); }
  // Whether this window starts from a fresh integrator (see reset_every_window), and with which
  // first step (0: ARKODE's own estimate).
  bool freshWindow() const { return resetEveryWindow_ || restored_; }

  // Whether the integrator must restart at (t, T): first call, or the state/time was changed
  // outside since the last window ended.
  bool mustRestart(Real t, const std::vector<Real>& T) const {
    return !started_ || t != lastTime_ || T.size() != lastT_.size() ||
           std::memcmp(T.data(), lastT_.data(), T.size() * sizeof(Real)) != 0;
  }
  void remember(Real t, const std::vector<Real>& T) {
    started_ = true;
    lastTime_ = t;
    lastT_ = T;
  }
  // Throws the failure of an Evolve call with what this integrator knows: the window, the time
  // ARKODE reached and, at the state T (K) it reached there, the particle whose temperature
  // changes fastest (or the first one that is not finite), by one right-hand side on this
  // error path. ARKODE's own local error estimates do not serve: after ARK_TOO_MUCH_WORK they
  // hold the reciprocal error weights (measured), not the last step's error. The thermal
  // module adds the run's step (ThermalModule::advance).
  [[noreturn]] void fail(const char* what, int flag, Real t, Real dt, Real reached,
                         const std::vector<Real>& T, ThermalRhs& rhs) const {
    std::ostringstream os;
    char* flagName = ARKStepGetReturnFlagName(flag);
    os << name() << ": " << what << " failed with " << (flagName ? flagName : "?") << " ("
       << flag << ") in the window [" << t << ", " << t + dt << "] s, at t = " << reached
       << " s";
    if (flagName) free(flagName);
    if (!message_.empty()) {
      std::string m = message_;
      while (!m.empty() && (m.back() == '.' || m.back() == ' ')) m.pop_back();
      os << " (" << m << ")";
    }
    const auto bad = std::find_if(T.begin(), T.end(), [](Real v) { return !std::isfinite(v); });
    if (bad != T.end()) {
      os << "; " << rhs.describe(static_cast<std::size_t>(bad - T.begin())) << " = " << *bad
         << " K there";
    } else if (!T.empty()) {
      std::vector<Real> rate(T.size());
      rhs.rhs(reached, T.data(), rate.data());
      std::size_t fastest = 0;
      for (std::size_t i = 1; i < T.size(); ++i)
        if (!(std::abs(rate[i]) <= std::abs(rate[fastest]))) fastest = i;  // NaN wins
      os << "; the fastest-changing temperature there is " << rhs.describe(fastest) << " = "
         << T[fastest] << " K, dT/dt = " << rate[fastest] << " K/s";
      if (flag == ARK_TOO_MUCH_WORK) {
        // Why so many steps: an explicit method held to the stability limit, or a stiff
        // (implicit) one forced small by the error test.
        const Real limit = rhs.explicitStableStep(T.data());
        os << ". The " << maxSteps_ << " steps (max_steps) averaged " << (reached - t) / maxSteps_
           << " s; the explicit stability limit is " << limit << " s, so the window spans "
           << dt / limit << " limits";
      }
    }
    os << ". Loosen rtol/atol, raise max_steps"
       << (unconditionallyStable() ? "" : ", use an implicit integrator (arkode-dirk)")
       << ", or check the boundary conditions and material data for unphysical values.";
    throw InstabilityError(os.str());
  }

  // Evolves y (ARKODE's state, n entries) to the stop time t1 one internal step at a time (the
  // steps ARK_NORMAL takes: its loop makes the same calls; in ARK_ONE_STEP mode ARKODE counts
  // max_steps per call, so they are counted here) and adds each step's integral of y to
  // integral_ (temperatureIntegral, in ARKODE's variables): h sum_i b_i z_i over the step's
  // stages z_i (recordStage), the integral the Runge-Kutta update y_n+1 = y_n + h sum_i b_i
  // f(z_i) implies for a right-hand side linear in y. The boundary conditions' heats are
  // then the ones the step put into the temperatures: the heat balance closes to round-off
  // (measured on the copper slab at rtol 1e-2, where the trapezoid of the step's ends missed
  // it by 3.5 %). `table` gives the b and c; `firstReported` is the first stage ARKODE passes
  // to the hook (ERKStep: 1, its stage 0 being y_n; ARKStep: 0). A step whose stages were not
  // all recorded takes the trapezoid and is counted (stats quadratureFallbacks, asserted zero
  // in ThermalConservation.EveryConditionsHeatClosesTheBalance). Returns Evolve's last flag,
  // tret the time reached.
  using EvolveFn = int (*)(void*, Real, N_Vector, Real*, int);
  int evolveIntegrating(EvolveFn evolve, int (*lastStep)(void*, Real*),
                        ARKodeButcherTable (*table)(void*), int firstReported, void* mem,
                        Real t0, Real t1, N_Vector y, std::size_t n, Real& tret) {
    const Real* v = N_VGetArrayPointer(y);
    integral_.assign(n, 0.0);
    stepStart_.assign(v, v + n);
    stageCount_ = 0;
    ringSize_ = 0;  // the first recordStage sizes the ring from the method's stages
    ringTable_ = table;
    ringMem_ = mem;
    message_.clear();  // ARKODE's text, if any, is this window's
    tret = t0;
    Real ta = t0;
    for (long steps = 0;; ++steps) {
      if (steps == maxSteps_) {
        message_ = std::to_string(maxSteps_) + " internal steps (max_steps) did not reach the "
                   "window's end";
        return ARK_TOO_MUCH_WORK;
      }
      const int flag = evolve(mem, t1, y, &tret, ARK_ONE_STEP);
      if (flag < 0) return flag;
      Real h = 0.0;
      lastStep(mem, &h);
      if (!addStages(table(mem), firstReported, ta, h)) {
        ++stats_.quadratureFallbacks;
        const Real span = tret - ta;
        for (std::size_t i = 0; i < n; ++i) integral_[i] += 0.5 * span * (stepStart_[i] + v[i]);
      }
      stepStart_.assign(v, v + n);
      ta = tret;
      if (flag == ARK_TSTOP_RETURN || tret >= t1) return flag;
    }
  }
  // ARKODE's stage postprocessing hook (ARKStepSetPostprocessStageFn): keeps the last stages
  // in a ring of the method's stage count, so that after an accepted step its own are the last
  // ones (a rejected or aborted attempt's come before them). The ring is sized at the window's
  // first stage, when ARKStep has chosen its tables: the same size every window, so it
  // allocates in the first only. Self: the integrator class given as user data.
  template <class Self>
  static int recordStage(Real t, N_Vector z, void* data) {
    auto* self = static_cast<Self*>(data);
    const auto n = static_cast<std::size_t>(N_VGetLength_Serial(z));
    if (self->ringSize_ == 0) {
      const ARKodeButcherTable B = self->ringTable_(self->ringMem_);
      self->ringSize_ = B ? std::min(B->stages, kMaxStages) : kMaxStages;
      for (int k = 0; k < self->ringSize_; ++k) self->stageState_[k].resize(n);
    }
    const std::size_t slot = static_cast<std::size_t>(self->stageCount_ % self->ringSize_);
    const Real* v = N_VGetArrayPointer(z);
    self->stageTime_[slot] = t;
    std::copy(v, v + n, self->stageState_[slot].begin());
    ++self->stageCount_;
    return 0;
  }
  // integral_ += h sum_i b_i z_i for the step from ta of length h: its stages first..s-1 are
  // the last records (matched by their times ta + c_i h, to the round-off of those sums), and
  // below `first` the stage is the step's start (c_0 = 0). False when the records are not
  // that step's.
  bool addStages(ARKodeButcherTable B, int first, Real ta, Real h) {
    if (!B || B->stages > kMaxStages || first > 1 || (first == 1 && B->c[0] != 0.0))
      return false;
    const int s = B->stages;
    const long count = s - first;
    if (stageCount_ < count || count > ringSize_) return false;
    const Real slack = 1e-9 * std::abs(h) + 8.0 * std::numeric_limits<Real>::epsilon() *
                                                 (std::abs(ta) + std::abs(h));
    auto record = [&](int i) {
      return static_cast<std::size_t>((stageCount_ - count + (i - first)) % ringSize_);
    };
    for (int i = first; i < s; ++i)
      if (!(std::abs(stageTime_[record(i)] - (ta + B->c[i] * h)) <= slack)) return false;
    const std::size_t n = integral_.size();
    for (int i = 0; i < s; ++i) {
      const Real w = h * B->b[i];
      const Real* z = i < first ? stepStart_.data() : stageState_[record(i)].data();
      for (std::size_t k = 0; k < n; ++k) integral_[k] += w * z[k];
    }
    return true;
  }
  static constexpr int kMaxStages = 16;  // ARKODE 6.4's largest table has 13

  Real rtol_, atol_;
  long maxSteps_;
  bool resetEveryWindow_;
  bool restored_ = false;   // restored from a checkpoint, no window advanced since
  Real nextStep_ = 0.0;     // the step ARKODE proposed at the end of the last window (s)
  std::string message_;
  IntegratorStats stats_;
  bool started_ = false;
  Real lastTime_ = 0.0;
  std::vector<Real> lastT_;
  std::vector<Real> stepStart_;  // evolveIntegrating's state at the step's start
  // recordStage's ring: the times and states of the last ringSize_ stages, how many were
  // recorded this window, and where the method's table is found.
  std::array<Real, kMaxStages> stageTime_{};
  std::array<std::vector<Real>, kMaxStages> stageState_;
  long stageCount_ = 0;
  int ringSize_ = 0;
  ARKodeButcherTable (*ringTable_)(void*) = nullptr;
  void* ringMem_ = nullptr;
};

// ---- arkode-erk ------------------------------------------------------------------------------

// The ERK tables of ARKODE 6.4 that have an embedded error estimate, by name, for the schema's
// list of choices: an unknown name is then an input error listing them, before ARKODE (which
// prints its own line to stderr for an unknown name) is asked, and so is a table without an
// embedding (KNOTH_WOLKE_3_3), which the adaptive ERKStep refuses only at its first step.
// Also left out: the tables whose last stage sits at c = 1 without being the step's solution
// (last row of A not b: HEUN_EULER, the five ARK* pairs' ERK halves, SAYFY_ABURUB, VERNER
// and FEHLBERG_13_7_8). ERKStep 6.4
// takes them for first-same-as-last and starts each step from f at that stage instead of at
// y_n (SUNDIALS issue #311, fixed in 6.7.0): a different method, whose first stage is not
// f(y_n). Found here by the heat
// balance, which such a table missed by 3e-5 (HEUN_EULER) to 7e-4 (ARK324L2SA) of its terms
// against round-off for the others (ThermalConservation.EveryConditionsHeatClosesTheBalance).
// Each entry must be an enumerator of ARKODE_ERKTableID (else this does not compile) and the
// static_assert below fails when a SUNDIALS update adds tables.
#define TLSPH_ARKODE_ERK_TABLES(X)                                                            \
  X(ARKODE_HEUN_EULER_2_1_2) X(ARKODE_BOGACKI_SHAMPINE_4_2_3) X(ARKODE_ARK324L2SA_ERK_4_2_3)   \
  X(ARKODE_ZONNEVELD_5_3_4) X(ARKODE_ARK436L2SA_ERK_6_3_4) X(ARKODE_SAYFY_ABURUB_6_3_4)       \
  X(ARKODE_CASH_KARP_6_4_5) X(ARKODE_FEHLBERG_6_4_5) X(ARKODE_DORMAND_PRINCE_7_4_5)           \
  X(ARKODE_ARK548L2SA_ERK_8_4_5) X(ARKODE_VERNER_8_5_6) X(ARKODE_FEHLBERG_13_7_8)             \
  X(ARKODE_KNOTH_WOLKE_3_3) X(ARKODE_ARK437L2SA_ERK_7_3_4) X(ARKODE_ARK548L2SAb_ERK_8_4_5)

// ERKStep 6.4 takes a table for first-same-as-last when its last c is 1, whatever its last row
// of A: true for the tables where that row is not b.
bool mistakenForFirstSameAsLast(ARKodeButcherTable b) {
  const int s = b->stages;
  if (!(std::abs(b->c[s - 1] - 1.0) < 1e-10)) return false;
  for (int j = 0; j < s; ++j)
    if (std::abs(b->A[s - 1][j] - b->b[j]) > 1e-12) return true;
  return false;
}

std::vector<std::string> erkTableNames() {
#define TLSPH_ERK_ENTRY(id) {id, #id},
  const std::pair<ARKODE_ERKTableID, const char*> tables[] = {
      TLSPH_ARKODE_ERK_TABLES(TLSPH_ERK_ENTRY)};
#undef TLSPH_ERK_ENTRY
  std::vector<std::string> names;
  for (const auto& [id, name] : tables) {
    ARKodeButcherTable b = ARKodeButcherTable_LoadERK(id);
    if (b && b->d && !mistakenForFirstSameAsLast(b)) names.push_back(name);
    ARKodeButcherTable_Free(b);
  }
  return names;
}
#define TLSPH_ERK_COUNT(id) +1
static_assert(0 TLSPH_ARKODE_ERK_TABLES(TLSPH_ERK_COUNT) ==
                  ARKODE_MAX_ERK_NUM - ARKODE_MIN_ERK_NUM + 1,
              "ARKODE has ERK tables this list does not name: add them");
#undef TLSPH_ERK_COUNT

class ArkodeErkIntegrator : public ArkodeIntegratorBase {
 public:
  static Schema schema() {
    Schema s("arkode-erk",
             "SUNDIALS ARKODE ERKStep: adaptive explicit Runge-Kutta with an embedded error "
             "estimate. Its step is bounded by stability (~ the explicit limit) on stiff "
             "conduction problems: use it for non-stiff or source-dominated cases.");
    addToleranceKeys(s);
    s.string("table", "ARKODE explicit Butcher table with an embedding (named "
                      "ARKODE_<name>_<stages>_<embedding order>_<order>); the tables that "
                      "ARKODE 6.4 steps wrongly (last stage at c = 1 but not the solution, "
                      "SUNDIALS issue #311: HEUN_EULER, the ARK* tables, SAYFY_ABURUB, VERNER, "
                      "FEHLBERG_13_7_8) are not offered")
        .defaultValue("ARKODE_BOGACKI_SHAMPINE_4_2_3")
        .oneOf(erkTableNames());
    return s;
  }
  explicit ArkodeErkIntegrator(const Input& in)
      : ArkodeIntegratorBase(in), table_(in.string("table")) {}
  ~ArkodeErkIntegrator() override {
    if (mem_) ERKStepFree(&mem_);
  }
  std::string name() const override { return "arkode-erk"; }

  void advance(ThermalRhs& rhs, Real t, Real dt, std::vector<Real>& T) override {
    rhs_ = &rhs;
    if (freshWindow()) {
      create(rhs, t, T);
      if (nextStep_ > 0.0) ERKStepSetInitStep(mem_, nextStep_);
      restored_ = false;
    } else if (!mem_ || T.size() != lastT_.size()) create(rhs, t, T);
    else if (stale_ || mustRestart(t, T)) {
      // A new window's g (its sources and operator) or a state changed outside: restart. ERK
      // takes its first stage f(t_n, y_n) from the end of the last step (FSAL or not), which
      // for a new window is the old window's g: the step would then put in the old sources'
      // heat (measured on the block between bars: 0.036 J of 181 J lost). ERKStepReset keeps
      // the step size; ERKStepSetInitStep also starts the step controller's error history
      // afresh at that step, as a fresh window does (reset_every_window, a checkpoint restart).
      std::copy(T.begin(), T.end(), N_VGetArrayPointer(sun_.y));
      ERKStepReset(mem_, t, sun_.y);
      if (nextStep_ > 0.0) ERKStepSetInitStep(mem_, nextStep_);
      ++stats_.resets;
    }
    stale_ = false;
    long st0, nf0, ef0;
    ERKStepGetNumSteps(mem_, &st0);
    ERKStepGetNumRhsEvals(mem_, &nf0);
    ERKStepGetNumErrTestFails(mem_, &ef0);
    // ARKODE 6.4 clears the stop time once it has been reached: set it for every window.
    ERKStepSetStopTime(mem_, t + dt);
    Real tret = t;
    const int flag = evolveIntegrating(&ERKStepEvolve, &ERKStepGetLastStep, &table, 1, mem_,
                                       t, t + dt, sun_.y, T.size(), tret);
    if (flag < 0)
      fail("ERKStepEvolve", flag, t, dt, tret,
           std::vector<Real>(N_VGetArrayPointer(sun_.y), N_VGetArrayPointer(sun_.y) + T.size()),
           rhs);
    const Real* y = N_VGetArrayPointer(sun_.y);
    std::copy(y, y + T.size(), T.begin());
    long st1, nf1, ef1;
    ERKStepGetNumSteps(mem_, &st1);
    ERKStepGetNumRhsEvals(mem_, &nf1);
    ERKStepGetNumErrTestFails(mem_, &ef1);
    stats_.steps += st1 - st0;
    stats_.rhsEvaluations += nf1 - nf0;
    stats_.failedSteps += ef1 - ef0;
    ERKStepGetCurrentStep(mem_, &nextStep_);
    remember(t + dt, T);
  }
  // Every window after the first (ThermalModule::advance): its sources are new at least.
  void problemChanged() override { stale_ = true; }
  IntegratorStats stats() const override { return stats_; }
  nlohmann::json summary() const override {
    nlohmann::json j = ThermalIntegrator::summary();
    j["table"] = table_;
    j["reset_every_window"] = resetEveryWindow_;
    j["rtol"] = rtol_;
    j["atol"] = atol_;
    return j;
  }

 private:
  static int f(Real t, N_Vector y, N_Vector ydot, void* data) {
    auto* self = static_cast<ArkodeErkIntegrator*>(data);
    self->rhs_->rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
    return 0;
  }
  void create(ThermalRhs& rhs, Real t, const std::vector<Real>& T) {
    if (mem_) ERKStepFree(&mem_);
    sun_.create(T.size());
    std::copy(T.begin(), T.end(), N_VGetArrayPointer(sun_.y));
    mem_ = ERKStepCreate(&ArkodeErkIntegrator::f, t, sun_.y, sun_.ctx);
    if (!mem_) throw SetupError("ERKStepCreate failed");
    ERKStepSetUserData(mem_, this);
    ERKStepSetErrHandlerFn(mem_, &captureError, &message_);
    ERKStepSStolerances(mem_, rtol_, atol_);
    ERKStepSetMaxNumSteps(mem_, maxSteps_);
    if (ERKStepSetTableName(mem_, table_.c_str()) != ARK_SUCCESS)
      throw SetupError("arkode-erk: ERKStepSetTableName(" + table_ + ") failed");
    ERKStepSetPostprocessStageFn(mem_, &recordStage<ArkodeErkIntegrator>);
  }
  static ARKodeButcherTable table(void* mem) {
    ARKodeButcherTable B = nullptr;
    ERKStepGetCurrentButcherTable(mem, &B);
    return B;
  }

  std::string table_;
  void* mem_ = nullptr;
  ThermalRhs* rhs_ = nullptr;
  SundialsState sun_;
  bool stale_ = false;  // problemChanged() since the last window
};

// ---- arkode-dirk and arkode-imex -------------------------------------------------------------

class ArkStepIntegrator : public ArkodeIntegratorBase {
 public:
  static void addKeys(Schema& s) {
    addToleranceKeys(s);
    s.integer("order", "order of the Runge-Kutta method (ARKODE default tables)")
        .defaultValue(4).atLeast(2).atMost(5);
    s.string("linear_solver", "Krylov solver of the Newton systems: pcg (the symmetric "
                              "scaled system, see the file comment) or spgmr (the fallback)")
        .defaultValue("pcg").oneOf({"pcg", "spgmr"});
    s.integer("krylov_max_iterations", "maximum Krylov iterations per linear solve")
        .defaultValue(200).atLeast(1);
    s.string("preconditioner",
             "preconditioner of the Newton systems: jacobi (the exact diagonal of J: cheap "
             "to set up, the choice when the windows are short or the operator changes "
             "every window, as in coupled runs), pairwise-cholesky (a sparse Cholesky "
             "factorisation of the pairwise approximation of the conduction operator, "
             "refactorised whenever ARKODE updates gamma: fewer Krylov iterations, the "
             "choice for long windows of many explicit limits on bodies of a few thousand "
             "particles: at 10^4 the factorisation already costs what it saves, its fill "
             "growing faster than the particle count), "
             "pairwise-incomplete-cholesky (an incomplete factorisation of the same matrix: "
             "bounded memory), truncated-cholesky and truncated-incomplete-cholesky (the "
             "same on the same pattern, with the conduction operator's own entries truncated "
             "to one ring of neighbours: closer to it, fewer Krylov iterations for an "
             "assembly of about 25 right-hand sides at every fresh set-up, the choice "
             "for the longest stiff windows) or none. See the file comment for measurements")
        .defaultValue("jacobi")
        .oneOf({"jacobi", "pairwise-cholesky", "pairwise-incomplete-cholesky",
                "truncated-cholesky", "truncated-incomplete-cholesky", "none"});
  }
  ArkStepIntegrator(const Input& in, bool imex)
      : ArkodeIntegratorBase(in),
        imex_(imex),
        order_(static_cast<int>(in.integer("order"))),
        usePcg_(in.string("linear_solver") == "pcg"),
        maxl_(static_cast<int>(in.integer("krylov_max_iterations"))),
        preconditionerName_(in.string("preconditioner")),
        preconditioner_(preconditionerName_ == "jacobi" ? Prec::Jacobi
                        : preconditionerName_ == "none" ? Prec::None
                        : preconditionerName_.find("incomplete") != std::string::npos
                            ? Prec::IncompleteCholesky
                            : Prec::Cholesky),
        truncated_(preconditionerName_.rfind("truncated-", 0) == 0) {}
  ~ArkStepIntegrator() override {
    if (mem_) ARKStepFree(&mem_);
  }

  void advance(ThermalRhs& rhs, Real t, Real dt, std::vector<Real>& T) override {
    rhs_ = &rhs;
    const std::size_t n = T.size();
    if (freshWindow()) {
      create(rhs, t, T);
      if (nextStep_ > 0.0) ARKStepSetInitStep(mem_, nextStep_);
      restored_ = false;
    } else if (!mem_ || n != lastT_.size()) {
      create(rhs, t, T);
    } else {
      bool restart = mustRestart(t, T);
      if (!rhs.linear()) {  // temperature-dependent capacity: keep S^2 close to C
        rhs.capacity(T.data(), work_.data());
        for (std::size_t i = 0; i < n && !restart; ++i)
          restart = std::abs(work_[i] - scale_[i] * scale_[i]) > 0.01 * scale_[i] * scale_[i];
      }
      if (restart) {
        setScaling(rhs, T);
        toScaled(T, N_VGetArrayPointer(sun_.y));
        ARKStepReset(mem_, t, sun_.y);
        ++stats_.resets;
      }
    }
    if (stale_) refreshPreconditioner(rhs, t, T);
    // The window's g is new (its sources at least): nothing evaluated before it holds.
    memo_.clear();
    long st0, nfe0, nfi0, li0, ni0, ef0, cf0;
    counters(st0, nfe0, nfi0, li0, ni0, ef0, cf0);
    // ARKODE 6.4 clears the stop time once it has been reached: set it for every window.
    ARKStepSetStopTime(mem_, t + dt);
    Real tret = t;
    const int flag = evolveIntegrating(&ARKStepEvolve, &ARKStepGetLastStep, &implicitTable, 0,
                                       mem_, t, t + dt, sun_.y, n, tret);
    if (flag < 0) {
      std::vector<Real> reached(n);
      fromScaled(N_VGetArrayPointer(sun_.y), reached);
      fail("ARKStepEvolve", flag, t, dt, tret, reached, rhs);
    }
    fromScaled(N_VGetArrayPointer(sun_.y), T);
    for (std::size_t i = 0; i < n; ++i) integral_[i] /= scale_[i];
    long st1, nfe1, nfi1, li1, ni1, ef1, cf1;
    counters(st1, nfe1, nfi1, li1, ni1, ef1, cf1);
    stats_.steps += st1 - st0;
    stats_.rhsEvaluations += (nfe1 - nfe0) + (nfi1 - nfi0);
    stats_.linearIterations += li1 - li0;
    stats_.nonlinearIterations += ni1 - ni0;
    stats_.failedSteps += (ef1 - ef0) + (cf1 - cf0);
    ARKStepGetCurrentStep(mem_, &nextStep_);
    remember(t + dt, T);
  }
  void problemChanged() override { stale_ = true; }
  // The base's state and the preconditioner's fallback (a restarted run does not try the
  // truncated matrix again; files written before session 30 hold none: none had happened).
  void saveState(ModuleArrays& state) const override {
    ArkodeIntegratorBase::saveState(state);
    StateWriter(state).put("preconditioner_fell_back_at", fellBackAt_);
  }
  void restoreState(const ModuleArrays& state) override {
    ArkodeIntegratorBase::restoreState(state);
    const StateReader r(state, "integrator '" + name() + "'");
    if (r.has("preconditioner_fell_back_at"))
      restoreFallBack(r.real("preconditioner_fell_back_at"));
  }
  IntegratorStats stats() const override { return stats_; }
  nlohmann::json summary() const override {
    nlohmann::json j = ThermalIntegrator::summary();
    j["linear_solver"] = usePcg_ ? "pcg" : "spgmr";
    j["preconditioner"] = preconditionerName_;
    if (fellBackAt_ >= 0.0) j["preconditioner_fell_back_at_s"] = fellBackAt_;
    j["order"] = order_;
    j["reset_every_window"] = resetEveryWindow_;
    j["rtol"] = rtol_;
    j["atol"] = atol_;
    return j;
  }

 private:
  void counters(long& st, long& nfe, long& nfi, long& li, long& ni, long& ef, long& cf) const {
    ARKStepGetNumSteps(mem_, &st);
    ARKStepGetNumRhsEvals(mem_, &nfe, &nfi);
    ARKStepGetNumLinIters(mem_, &li);
    ARKStepGetNumNonlinSolvIters(mem_, &ni);
    ARKStepGetNumErrTestFails(mem_, &ef);
    ARKStepGetNumNonlinSolvConvFails(mem_, &cf);
  }
  void setScaling(ThermalRhs& rhs, const std::vector<Real>& T) {
    const std::size_t n = T.size();
    scale_.resize(n);
    rhs.capacity(T.data(), scale_.data());
    Real* atol = N_VGetArrayPointer(sun_.atol);
    for (std::size_t i = 0; i < n; ++i) {
      scale_[i] = std::sqrt(scale_[i]);
      atol[i] = atol_ * scale_[i];
    }
    if (mem_) ARKStepSVtolerances(mem_, rtol_, sun_.atol);
  }
  void toScaled(const std::vector<Real>& T, Real* u) const {
    for (std::size_t i = 0; i < T.size(); ++i) u[i] = scale_[i] * T[i];
  }
  void fromScaled(const Real* u, std::vector<Real>& T) const {
    for (std::size_t i = 0; i < T.size(); ++i) T[i] = u[i] / scale_[i];
  }
  // g evaluated on the scaled state: du/dt = S g(S^-1 u). The implicit part (the full g in
  // arkode-dirk) goes through the memo (rhs_memo.hpp) when g does not depend on t. IMEX's
  // explicit part is asked at the solved stages only, which never repeat (measured: no hit).
  template <void (ThermalRhs::*part)(Real, const Real*, Real*)>
  static int scaledRhs(Real t, N_Vector y, N_Vector ydot, void* data) {
    auto* self = static_cast<ArkStepIntegrator*>(data);
    const Real* u = N_VGetArrayPointer(y);
    Real* du = N_VGetArrayPointer(ydot);
    RhsMemo& memo = self->memo_;
    // (u == du would store g under its own bits; ARKODE does not do that, but then no memo.)
    const bool memoised =
        part != &ThermalRhs::rhsExplicit && self->rhs_->autonomous() && u != du;
    if (memoised && memo.lookup(u, du)) {
      ++self->stats_.rhsReused;
      return 0;
    }
    const std::size_t n = self->scale_.size();
    for (std::size_t i = 0; i < n; ++i) self->T_[i] = u[i] / self->scale_[i];
    (self->rhs_->*part)(t, self->T_.data(), du);
    for (std::size_t i = 0; i < n; ++i) du[i] *= self->scale_[i];
    if (memoised) memo.store(u, du);
    return 0;
  }
  static int jacTimes(N_Vector v, N_Vector Jv, Real t, N_Vector y, N_Vector, void* data,
                      N_Vector) {
    auto* self = static_cast<ArkStepIntegrator*>(data);
    const Real* u = N_VGetArrayPointer(y);
    const Real* vs = N_VGetArrayPointer(v);
    Real* out = N_VGetArrayPointer(Jv);
    const std::size_t n = self->scale_.size();
    for (std::size_t i = 0; i < n; ++i) {
      self->T_[i] = u[i] / self->scale_[i];
      self->work_[i] = vs[i] / self->scale_[i];
    }
    self->rhs_->jacobianTimes(t, self->T_.data(), self->work_.data(), out);
    for (std::size_t i = 0; i < n; ++i) out[i] *= self->scale_[i];
    return 0;
  }
  static int precSetup(Real t, N_Vector y, N_Vector, booleantype jok, booleantype* jcur,
                       Real gamma, void* data) {
    auto* self = static_cast<ArkStepIntegrator*>(data);
    const bool jacobi = self->preconditioner_ == Prec::Jacobi;
    const bool fresh = !jok || (jacobi ? self->diag_.empty() : self->A1_.rows() == 0);
    // The temperatures at y: a fresh set-up assembles there, and so does a fallback.
    const Real* u = N_VGetArrayPointer(y);
    const std::size_t n = self->scale_.size();
    for (std::size_t i = 0; i < n; ++i) self->T_[i] = u[i] / self->scale_[i];
    if (fresh) {
      if (jacobi) {
        self->diag_.resize(n);
        self->jacobiDiagonal(*self->rhs_, t, self->T_.data());
      } else {
        self->assemble(t, self->T_.data());
      }
    }
    *jcur = fresh ? SUNTRUE : SUNFALSE;
    if (jacobi) return 0;  // gamma enters in precSolve
    if (!fresh && gamma == self->factorGamma_) return 0;
    // > 0: recoverable, ARKODE retries
    return self->factoriseOrFallBack(t, self->T_.data(), gamma) ? 0 : 1;
  }
  static int precSolve(Real, N_Vector, N_Vector, N_Vector r, N_Vector z, Real gamma, Real,
                       int, void* data) {
    auto* self = static_cast<ArkStepIntegrator*>(data);
    const Real* rr = N_VGetArrayPointer(r);
    Real* zz = N_VGetArrayPointer(z);
    if (self->preconditioner_ == Prec::Jacobi) {
      for (std::size_t i = 0; i < self->diag_.size(); ++i)
        zz[i] = rr[i] / (1.0 - gamma * self->diag_[i]);  // diag <= 0: always > 0
      return 0;
    }
    // The factor's gamma is the one of the last precSetup: ARKODE calls it again when gamma
    // has moved by more than 20 %, so the preconditioner stays close.
    const auto n = static_cast<Eigen::Index>(self->scale_.size());
    const Eigen::Map<const Eigen::VectorXd> rv(rr, n);
    Eigen::Map<Eigen::VectorXd> zv(zz, n);
    self->applyFactor(rv, zv);
    return 0;
  }
  // z = P^-1 r with the current factorisation, in single precision (below). Eigen's solve()
  // of both factorisations, with the same steps, permutes its result in place, which
  // allocates a mask on every call (Eigen 3.4 permutation_matrix_product); here the
  // permutations go from one work vector to the other instead.
  void applyFactor(const Eigen::Map<const Eigen::VectorXd>& r, Eigen::Map<Eigen::VectorXd>& z) {
    if (diagonalOnly_) {
      z = r.cwiseQuotient(pDiagonal_);
      return;
    }
    Eigen::VectorXf &u = factorWork_[0], &w = factorWork_[1];
    u = r.cast<float>();
    if (preconditioner_ == Prec::Cholesky) {  // P A P^T = L L^T
      w = llt_.permutationP() * u;
      llt_.matrixL().solveInPlace(w);
      llt_.matrixU().solveInPlace(w);
      u = llt_.permutationPinv() * w;
      z = u.cast<Real>();
      return;
    }
    // S P A P^T S = L L^T (S the scaling of IncompleteCholesky)
    const bool permuted = ic_.permutationP().size() == r.size();
    if (permuted) w = ic_.permutationP() * u;
    else w = u;
    w.array() *= ic_.scalingS().array();
    ic_.matrixL().triangularView<Eigen::Lower>().solveInPlace(w);
    ic_.matrixL().adjoint().triangularView<Eigen::Upper>().solveInPlace(w);
    w.array() *= ic_.scalingS().array();
    if (permuted) u = ic_.permutationP().inverse() * w;
    else u = w;
    z = u.cast<Real>();
  }
  // P = I + gamma S^-1 M S^-1 (the scaled Newton matrix I - gamma S J S^-1 with M, the matrix
  // in A1_, for A), factorised; the fill-reducing ordering and symbolic analysis run once per
  // pattern. factorGamma_ is the gamma of the factorisation in use: set on success only.
  //  - Single precision: a preconditioner needs a few digits (PCG stops at a relative
  //    residual of about 1e-3 here, and the condition number of P is at most 1 + gamma
  //    lambda_max, a few hundred on the stiff slab, so float's 6e-8 leaves it within 1e-4 of
  //    the double factor), and half the bytes make the factorisation and, above all, the two
  //    triangular solves of every Krylov iteration faster (memory-bound).
  //  - While every diagonal entry of gamma S^-1 M S^-1 is below 1 in magnitude (the first
  //    steps of a window, which ARKODE starts small), P is the identity plus a small
  //    perturbation and its diagonal is used instead: a factorisation costs about five Krylov
  //    iterations, and on the copper slab the two set-ups it skips took 12 and 9 iterations
  //    with their diagonal, no more than their factorisations did.
  bool factorise(Real gamma) {
    pDiagonal_.resize(A1_.rows());  // allocate on the first call only
    for (Eigen::VectorXf& w : factorWork_) w.resize(A1_.rows());
    if (P_.rows() != A1_.rows()) {
      P_ = A1_.cast<float>();
      analysed_ = false;
    }
    const Eigen::Index n = A1_.outerSize();
    const int* outer = A1_.outerIndexPtr();
    const int* inner = A1_.innerIndexPtr();
    const Real* a = A1_.valuePtr();
    float* p = P_.valuePtr();
    Real largest = 0.0;  // of gamma S^-1 M S^-1's diagonal, in magnitude
    for (Eigen::Index c = 0; c < n; ++c)
      for (int k = outer[c]; k < outer[c + 1]; ++k) {
        const int r = inner[k];
        const Real v = gamma * a[k] / (scale_[r] * scale_[c]);
        p[k] = static_cast<float>(v + (r == c ? 1.0 : 0.0));
        if (r == c) {
          largest = std::max(largest, std::abs(v));
          pDiagonal_[c] = 1.0 + v;
        }
      }
    diagonalOnly_ = largest < 1.0;
    const bool ok = diagonalOnly_ ||
                    (preconditioner_ == Prec::Cholesky ? factoriseWith(llt_) : factoriseWith(ic_));
    if (ok) factorGamma_ = gamma;
    return ok;
  }
  // The same three calls for either Eigen factorisation.
  template <class Factorisation>
  bool factoriseWith(Factorisation& f) {
    if (!analysed_) f.analyzePattern(P_);
    f.factorize(P_);
    analysed_ = true;
    return f.info() == Eigen::Success;
  }
  // The Jacobi preconditioner's diagonal into diag_. A kept one (ThermalRhs::
  // preconditionerDiagonal) depends on when it was last computed, which a checkpoint does not
  // hold: with reset_every_window, whose point is a bit-exact restart, always the exact one.
  void jacobiDiagonal(ThermalRhs& rhs, Real t, const Real* T) {
    if (resetEveryWindow_) rhs.jacobianDiagonal(t, T, diag_.data());
    else rhs.preconditionerDiagonal(t, T, diag_.data());
  }
  // After problemChanged(): the preconditioner of the new operator, at the last gamma, before
  // the window starts (ARKODE would keep the old one until it next calls precSetup).
  void refreshPreconditioner(ThermalRhs& rhs, Real t, const std::vector<Real>& T) {
    stale_ = false;
    if (preconditioner_ == Prec::Jacobi && !diag_.empty()) {
      jacobiDiagonal(rhs, t, T.data());
    } else if (A1_.rows() > 0) {
      assemble(t, T.data());
      if (factoriseOrFallBack(t, T.data(), factorGamma_)) return;
      throw InstabilityError(name() + ": the factorisation of the " + preconditionerName_ +
                             " preconditioner failed at t = " + std::to_string(t) +
                             " s (the pairwise conduction operator is not positive "
                             "definite: check the conductivity data)");
    }
  }
  // The truncated matrix is not positive definite by construction (ThermalRhs::
  // truncatedOperator): when its Cholesky factorisation fails, the run goes on with the
  // pairwise matrix, which is (an M-matrix plus the identity), and says so on stderr and in
  // the summary; factoriseOrFallBack assembles it (P_ emptied: its pattern is analysed
  // again). False
  // if the matrix already was the pairwise one. (Eigen's IncompleteCholesky shifts the
  // diagonal until its factorisation succeeds, so the incomplete variant rarely fails.)
  bool fallBack(Real t) {
    if (!truncated_) return false;
    std::fprintf(stderr,
                 "%s: the %s preconditioner's matrix is not positive definite at t = %g s; "
                 "continuing with its pairwise counterpart\n",
                 name().c_str(), preconditionerName_.c_str(), t);
    restoreFallBack(t);
    return true;
  }
  // factorise(gamma) of the assembled matrix; if that fails on the truncated one, fallBack
  // and factorise the pairwise matrix assembled at the same temperatures T.
  bool factoriseOrFallBack(Real t, const Real* T, Real gamma) {
    if (factorise(gamma)) return true;
    if (!fallBack(t)) return false;
    assemble(t, T);
    return factorise(gamma);
  }
  // The fallback's state (also from a checkpoint: fellBackAt < 0 means none).
  void restoreFallBack(Real fellBackAt) {
    if (fellBackAt < 0.0) return;
    truncated_ = false;
    fellBackAt_ = fellBackAt;
    A1_.resize(0, 0);
    P_.resize(0, 0);
  }
  // The factorised preconditioners' matrix into A1_, at the temperatures T.
  void assemble(Real t, const Real* T) {
    if (truncated_) rhs_->truncatedOperator(t, T, A1_);
    else rhs_->pairwiseOperator(t, T, A1_);
  }

  void create(ThermalRhs& rhs, Real t, const std::vector<Real>& T) {
    if (truncated_ && !rhs.offersTruncatedOperator())  // (here, not through ARKODE's frames)
      throw SetupError(name() + ": preconditioner " + preconditionerName_ +
                       " needs the conduction operator's Galerkin entries, which this "
                       "temperature equation does not have: use a pairwise or jacobi one");
    if (mem_) ARKStepFree(&mem_);
    const std::size_t n = T.size();
    sun_.create(n);
    T_.resize(n);
    work_.resize(n);
    memo_.reset(n);
    diag_.clear();
    A1_.resize(0, 0);
    stale_ = false;
    setScaling(rhs, T);
    toScaled(T, N_VGetArrayPointer(sun_.y));
    ARKRhsFn fe = imex_ ? &scaledRhs<&ThermalRhs::rhsExplicit> : nullptr;
    ARKRhsFn fi = imex_ ? &scaledRhs<&ThermalRhs::rhsImplicit> : &scaledRhs<&ThermalRhs::rhs>;
    mem_ = ARKStepCreate(fe, fi, t, sun_.y, sun_.ctx);
    if (!mem_) throw SetupError("ARKStepCreate failed");
    ARKStepSetUserData(mem_, this);
    ARKStepSetErrHandlerFn(mem_, &captureError, &message_);
    ARKStepSVtolerances(mem_, rtol_, sun_.atol);
    ARKStepSetMaxNumSteps(mem_, maxSteps_);
    ARKStepSetOrder(mem_, order_);
    const bool precondition = preconditioner_ != Prec::None;
    const int prec = precondition ? SUN_PREC_LEFT : SUN_PREC_NONE;
    sun_.ls = usePcg_ ? SUNLinSol_PCG(sun_.y, prec, maxl_, sun_.ctx)
                      : SUNLinSol_SPGMR(sun_.y, prec, maxl_, sun_.ctx);
    if (!sun_.ls) throw SetupError("SUNLinSol creation failed");
    if (ARKStepSetLinearSolver(mem_, sun_.ls, nullptr) != ARKLS_SUCCESS)
      throw SetupError("ARKStepSetLinearSolver failed");
    ARKStepSetJacTimes(mem_, nullptr, &ArkStepIntegrator::jacTimes);
    if (precondition)
      ARKStepSetPreconditioner(mem_, &ArkStepIntegrator::precSetup,
                               &ArkStepIntegrator::precSolve);
    // With constant properties g is linear in T: one Newton iteration solves each stage.
    // (The full g in the fully implicit mode is affine in T too: the sources do not depend
    // on T.) Its Jacobian is constant within a window (the operator and the boundary terms
    // are frozen over it), so "time independent": ARKODE then calls precSetup only when
    // gamma has moved; a change between windows arrives through problemChanged().
    if (rhs.linear()) ARKStepSetLinear(mem_, 0);
    ARKStepSetPostprocessStageFn(mem_, &recordStage<ArkStepIntegrator>);
  }
  // The implicit table: its b weigh the stages of the terms linear in T (the explicit ones,
  // flux and sources, are constant over a window, so any weights summing to 1 integrate them).
  static ARKodeButcherTable implicitTable(void* mem) {
    ARKodeButcherTable Bi = nullptr, Be = nullptr;
    ARKStepGetCurrentButcherTables(mem, &Bi, &Be);
    return Bi;
  }

  bool imex_;
  int order_;
  bool usePcg_;
  int maxl_;
  enum class Prec { None, Jacobi, Cholesky, IncompleteCholesky };
  std::string preconditionerName_;
  Prec preconditioner_;
  bool truncated_;  // the factorised matrix: truncatedOperator's, else pairwiseOperator's
  Real fellBackAt_ = -1.0;  // when the truncated matrix gave way to the pairwise one (fallBack)
  void* mem_ = nullptr;
  ThermalRhs* rhs_ = nullptr;
  SundialsState sun_;
  std::vector<Real> scale_, T_, work_, diag_;
  RhsMemo memo_;  // of fi (the full g in arkode-dirk)
  // The factorised preconditioners: their matrix M in A1_ (ThermalRhs::pairwiseOperator or
  // truncatedOperator), P = I + gamma S^-1 M S^-1 with the same pattern in single precision,
  // and its factorisations.
  Eigen::SparseMatrix<Real> A1_;
  Eigen::SparseMatrix<float> P_;
  Eigen::SimplicialLLT<Eigen::SparseMatrix<float>, Eigen::Lower, Eigen::AMDOrdering<int>> llt_;
  Eigen::IncompleteCholesky<float, Eigen::Lower, Eigen::AMDOrdering<int>> ic_;
  std::array<Eigen::VectorXf, 2> factorWork_;  // applyFactor's vectors
  Eigen::VectorXd pDiagonal_;  // P's diagonal, in double (the diagonal-only mode)
  bool analysed_ = false;
  bool diagonalOnly_ = false;
  Real factorGamma_ = 0.0;  // the gamma of the current factorisation
  bool stale_ = false;      // problemChanged() since the preconditioner was computed
};

class ArkodeDirkIntegrator : public ArkStepIntegrator {
 public:
  static Schema schema() {
    Schema s("arkode-dirk",
             "SUNDIALS ARKODE ARKStep, fully implicit (L-stable SDIRK tables): matrix-free "
             "Newton-Krylov with the analytic Jacobian-vector product and a Jacobi or "
             "sparse-factorisation preconditioner. Stable at any step: the integrator for "
             "stiff (fine or highly conductive) cases where the window is many explicit "
             "limits long.");
    addKeys(s);
    return s;
  }
  explicit ArkodeDirkIntegrator(const Input& in) : ArkStepIntegrator(in, false) {}
  std::string name() const override { return "arkode-dirk"; }
  bool unconditionallyStable() const override { return true; }
};

class ArkodeImexIntegrator : public ArkStepIntegrator {
 public:
  static Schema schema() {
    Schema s("arkode-imex",
             "SUNDIALS ARKODE ARKStep, additive Runge-Kutta: conduction, convection, radiation "
             "and contact conductance implicit (as arkode-dirk), volumetric sources and "
             "prescribed fluxes explicit.");
    addKeys(s);
    return s;
  }
  explicit ArkodeImexIntegrator(const Input& in) : ArkStepIntegrator(in, true) {}
  std::string name() const override { return "arkode-imex"; }
  bool unconditionallyStable() const override { return true; }  // conduction is implicit
};

}  // namespace
TLSPH_REGISTER(ThermalIntegratorRegistry, ArkodeErkIntegrator, "arkode-erk")
TLSPH_REGISTER(ThermalIntegratorRegistry, ArkodeDirkIntegrator, "arkode-dirk")
TLSPH_REGISTER(ThermalIntegratorRegistry, ArkodeImexIntegrator, "arkode-imex")
}  // namespace tlsph
