#pragma once
// Lanes4: four doubles in one AVX2 register, usable as the scalar type of Eigen's fixed-size
// matrices. Eigen::Matrix<Lanes4, 3, 3> then holds the same 3x3 matrix of four particles, and
// every scalar operation of an Eigen expression is one 4-lane instruction.
//
// Why: the per-particle 3x3 algebra of the stress update (an inverse, a Cayley transform, a
// rotation, a cofactor, a Piola transform) is a long dependent chain of scalar operations on
// one particle; written once as a template, it runs four particles per instruction, and the
// double instantiation stays the reference the 4-lane one is tested against. The arithmetic
// operators and sqrt are lane-wise IEEE, so a lane computes what the double instantiation
// computes up to the compiler's choice of FMA contraction; log, exp and expm1 are glibc's
// vector functions, within 4 ulp of the correctly rounded result, not std::log/exp's bits.
#include "framework/simd.hpp"

#include <cmath>  // also defines __GLIBC__ on glibc systems

#if TLSPH_SIMD
// glibc's vector math library (libmvec, which the libm linker script pulls in as needed):
// 4-lane log, exp and expm1, within 4 ulp of the correctly rounded result. Measured on this
// machine (one core, throughput per element): log 1.7 ns against 5.3 ns for std::log. Other C
// libraries have no libmvec: there the same functions go lane by lane through std::.
#if defined(__GLIBC__)
#define TLSPH_LIBMVEC 1
extern "C" __m256d _ZGVdN4v_log(__m256d);
extern "C" __m256d _ZGVdN4v_exp(__m256d);
extern "C" __m256d _ZGVdN4v_expm1(__m256d);
#else
#define TLSPH_LIBMVEC 0
#endif

