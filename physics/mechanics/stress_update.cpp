#include "physics/mechanics/stress_update.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "framework/lanes.hpp"

namespace tlsph {
namespace {

template <class S>
using M3 = Eigen::Matrix<S, 3, 3>;

// cof(F) = J F^{-T}, column k the cross product of the other two columns of F: the Piola
// transform without the division an inverse needs. J = f0 . (f1 x f2) comes with it.
template <class S>
M3<S> cofactor(const M3<S>& F, S& J) {
  M3<S> c;
  c.col(0) = F.col(1).cross(F.col(2));
  c.col(1) = F.col(2).cross(F.col(0));
  c.col(2) = F.col(0).cross(F.col(1));
  J = F.col(0).dot(c.col(0));
  return c;
}

// The Cayley transform (I - A)^{-1} (I + A) of the skew matrix A = dt w / 2 (Hughes-Winget),
// in closed form: I + 2 (A + A^2) / (1 + |a|^2), a the axial vector of A. Exactly orthogonal
// in exact arithmetic, and no 3x3 inverse.
template <class S>
M3<S> cayley(const M3<S>& A) {
  const S s = A(2, 1) * A(2, 1) + A(0, 2) * A(0, 2) + A(1, 0) * A(1, 0);
  return M3<S>::Identity() + (S(2.0) / (S(1.0) + s)) * (A + A * A);
}

// The elastic trial state of a step: the deviatoric stress rotated with the spin
// (Hughes-Winget) plus the elastic increment, its von Mises value, and cof(F1) with J.
template <class S>
struct Trial {
  M3<S> dev, cof;
  S J, q;
};
template <class S>
Trial<S> elasticTrial(const M3<S>& sigma, const M3<S>& F0, const M3<S>& F1, const M3<S>& Fdot,
                      S dt, S G) {
  using std::sqrt;
  const M3<S> I = M3<S>::Identity();
  // Velocity gradient at mid-step: l = Fdot F^{-1} with F = (F0 + F1)/2. For a rigid rotation
  // this makes l exactly skew and the Hughes-Winget Q below exactly the rotation increment.
  const M3<S> Fmid = S(0.5) * (F0 + F1);
  const M3<S> l = Fdot * Fmid.inverse();
  // The rate of deformation enters through its deviator only: the free thermal strain rate
  // (isotropic) drops out of it, and thermal expansion acts through the EOS's volume ratio.
  const M3<S> d = S(0.5) * (l + l.transpose());
  const M3<S> w = S(0.5) * (l - l.transpose());
  const S p0 = -sigma.trace() / S(3.0);
  M3<S> dev = sigma + p0 * I;
  const M3<S> Q = cayley<S>((S(0.5) * dt) * w);
  dev = Q * dev * Q.transpose();
  const M3<S> dDev = d - (d.trace() / S(3.0)) * I;
  dev += (S(2.0) * G * dt) * dDev;
  Trial<S> t;
  t.dev = dev;
  t.cof = cofactor<S>(F1, t.J);
  t.q = sqrt(S(1.5) * dev.squaredNorm());
  return t;
}

}  // namespace

Real smallestStretch(const Mat3& F) {
  Eigen::SelfAdjointEigenSolver<Mat3> es;
  es.computeDirect(F.transpose() * F, Eigen::EigenvaluesOnly);
  return std::sqrt(std::max(es.eigenvalues()(0), 0.0));
}

namespace {
// smallestStretchBound for one particle (S = Real) or four (S = Lanes4, the stable step's
// first pass): the same operations in either.
template <class S>
S stretchBound(const M3<S>& F) {
  using std::abs;
  using std::max;
  using std::min;
  using std::sqrt;
  const M3<S> C = F.transpose() * F;
  const S tr = C(0, 0) + C(1, 1) + C(2, 2);  // = |F|^2
  const S J = F.col(0).dot(F.col(1).cross(F.col(2)));
  S gershgorin = C(0, 0) - abs(C(0, 1)) - abs(C(0, 2));
  gershgorin = min(gershgorin, C(1, 1) - abs(C(1, 2)) - abs(C(1, 0)));
  gershgorin = min(gershgorin, C(2, 2) - abs(C(2, 0)) - abs(C(2, 1)));
  // tr C > 0 unless F = 0, where J = 0 too: the floor only keeps 0 / 0 out.
  const S amgm = S(2.0) * abs(J) / max(tr, S(std::numeric_limits<Real>::min()));
  return max(amgm, sqrt(max(gershgorin, S(0.0))));
}
}  // namespace

Real smallestStretchBound(const Mat3& F) { return stretchBound<Real>(F); }
#if TLSPH_SIMD
Lanes4 smallestStretchBound(const Mat3x4& F) { return stretchBound<Lanes4>(F); }
#endif

constexpr Real kReturnTolerance = 1e-3;  // the converged Newton step, relative to dep

Real StressUpdate::returnMapping(Real qTrial, Real ep, Real dt, Real T, Real& flowStress,
                                 Real* hardening, YieldCache* cache, Real guess) const {
  const FlowStress& flow = *m_.flowStress;
  const Real G = m_.elastic.shearModulus;
  Real lo = 0.0, hi = qTrial / (3.0 * G);
  FlowStress::Value y;
  Real dep = 0.0;
  bool atDep = false;  // y is the law at ep + dep already
  // A first guess inside the bracket, with a law that never softens: the law at the guess
  // decides first. A trial beyond it (g >= 0) exceeds sigma_y(ep + guess, guess / dt, T) >=
  // sigma_y(ep, 0, T), so the state is plastic and the yield test's evaluation is not needed
  // (the return is the same: the iteration starts at the guess either way). In a Taylor run
  // this skips it in about half of the plastic returns.
  if (guess > lo && guess < hi && flow.neverSoftens()) {
    dep = guess;
    y = flow.evaluate(ep + dep, dep / dt, T);
    atDep = true;
  }
  if (!atDep || qTrial - 3.0 * G * dep - y.stress < 0.0) {
    // The yield test, with the static flow stress: the rate term of Johnson-Cook is >= 1.
    FlowStress::Value y0;
    if (cache && cache->holds(ep, T)) {
      y0 = cache->value;
    } else {
      y0 = flow.evaluate(ep, 0.0, T);
      if (cache) *cache = YieldCache{ep, T, y0};
    }
    if (qTrial <= y0.stress) {
      flowStress = y0.stress;
      if (hardening) *hardening = y0.dStrain;
      return 0.0;
    }
    if (!atDep) {
      dep = (qTrial - y0.stress) / (3.0 * G + y0.dStrain);  // linear-hardening first guess
      if (guess > lo && guess < hi) dep = guess;
      if (!(dep > lo && dep < hi)) dep = 0.5 * (lo + hi);
    }
  }
  for (int it = 0; it < 50; ++it) {
    if (!atDep) y = flow.evaluate(ep + dep, dep / dt, T);
    atDep = false;
    const Real g = qTrial - 3.0 * G * dep - y.stress;
    if (g > 0.0) lo = dep; else hi = dep;
    Real next;
    if (g < 0.0 && y.dRate > 0.0) {
      // Right of the root with a rate-sensitive law. The rate-free first guess lands there,
      // often 10x too far, and Newton from there jumps below zero (sigma grows like log(dep),
      // so g is convex): bisection then took 3-4 evaluations. Instead solve the local model
      // sigma(d) ~ y.stress + y.dStrain (d - dep) + S ln(d / dep), S = y.dRate dep / dt (the
      // rate term's log-sensitivity; exact for a logarithmic law like Johnson-Cook's), in
      // u = ln(d / dep): f(u) = g - K dep (e^u - 1) - S u with K = 3G + y.dStrain. f is
      // concave and decreasing with f(0) = g < 0, so Newton from u = 0 approaches its root
      // monotonically from above; no flow-stress evaluation is needed for it.
      const Real S = y.dRate * dep / dt, K = 3.0 * G + y.dStrain;
      Real u = 0.0;
      for (int k = 0; k < 30; ++k) {
        const Real e = std::exp(u);
        const Real du = (g - K * dep * (e - 1.0) - S * u) / (K * dep * e + S);
        u += du;
        if (std::abs(du) < 1e-6) break;
      }
      next = dep * std::exp(u);
    } else {
      next = dep - g / (-3.0 * G - y.dStrain - y.dRate / dt);  // Newton
    }
    const bool step = next > lo && next < hi;  // else it left the bracket: bisect
    if (!step) next = 0.5 * (lo + hi);
    // Converged. Newton and the model step converge quadratically: the next error is about
    // |f''/2f'| e^2, and |f''/2f'| dep is at most about 1/2 for Johnson-Cook (the log-rate
    // term gives up to 1/2, the strain term (1 - n)/2 at first yield). So a step of at most
    // 1e-3 dep puts next within about 5e-7 dep of the root: next is returned, with the flow
    // stress the return condition gives it, q_trial - 3 G next (the law at next to first
    // order in the step). That is a flow-stress error of at most |f'| 5e-7 dep, about 300 Pa
    // for a step's dep of 2.5e-3 (10^5 /s over 25 ns), 3e-6 of a 10^8 Pa flow stress.
    // Against a step of 1e-6 dep, as before: 33.6M -> 28.9M evaluations over the 11.1M
    // plastic returns of the Taylor run, its first 30 us 4.4 -> 4.1 s on one thread, and H,
    // D and W moved by 2e-10 relative.
    if (step && std::abs(next - dep) <= kReturnTolerance * dep) {
      flowStress = qTrial - 3.0 * G * next;
      if (hardening) *hardening = y.dStrain;
      return next;
    }
    if (hi - lo <= 1e-14 * hi) break;
    dep = next;
  }
  flowStress = y.stress;
  if (hardening) *hardening = y.dStrain;
  return dep;
}

#if TLSPH_SIMD
// returnMapping, step for step, on four lanes. Each branch of the scalar iteration becomes a
// mask: the lanes it applies to take its result through select(), the others keep theirs. A lane
// leaves `active` where the scalar iteration returns, with the same result up to the vector
// law's last bits. Why: in a Taylor run the plastic returns were 13 % of the samples, most of
// it the flow stress's pow, log and exp and the iteration's divisions, one particle at a time
// (bench/README.md, eleventh pass).
void StressUpdate::returnMapping4(const Real qTrial[4], const Real ep[4], Real dt,
                                  const Real T[4], const Real guess[4],
                                  YieldCache* const cache[4], Real depOut[4],
                                  Real flowStressOut[4], Real hardeningOut[4]) const {
  // Four lanes whose cached static flow stress is above the trial are elastic, whatever their
  // guesses (returnMapping ends in its yield test then: the law at a guess is no lower for a
  // never-softening law, and a softening one tests first). Strictly above: at equality a
  // guess below half an ulp of q / 3G leaves g = 0 at the guess, the scalar skips the test and
  // bisects, and only the general path below follows it. Most blocks of a run are elastic:
  // without this exit the vector set-up made the elastic update 10-20 % slower. The lanes
  // whose cache holds their state are looked up once: the yield test below reuses them.
  int hits = 0, elasticHits = 0;
  for (int k = 0; k < 4; ++k)
    if (cache[k] && cache[k]->holds(ep[k], T[k])) {
      hits |= 1 << k;
      if (qTrial[k] < cache[k]->value.stress) elasticHits |= 1 << k;
    }
  if (elasticHits == 0xF) {
    for (int k = 0; k < 4; ++k)
      depOut[k] = 0.0, flowStressOut[k] = cache[k]->value.stress,
      hardeningOut[k] = cache[k]->value.dStrain;
    return;
  }
  const FlowStress& flow = *m_.flowStress;
  const Lanes4 zero(0.0), one(1.0), half(0.5), all = zero <= zero;
  const Lanes4 threeG(3.0 * m_.elastic.shearModulus), step(dt);
  const Lanes4 q = load4(qTrial), e0 = load4(ep), temp = load4(T), first = load4(guess);
  Lanes4 lo = zero, hi = q / threeG, dep = zero;
  FlowStress::Value4 y{zero, zero, zero};
  auto inBracket = [&](Lanes4 d) { return (d > lo) & (d < hi); };
  // The first guess decides first (see returnMapping).
  Lanes4 atDep = zero;
  if (flow.neverSoftens()) {
    atDep = inBracket(first);
    if (any(atDep)) {
      dep = atDep & first;
      y = flow.evaluate4(e0 + dep, dep / step, temp, bits(atDep));
    }
  }
  const Lanes4 notAtDep = andNot(atDep, all);
  const Lanes4 test = notAtDep | (atDep & (q - threeG * dep - y.stress < zero));
  Lanes4 done = zero, rDep = zero, rSy = zero, rH = zero;
  if (any(test)) {
    // The yield test's static flow stress: from the lane's cache where it holds this state,
    // else evaluated (all four at once) and cached.
    alignas(32) double s0[4] = {0, 0, 0, 0}, d0[4] = {0, 0, 0, 0};
    const int tested = bits(test), cached = tested & hits, missing = tested & ~hits;
    for (int k = 0; k < 4; ++k)
      if (cached >> k & 1) s0[k] = cache[k]->value.stress, d0[k] = cache[k]->value.dStrain;
    if (missing) {
      const FlowStress::Value4 v = flow.evaluate4(e0, zero, temp, missing);
      alignas(32) double s[4], ds[4], dr[4];
      store4(s, v.stress), store4(ds, v.dStrain), store4(dr, v.dRate);
      for (int k = 0; k < 4; ++k) {
        if (!(missing >> k & 1)) continue;
        s0[k] = s[k], d0[k] = ds[k];
        if (cache[k]) *cache[k] = YieldCache{ep[k], T[k], FlowStress::Value{s[k], ds[k], dr[k]}};
      }
    }
    const Lanes4 y0 = load4(s0), h0 = load4(d0);
    const Lanes4 elastic = test & (q <= y0);
    rSy = elastic & y0, rH = elastic & h0, done = elastic;
    // Plastic lanes without a first point: the linear-hardening guess, or the given one, or
    // the bracket's middle. (Skipped when none: most blocks of a run are elastic.)
    const Lanes4 unplaced = andNot(elastic, test) & notAtDep;
    if (any(unplaced)) {
      Lanes4 d = (q - y0) / (threeG + h0);
      d = select(inBracket(first), first, d);
      d = select(inBracket(d), d, half * (lo + hi));
      dep = select(unplaced, d, dep);
    }
  }
  Lanes4 active = andNot(done, all);
  const Lanes4 tolerance(kReturnTolerance), modelTolerance(1e-6);
  for (int it = 0; it < 50 && any(active); ++it) {
    const Lanes4 fresh = andNot(atDep, active);
    if (any(fresh)) {
      const FlowStress::Value4 v = flow.evaluate4(e0 + dep, dep / step, temp, bits(fresh));
      y = FlowStress::Value4{select(fresh, v.stress, y.stress),
                             select(fresh, v.dStrain, y.dStrain), select(fresh, v.dRate, y.dRate)};
    }
    atDep = zero;
    const Lanes4 g = q - threeG * dep - y.stress;
    const Lanes4 below = g > zero;
    lo = select(active & below, dep, lo);
    hi = select(andNot(below, active), dep, hi);
    Lanes4 next = dep - g / (-threeG - y.dStrain - y.dRate / step);  // Newton
    const Lanes4 model = active & (g < zero) & (y.dRate > zero);
    if (any(model)) {  // the local logarithmic model of returnMapping, solved in u = ln(d / dep)
      const Lanes4 S = y.dRate * dep / step, K = threeG + y.dStrain;
      Lanes4 u = zero, open = model;
      for (int k = 0; k < 30 && any(open); ++k) {
        const Lanes4 e = exp(u);
        const Lanes4 du = (g - K * dep * (e - one) - S * u) / (K * dep * e + S);
        u = select(open, u + du, u);
        open = andNot(abs(du) < modelTolerance, open);
      }
      next = select(model, dep * exp(u), next);
    }
    const Lanes4 inside = inBracket(next);
    next = select(inside, next, half * (lo + hi));
    const Lanes4 converged = active & inside & (abs(next - dep) <= tolerance * dep);
    rDep = select(converged, next, rDep);
    rSy = select(converged, q - threeG * next, rSy);
    rH = select(converged, y.dStrain, rH);
    active = andNot(converged, active);
    const Lanes4 collapsed = active & (hi - lo <= Lanes4(1e-14) * hi);
    rDep = select(collapsed, dep, rDep);
    rSy = select(collapsed, y.stress, rSy);
    rH = select(collapsed, y.dStrain, rH);
    active = andNot(collapsed, active);
    dep = select(active, next, dep);
  }
  // Lanes still active used every iteration: the last point, as returnMapping returns it.
  store4(depOut, select(active, dep, rDep));
  store4(flowStressOut, select(active, y.stress, rSy));
  store4(hardeningOut, select(active, y.dStrain, rH));
}
#endif

StressUpdateResult StressUpdate::evaluate(const MaterialPoint& state, const Mat3& F,
                                          Real T) const {
  StressUpdateResult r;
  r.P = state.sigma * cofactor<Real>(F, r.J);
  r.plasticIncrement = 0.0;
  r.flowStress = m_.flowStress->stress(state.plasticStrain, 0.0, T);
  r.plasticWork = 0.0;
  r.waveModulus =
      m_.eos->tangentBulkModulus(r.J / state.thermalJacobian, state.energyDensity) +
      4.0 / 3.0 * m_.elastic.shearModulus;
  r.tangentModulus = m_.elastic.youngsModulus;
  return r;
}

// The per-particle parts around the return mapping, shared by advance and advance4. Before it:
// the thermal volume ratio over the step and the elastic defaults of the result.
void StressUpdate::start(MaterialPoint& s, Real J, Real dt, Real thermalRate,
                         StressUpdateResult& r) const {
  if (thermalRate != 0.0) s.thermalJacobian *= std::exp(3.0 * thermalRate * dt);
  r.J = J;
  r.plasticIncrement = 0.0;
  r.plasticWork = 0.0;
  r.tangentModulus = m_.elastic.youngsModulus;
}

// After it, from its increment dep, flow stress sy and hardening H: the plastic state, the
// factor that scales the trial deviator onto the yield surface (1 if elastic) and the pressure.
void StressUpdate::conclude(MaterialPoint& s, Real q, Real J, Real dep, Real sy, Real H,
                            StressUpdateResult& r, Real& scale, Real& p) const {
  scale = 1.0;
  if (dep > 0.0) {
    const Real E = m_.elastic.youngsModulus;
    H = std::max(H, 0.0);
    r.tangentModulus = std::max(E * H / (E + H), sy);
    scale = sy / q;  // radial return onto the yield surface
    s.plasticStrain += dep;
    r.plasticIncrement = dep;
    r.plasticWork = sy * dep * J;
  }
  r.flowStress = sy;
  // Pressure from the EOS of the mechanical volume ratio; the energy term uses the energy at
  // the start of the step (explicit in e, as explicit codes do).
  const Real Jm = J / s.thermalJacobian;
  p = m_.eos->pressure(Jm, s.energyDensity) + s.pressureOffset;
  r.waveModulus =
      m_.eos->tangentBulkModulus(Jm, s.energyDensity) + 4.0 / 3.0 * m_.elastic.shearModulus;
}

StressUpdateResult StressUpdate::advance(MaterialPoint& s, const Mat3& F0, const Mat3& F1,
                                         const Mat3& Fdot, Real dt, Real T,
                                         Real thermalRate) const {
  const Trial<Real> t = elasticTrial<Real>(s.sigma, F0, F1, Fdot, dt, m_.elastic.shearModulus);
  StressUpdateResult r;
  start(s, t.J, dt, thermalRate, r);
  Real dep = 0.0, sy = std::numeric_limits<Real>::infinity(), H = 0.0;
  if (!m_.flowStress->elastic())
    dep = returnMapping(t.q, s.plasticStrain, dt, T, sy, &H, s.yieldCache,
                        s.lastPlasticRate * dt);
  Real scale, p;
  conclude(s, t.q, t.J, dep, sy, H, r, scale, p);
  s.sigma = t.dev * scale - p * Mat3::Identity();
  r.P = s.sigma * t.cof;
  return r;
}

#if TLSPH_SIMD
void StressUpdate::advance4(MaterialPoint* const s[4], const Mat3* const F0[4],
                            const Mat3* const F1[4], const Mat3* const Fdot[4], Real dt,
                            const Real T[4], const Real thermalRate[4],
                            StressUpdateResult r[4]) const {
  const Mat3* sigma[4];
  for (int k = 0; k < 4; ++k) sigma[k] = &s[k]->sigma;
  const Trial<Lanes4> t = elasticTrial<Lanes4>(gather(sigma), gather(F0), gather(F1),
                                               gather(Fdot), Lanes4(dt),
                                               Lanes4(m_.elastic.shearModulus));
  alignas(32) double q[4], J[4], scale[4], p[4];
  _mm256_store_pd(q, t.q.v);
  _mm256_store_pd(J, t.J.v);
  for (int k = 0; k < 4; ++k) start(*s[k], J[k], dt, thermalRate[k], r[k]);
  alignas(32) double dep[4] = {0.0, 0.0, 0.0, 0.0}, sy[4], H[4] = {0.0, 0.0, 0.0, 0.0};
  std::fill(sy, sy + 4, std::numeric_limits<Real>::infinity());
  if (!m_.flowStress->elastic()) {
    alignas(32) double ep[4], guess[4];
    YieldCache* caches[4];
    for (int k = 0; k < 4; ++k)
      ep[k] = s[k]->plasticStrain, guess[k] = s[k]->lastPlasticRate * dt,
      caches[k] = s[k]->yieldCache;
    returnMapping4(q, ep, dt, T, guess, caches, dep, sy, H);
  }
  for (int k = 0; k < 4; ++k)
    conclude(*s[k], q[k], J[k], dep[k], sy[k], H[k], r[k], scale[k], p[k]);
  const Mat3x4 sig = t.dev * Lanes4(_mm256_load_pd(scale)) -
                     Lanes4(_mm256_load_pd(p)) * Mat3x4::Identity();
  Mat3* outSigma[4];
  Mat3* outP[4];
  for (int k = 0; k < 4; ++k) outSigma[k] = &s[k]->sigma, outP[k] = &r[k].P;
  scatter(sig, outSigma);
  scatter(sig * t.cof, outP);
}
#endif

}  // namespace tlsph
