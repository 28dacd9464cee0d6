#include "physics/mechanics/stress_update.hpp"

#include <cmath>

namespace tlsph {
namespace {

// cof(F) = J F^{-T}, column k the cross product of the other two columns of F: the Piola
// transform without the division an inverse needs. J = f0 . (f1 x f2) comes with it.
Mat3 cofactor(const Mat3& F, Real& J) {
  Mat3 c;
  c.col(0) = F.col(1).cross(F.col(2));
  c.col(1) = F.col(2).cross(F.col(0));
  c.col(2) = F.col(0).cross(F.col(1));
  J = F.col(0).dot(c.col(0));
  return c;
}

// The Cayley transform (I - A)^{-1} (I + A) of the skew matrix A = dt w / 2 (Hughes-Winget),
// in closed form: I + 2 (A + A^2) / (1 + |a|^2), a the axial vector of A. Exactly orthogonal
// in exact arithmetic, and no 3x3 inverse.
Mat3 cayley(const Mat3& A) {
  const Real s = A(2, 1) * A(2, 1) + A(0, 2) * A(0, 2) + A(1, 0) * A(1, 0);
  return Mat3::Identity() + (2.0 / (1.0 + s)) * (A + A * A);
}

}  // namespace

Real smallestStretch(const Mat3& F) {
  Eigen::SelfAdjointEigenSolver<Mat3> es;
  es.computeDirect(F.transpose() * F, Eigen::EigenvaluesOnly);
  return std::sqrt(std::max(es.eigenvalues()(0), 0.0));
}

Real StressUpdate::returnMapping(Real qTrial, Real ep, Real dt, Real T, Real& flowStress,
                                 Real* hardening, YieldCache* cache, Real guess) const {
  const FlowStress& flow = *m_.flowStress;
  const Real G = m_.elastic.shearModulus;
  // The yield test uses the static flow stress: the rate term of Johnson-Cook is >= 1.
  FlowStress::Value y0;
  if (cache && cache->ep == ep && cache->T == T) {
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
  Real lo = 0.0, hi = qTrial / (3.0 * G);
  Real dep = (qTrial - y0.stress) / (3.0 * G + y0.dStrain);  // linear-hardening first guess
  if (guess > lo && guess < hi) dep = guess;
  if (!(dep > lo && dep < hi)) dep = 0.5 * (lo + hi);
  FlowStress::Value y = y0;
  for (int it = 0; it < 50; ++it) {
    y = flow.evaluate(ep + dep, dep / dt, T);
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
    // Converged. Newton and the model step converge quadratically, so a step of at most
    // 1e-6 dep puts next within about 1e-12 dep of the root: next is returned, with the flow
    // stress the return condition gives it, q_trial - 3 G next (the law at next to first
    // order in the step). Verifying at next instead, as before, cost one more evaluation per
    // return for a stress change below 1e-3 Pa.
    if (step && std::abs(next - dep) <= 1e-6 * dep) {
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

StressUpdateResult StressUpdate::evaluate(const MaterialPoint& state, const Mat3& F,
                                          Real T) const {
  StressUpdateResult r;
  r.P = state.sigma * cofactor(F, r.J);
  r.plasticIncrement = 0.0;
  r.flowStress = m_.flowStress->stress(state.plasticStrain, 0.0, T);
  r.plasticWork = 0.0;
  r.waveModulus =
      m_.eos->tangentBulkModulus(r.J / state.thermalJacobian, state.energyDensity) +
      4.0 / 3.0 * m_.elastic.shearModulus;
  r.tangentModulus = m_.elastic.youngsModulus;
  return r;
}

StressUpdateResult StressUpdate::advance(MaterialPoint& s, const Mat3& F0, const Mat3& F1,
                                         const Mat3& Fdot, Real dt, Real T,
                                         Real thermalRate) const {
  const Real G = m_.elastic.shearModulus;
  const Mat3 I = Mat3::Identity();
  // Velocity gradient at mid-step: l = Fdot F^{-1} with F = (F0 + F1)/2. For a rigid rotation
  // this makes l exactly skew and the Hughes-Winget Q below exactly the rotation increment.
  const Mat3 Fmid = 0.5 * (F0 + F1);
  const Mat3 l = Fdot * Fmid.inverse();
  Mat3 d = 0.5 * (l + l.transpose());
  const Mat3 w = 0.5 * (l - l.transpose());
  d -= thermalRate * I;  // thermal expansion is stress-free
  if (thermalRate != 0.0) s.thermalJacobian *= std::exp(3.0 * thermalRate * dt);

  // Deviatoric stress: rotate with the spin (Hughes-Winget), then the elastic trial increment.
  const Real p0 = -s.sigma.trace() / 3.0;
  Mat3 dev = s.sigma + p0 * I;
  const Mat3 Q = cayley(0.5 * dt * w);
  dev = Q * dev * Q.transpose();
  const Mat3 dDev = d - (d.trace() / 3.0) * I;
  dev += (2.0 * G * dt) * dDev;

  StressUpdateResult r;
  r.plasticIncrement = 0.0;
  r.plasticWork = 0.0;
  const Mat3 cof = cofactor(F1, r.J);
  r.tangentModulus = m_.elastic.youngsModulus;
  if (m_.flowStress->elastic()) {
    r.flowStress = std::numeric_limits<Real>::infinity();
  } else {
    const Real qTrial = std::sqrt(1.5 * dev.squaredNorm());
    Real sy, H;
    const Real dep = returnMapping(qTrial, s.plasticStrain, dt, T, sy, &H, s.yieldCache,
                                   s.lastPlasticRate * dt);
    if (dep > 0.0) {
      const Real E = m_.elastic.youngsModulus;
      H = std::max(H, 0.0);
      r.tangentModulus = std::max(E * H / (E + H), sy);
      dev *= sy / qTrial;  // radial return onto the yield surface
      s.plasticStrain += dep;
      r.plasticIncrement = dep;
      r.plasticWork = sy * dep * r.J;
    }
    r.flowStress = sy;
  }

  // Pressure from the EOS of the mechanical volume ratio; the energy term uses the energy at
  // the start of the step (explicit in e, as explicit codes do).
  const Real Jm = r.J / s.thermalJacobian;
  const Real p = m_.eos->pressure(Jm, s.energyDensity) + s.pressureOffset;
  s.sigma = dev - p * I;
  r.P = s.sigma * cof;
  r.waveModulus = m_.eos->tangentBulkModulus(Jm, s.energyDensity) + 4.0 / 3.0 * G;
  return r;
}

}  // namespace tlsph