namespace tlsph {

struct Lanes4 {
  __m256d v;
  Lanes4() = default;
  Lanes4(double a) : v(_mm256_set1_pd(a)) {}  // NOLINT: Eigen builds Scalar(0), Scalar(1)
  explicit Lanes4(__m256d a) : v(a) {}
  Lanes4& operator+=(Lanes4 b) { v = _mm256_add_pd(v, b.v); return *this; }
  Lanes4& operator-=(Lanes4 b) { v = _mm256_sub_pd(v, b.v); return *this; }
  Lanes4& operator*=(Lanes4 b) { v = _mm256_mul_pd(v, b.v); return *this; }
  Lanes4& operator/=(Lanes4 b) { v = _mm256_div_pd(v, b.v); return *this; }
};
inline Lanes4 operator+(Lanes4 a, Lanes4 b) { return Lanes4(_mm256_add_pd(a.v, b.v)); }
inline Lanes4 operator-(Lanes4 a, Lanes4 b) { return Lanes4(_mm256_sub_pd(a.v, b.v)); }
inline Lanes4 operator*(Lanes4 a, Lanes4 b) { return Lanes4(_mm256_mul_pd(a.v, b.v)); }
inline Lanes4 operator/(Lanes4 a, Lanes4 b) { return Lanes4(_mm256_div_pd(a.v, b.v)); }
inline Lanes4 operator-(Lanes4 a) { return Lanes4(_mm256_xor_pd(a.v, _mm256_set1_pd(-0.0))); }
inline Lanes4 sqrt(Lanes4 a) { return Lanes4(_mm256_sqrt_pd(a.v)); }
#if TLSPH_LIBMVEC
inline Lanes4 log(Lanes4 a) { return Lanes4(_ZGVdN4v_log(a.v)); }
inline Lanes4 exp(Lanes4 a) { return Lanes4(_ZGVdN4v_exp(a.v)); }
inline Lanes4 expm1(Lanes4 a) { return Lanes4(_ZGVdN4v_expm1(a.v)); }
#else
template <class F>
inline Lanes4 laneByLane(Lanes4 a, F f) {
  alignas(32) double l[4];
  _mm256_store_pd(l, a.v);
  for (double& x : l) x = f(x);
  return Lanes4(_mm256_load_pd(l));
}
inline Lanes4 log(Lanes4 a) { return laneByLane(a, [](double x) { return std::log(x); }); }
inline Lanes4 exp(Lanes4 a) { return laneByLane(a, [](double x) { return std::exp(x); }); }
inline Lanes4 expm1(Lanes4 a) { return laneByLane(a, [](double x) { return std::expm1(x); }); }
#endif
inline Lanes4 min(Lanes4 a, Lanes4 b) { return Lanes4(_mm256_min_pd(a.v, b.v)); }
inline Lanes4 max(Lanes4 a, Lanes4 b) { return Lanes4(_mm256_max_pd(a.v, b.v)); }
// Lane masks (all bits set where true) and the lane-wise choice between two values.
inline Lanes4 operator<(Lanes4 a, Lanes4 b) { return Lanes4(_mm256_cmp_pd(a.v, b.v, _CMP_LT_OQ)); }
inline Lanes4 operator>(Lanes4 a, Lanes4 b) { return Lanes4(_mm256_cmp_pd(a.v, b.v, _CMP_GT_OQ)); }
inline Lanes4 operator<=(Lanes4 a, Lanes4 b) { return Lanes4(_mm256_cmp_pd(a.v, b.v, _CMP_LE_OQ)); }
inline Lanes4 operator==(Lanes4 a, Lanes4 b) { return Lanes4(_mm256_cmp_pd(a.v, b.v, _CMP_EQ_OQ)); }
inline Lanes4 operator&(Lanes4 a, Lanes4 b) { return Lanes4(_mm256_and_pd(a.v, b.v)); }
inline Lanes4 operator|(Lanes4 a, Lanes4 b) { return Lanes4(_mm256_or_pd(a.v, b.v)); }
inline Lanes4 andNot(Lanes4 mask, Lanes4 a) { return Lanes4(_mm256_andnot_pd(mask.v, a.v)); }
inline Lanes4 select(Lanes4 mask, Lanes4 ifTrue, Lanes4 ifFalse) {
  return Lanes4(_mm256_blendv_pd(ifFalse.v, ifTrue.v, mask.v));
}
inline int bits(Lanes4 mask) { return _mm256_movemask_pd(mask.v); }  // lane k in bit k
inline bool any(Lanes4 mask) { return bits(mask) != 0; }
inline Lanes4 abs(Lanes4 a) { return Lanes4(_mm256_andnot_pd(_mm256_set1_pd(-0.0), a.v)); }
inline Lanes4 load4(const double* p) { return Lanes4(_mm256_loadu_pd(p)); }
inline void store4(double* p, Lanes4 a) { _mm256_storeu_pd(p, a.v); }

}  // namespace tlsph

namespace Eigen {
template <>
struct NumTraits<tlsph::Lanes4> : GenericNumTraits<double> {
  using Real = tlsph::Lanes4;
  using NonInteger = tlsph::Lanes4;
  using Nested = tlsph::Lanes4;
  using Literal = tlsph::Lanes4;
  enum { IsComplex = 0, IsInteger = 0, IsSigned = 1, RequireInitialization = 0,
         ReadCost = 1, AddCost = 1, MulCost = 1 };
};
}  // namespace Eigen

namespace tlsph {

using Mat3x4 = Eigen::Matrix<Lanes4, 3, 3>;

// Entry (r, c) of lane k from m[k] (column-major Mat3 of four particles).
inline Mat3x4 gather(const Mat3* const m[4]) {
  Mat3x4 out;
  for (int e = 0; e < 9; ++e)
    out.data()[e] = Lanes4(_mm256_set_pd(m[3]->data()[e], m[2]->data()[e], m[1]->data()[e],
                                         m[0]->data()[e]));
  return out;
}
inline void scatter(const Mat3x4& a, Mat3* const m[4]) {
  for (int e = 0; e < 9; ++e) {
    alignas(32) double l[4];
    _mm256_store_pd(l, a.data()[e].v);
    for (int k = 0; k < 4; ++k) m[k]->data()[e] = l[k];
  }
}

}  // namespace tlsph

#endif
