#pragma once
// The material point update of one particle over one step (method.md §2, paper eqs. 45-49):
// hypoelastic Cauchy stress with the Jaumann rate, integrated with the Hughes-Winget rotation
// (incrementally objective: a rigid rotation rotates the stress exactly), pressure from the
// equation of state of the (mechanical) volume ratio, J2 radial return against
// sigma_y(ep, epdot, T), and the first Piola-Kirchhoff stress P = J sigma F^{-T}.
#include "framework/lanes.hpp"  // also framework/simd.hpp
#include "physics/mechanics/mechanical_material.hpp"

namespace tlsph {

// The static flow stress sigma_y(ep, 0, T) of a particle's last yield test and the (ep, T) it
// was evaluated at. A particle that stays elastic at a constant temperature repeats the same
// test every step; the flow-stress laws' pow calls were a tenth of a Taylor run. It memoises a
// pure function of (ep, T), so it never needs saving or invalidating, and a hit returns what
// a fresh evaluation would (exactly, by the evaluator that filled it: returnMapping fills it
// from evaluate, returnMapping4 from evaluate4, a few ulp apart).
struct YieldCache {
  Real ep = -1.0, T = -1.0;  // the key; -1 matches no state
  FlowStress::Value value;
  bool holds(Real atEp, Real atT) const { return ep == atEp && T == atT; }
};

// The state a particle carries from step to step.
struct MaterialPoint {
  Mat3 sigma;              // Cauchy stress (Pa)
  Real plasticStrain;      // ep (1)
  Real thermalJacobian;    // volume ratio of free thermal expansion, exp(3 int alpha dT) (1)
  Real energyDensity;      // internal energy per reference volume (J/m^3), for the EOS
  Real pressureOffset;     // initial pressure not explained by the EOS (prescribed pre-stress)
  YieldCache* yieldCache = nullptr;  // optional, the particle's own
  // Optional: the plastic strain rate the particle flowed at in its last step (1/s), the
  // return mapping's first guess (0: none). Flow is smooth in time, so rate times dt is
  // usually within a few per cent of the increment.
  Real lastPlasticRate = 0.0;
};

// What one update produces besides the new state.
struct StressUpdateResult {
  Mat3 P;                  // first Piola-Kirchhoff stress (Pa)
  Real J;                  // det F (1)
  Real plasticIncrement;   // dep of this step (1)
  Real flowStress;         // current sigma_y (Pa)
  Real plasticWork;        // sigma_y dep J: plastic dissipation per reference volume (J/m^3)
  Real waveModulus;        // tangent dilatational modulus K_t + 4G/3 (Pa), for the time step
  Real tangentModulus;     // E if elastic this step, else max(E H / (E + H), sigma_y) (Pa)
};

// Smallest principal stretch of F: the square root of C = F^T F's smallest eigenvalue (1).
Real smallestStretch(const Mat3& F);
// A lower bound of smallestStretch(F) without an eigen solve (1): the larger of
//  - 2 |det F| / |F|^2 (lambda_min(C) >= 4 det C / tr(C)^2: the two larger eigenvalues'
//    product is at most (tr C / 2)^2), close when one stretch is much smaller than the others;
//  - the square root of Gershgorin's bound on C, min_r (C_rr - sum_{c != r} |C_rc|), exact
//    for a C that is diagonal in the reference axes: an undeformed particle, or one stretched
//    along the axes of the lattice, where the first bound gives only 2/3 of the stretch.
Real smallestStretchBound(const Mat3& F);
#if TLSPH_SIMD
// The same for four particles per instruction (lane k from F's lane k).
Lanes4 smallestStretchBound(const Mat3x4& F);
#endif

class StressUpdate {
 public:
  explicit StressUpdate(const MechanicalMaterial& material) : m_(material) {}

  // Advances `state` over dt from F0 (start) to F1 (end); Fdot is the rate over the step
  // (from the mid-step velocities). T is the material temperature (K) and thermalRate the
  // linear thermal strain rate alpha dT/dt (1/s): it advances the thermal volume ratio, which
  // the EOS divides out of J (thermal expansion is stress-free; being isotropic, it does not
  // enter the deviatoric update).
  StressUpdateResult advance(MaterialPoint& state, const Mat3& F0, const Mat3& F1,
                             const Mat3& Fdot, Real dt, Real T, Real thermalRate) const;

#if TLSPH_SIMD
  // advance for four particles at once (the arguments of particle k at index k): the trial
  // state and the Piola transform in 4-lane vectors (framework/lanes.hpp), the return mapping
  // of the four in lockstep (returnMapping4), the EOS per particle.
  void advance4(MaterialPoint* const state[4], const Mat3* const F0[4], const Mat3* const F1[4],
                const Mat3* const Fdot[4], Real dt, const Real T[4], const Real thermalRate[4],
                StressUpdateResult result[4]) const;
#endif

  // P and the wave data of a state without advancing it (at t = 0).
  StressUpdateResult evaluate(const MaterialPoint& state, const Mat3& F, Real T) const;

  // Plastic strain increment of the J2 radial return: solves
  //   q_trial - 3 G dep = sigma_y(ep + dep, dep / dt, T)
  // by Newton's method safeguarded by bisection on [0, q_trial / 3G]. Returns 0 if elastic.
  // `hardening` (optional) receives d sigma_y / d ep at the solution; `cache` (optional)
  // memoises the yield test's static flow stress; `guess` (optional, > 0) is a first guess of
  // dep, used when it lies in the bracket.
  Real returnMapping(Real qTrial, Real ep, Real dt, Real T, Real& flowStress,
                     Real* hardening = nullptr, YieldCache* cache = nullptr,
                     Real guess = 0.0) const;
#if TLSPH_SIMD
  // returnMapping of four particles in lockstep (particle k's arguments and results at index k;
  // cache[k] may be null): the same iteration lane by lane, with the flow stress of the four
  // evaluated at once (FlowStress::evaluate4). A lane that has converged waits for the others.
  // Agrees with returnMapping within the return's tolerance: each stops within about 5e-7 dep
  // of the root, so the two within about 1e-6 dep (the vector law differs from the scalar
  // one in the last bits, which can move a lane's last step); the hardening is the slope at
  // the last iterate before the returned point, so it can differ by one step's change.
  void returnMapping4(const Real qTrial[4], const Real ep[4], Real dt, const Real T[4],
                      const Real guess[4], YieldCache* const cache[4], Real dep[4],
                      Real flowStress[4], Real hardening[4]) const;
#endif

 private:
  void start(MaterialPoint& state, Real J, Real dt, Real thermalRate,
             StressUpdateResult& r) const;
  void conclude(MaterialPoint& state, Real q, Real J, Real dep, Real flowStress, Real hardening,
                StressUpdateResult& r, Real& scale, Real& p) const;
  const MechanicalMaterial& m_;
};

}  // namespace tlsph
