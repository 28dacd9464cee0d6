#pragma once
// Four-lane double vectors for the mechanics pair loops, when the build machine has AVX2 and
// FMA (TLSPH_SIMD is then 1; the loops keep a scalar form for other machines). A Vec3 of an
// array of Vec3 sits in the low three lanes; it is read with a masked load, which never touches
// the masked lane's memory, so the last element of an array is read safely and nothing needs
// padding. Results go back as a 2-lane and a 1-lane store (store3), or with an aligned store into
// the padded accumulators of Vec4Array.
//
// Why: Eigen evaluates the 3-vector and 3x3 products of the pair loops lane by lane (a Vector3d
// fills half an SSE register), so the pair loops were FMA-bound on scalar code (bench/README.md).
#include <cstddef>
#include <vector>

#include "framework/types.hpp"

#if defined(__AVX2__) && defined(__FMA__)
#define TLSPH_SIMD 1
#include <immintrin.h>
#else
#define TLSPH_SIMD 0
#endif

namespace tlsph {

// Per-particle 4-double slots (the fourth lane is padding), 32-byte aligned, for accumulators
// that a pair loop reads and writes at random rows j: one aligned load and store per update.
struct alignas(32) Vec4Slot {
  double v[4];
};
using Vec4Array = std::vector<Vec4Slot>;  // std::vector honours over-alignment since C++17

#if TLSPH_SIMD
namespace simd {

inline __m256i lanes3() { return _mm256_set_epi64x(0, -1, -1, -1); }
// x, y, z of a Vec3 (or of a matrix column) into lanes 0-2; lane 3 is zero.
inline __m256d load3(const double* p) { return _mm256_maskload_pd(p, lanes3()); }
// Two plain stores, not vmaskmovpd: that one is microcoded on AMD cores, and a later load of
// what it wrote is not forwarded from it (the deformation gradient's epilogue reads its columns
// straight back into the product with L^{-T}).
inline void store3(double* p, __m256d a) {
  _mm_storeu_pd(p, _mm256_castpd256_pd128(a));
  _mm_store_sd(p + 2, _mm256_extractf128_pd(a, 1));
}
inline __m256d fma(__m256d a, __m256d b, __m256d c) { return _mm256_fmadd_pd(a, b, c); }

// Rows 0-2 of the transpose of the 4x4 matrix whose rows are a, b, c, d: out[0] holds the
// lanes 0 of a, b, c, d, out[1] their lanes 1, out[2] their lanes 2.
inline void transpose3(__m256d a, __m256d b, __m256d c, __m256d d, __m256d out[3]) {
  const __m256d ab0 = _mm256_unpacklo_pd(a, b), ab1 = _mm256_unpackhi_pd(a, b);
  const __m256d cd0 = _mm256_unpacklo_pd(c, d), cd1 = _mm256_unpackhi_pd(c, d);
  out[0] = _mm256_permute2f128_pd(ab0, cd0, 0x20);
  out[1] = _mm256_permute2f128_pd(ab1, cd1, 0x20);
  out[2] = _mm256_permute2f128_pd(ab0, cd0, 0x31);
}

}  // namespace simd
#endif

}  // namespace tlsph
