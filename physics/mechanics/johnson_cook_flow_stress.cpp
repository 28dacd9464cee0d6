// Johnson-Cook flow stress (method.md §2):
//   sigma_y = (A + B ep^n) (1 + C ln(max(epdot/epdot0, 1))) (1 - Tstar^m),
//   Tstar = clamp((T - Tref)/(Tmelt - Tref), 0, 1).
#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cmath>

#include "physics/mechanics/flow_stress.hpp"

namespace tlsph {
namespace {

class JohnsonCookFlowStress : public FlowStress {
 public:
  static Schema schema() {
    Schema s("johnson-cook",
             "Johnson-Cook flow stress (A + B ep^n)(1 + C ln(max(epdot/epdot0, 1)))(1 - T*^m).");
    s.real("A", "Pa", "initial yield stress").positive();
    s.real("B", "Pa", "hardening modulus").nonNegative();
    s.real("n", "1", "hardening exponent").positive();
    s.real("C", "1", "strain-rate coefficient").defaultValue(0.0).nonNegative();
    s.real("reference_strain_rate", "1/s", "reference plastic strain rate epdot0")
        .defaultValue(1.0).positive();
    s.real("m", "1", "thermal softening exponent").defaultValue(1.0).positive();
    s.real("reference_temperature", "K", "temperature below which there is no softening")
        .defaultValue(293.15).nonNegative();
    s.real("melt_temperature", "K", "melting temperature (sigma_y = 0 there)").positive();
    return s;
  }

  explicit JohnsonCookFlowStress(const Input& in)
      : A_(in.real("A")), B_(in.real("B")), n_(in.real("n")), C_(in.real("C")),
        rate0_(in.real("reference_strain_rate")), m_(in.real("m")),
        Tref_(in.real("reference_temperature")), Tmelt_(in.real("melt_temperature")) {
    if (!(Tmelt_ > Tref_))
      in.fail("melt_temperature", std::to_string(Tmelt_),
              "a melt temperature above reference_temperature (" + std::to_string(Tref_) + " K)");
  }

  // B >= 0, n > 0 and C >= 0 (the schema's bounds): the strain term never falls with ep, and
  // the rate factor is 1 + C ln(max(1, .)) >= 1.
  bool neverSoftens() const override { return true; }
  Real meltTemperature() const override { return Tmelt_; }

  Value evaluate(Real ep, Real epdot, Real T) const override {
    // Strain term; its derivative B n ep^(n-1) is infinite at ep = 0 for n < 1: capping it at a
    // tiny strain keeps the Newton iteration of the return finite (it is bracketed anyway).
    const Real e = std::max(ep, 0.0);
    const Real epn = e > 0.0 ? std::pow(e, n_) : 0.0;
    const Real strain = A_ + B_ * epn;
    const Real dStrain = B_ * n_ * (e > 1e-12 ? epn / e : tinyStrainPower_);
    // Rate term.
    Real rate = 1.0, dRate = 0.0;
    if (C_ > 0.0 && epdot > rate0_) {
      rate = 1.0 + C_ * std::log(epdot / rate0_);
      dRate = C_ / epdot;
    }
    // Thermal term. The return mapping evaluates the law several times at one temperature: the
    // last factor is kept per thread (a pow is ~1/3 of the cost of an evaluation).
    // Keyed by a per-instance id, not the address: a new law may reuse a freed one's address.
    struct Memo {
      std::uint64_t owner;
      Real T, factor;
    };
    thread_local Memo memo{0, 0.0, 1.0};
    if (memo.owner != id_ || memo.T != T) {
      Real thermal = 1.0;
      if (T > Tref_) {
        const Real Tstar = std::min(1.0, (T - Tref_) / (Tmelt_ - Tref_));
        thermal = 1.0 - std::pow(Tstar, m_);
      }
      memo = Memo{id_, T, thermal};
    }
    const Real thermal = memo.factor;
    return Value{strain * rate * thermal, dStrain * rate * thermal, strain * dRate * thermal};
  }

#if TLSPH_SIMD
  // evaluate, lane by lane, with the powers as exp(n log x) of glibc's vector log and exp: one
  // 4-lane call costs about what one scalar pow does. The strain and rate factors differ from
  // evaluate's by a few ulp (the log's rounding times the exponent). The thermal factor
  // 1 - T*^m is -expm1(m log T*), accurate near melting, where evaluate's 1 - pow cancels:
  // there the two differ by about 1e-16 / (1 - T*^m) relative, evaluate's rounding. Where a
  // branch of evaluate is not taken its lanes are computed on a harmless stand-in (log 1) and
  // discarded by select.
  Value4 evaluate4(Lanes4 ep, Lanes4 epdot, Lanes4 T, int /*lanes*/) const override {
    const Lanes4 zero(0.0), one(1.0);
    const Lanes4 e = max(ep, zero);
    const Lanes4 positive = e > zero;
    const Lanes4 epn = positive & exp(Lanes4(n_) * log(select(positive, e, one)));
    const Lanes4 strain = Lanes4(A_) + Lanes4(B_) * epn;
    const Lanes4 tiny = Lanes4(1e-12);
    const Lanes4 dStrain =
        Lanes4(B_ * n_) * select(e > tiny, epn / select(e > tiny, e, one),
                                 Lanes4(tinyStrainPower_));
    Lanes4 rate = one, dRate = zero;
    if (C_ > 0.0) {
      const Lanes4 flowing = epdot > Lanes4(rate0_);
      rate = one + (flowing & (Lanes4(C_) * log(select(flowing, epdot / Lanes4(rate0_), one))));
      dRate = flowing & (Lanes4(C_) / select(flowing, epdot, one));
    }
    // The thermal factor, kept per thread as evaluate's: the return mapping evaluates a block
    // at one set of temperatures 2-5 times, and its log and expm1 are two of the five vector
    // calls (1.35 % of a Taylor run on one thread, the factor about half of it).
    struct alignas(32) Memo4 {
      Lanes4 T, factor;
      std::uint64_t owner;
    };
    thread_local Memo4 memo{Lanes4(0.0), Lanes4(1.0), 0};
    if (memo.owner != id_ || bits(memo.T == T) != 0xF) {  // a NaN lane never matches
      const Lanes4 hot = T > Lanes4(Tref_);
      const Lanes4 Tstar = min(one, (T - Lanes4(Tref_)) / Lanes4(Tmelt_ - Tref_));
      memo = Memo4{T, select(hot, -expm1(Lanes4(m_) * log(select(hot, Tstar, one))), one), id_};
    }
    const Lanes4 thermal = memo.factor;
    return Value4{strain * rate * thermal, dStrain * rate * thermal, strain * dRate * thermal};
  }
#endif

 private:
  static std::uint64_t nextId() {
    static std::atomic<std::uint64_t> counter{0};
    return ++counter;  // ids start at 1; 0 marks an empty memo
  }
  Real A_, B_, n_, C_, rate0_, m_, Tref_, Tmelt_;
  Real tinyStrainPower_ = std::pow(1e-12, n_ - 1.0);  // the capped ep^(n-1) of dStrain
  std::uint64_t id_ = nextId();
};

}  // namespace
TLSPH_REGISTER(FlowStressRegistry, JohnsonCookFlowStress, "johnson-cook")
}  // namespace tlsph
