#include "physics/mechanics/internal_force.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace tlsph {

InternalForce::InternalForce(const Body& body, HourglassControl hourglass,
                             ArtificialViscosity viscosity)
    : pairs_(UndirectedPairs::build(body.graph())),
      prefetch_(PrefetchSchedule::build(body.graph(), pairs_.first.data())),
      hourglass_(std::move(hourglass)),
      viscosity_(std::move(viscosity)) {}

// A row's work in the split: its pairs plus a fixed part (its own loads, the viscosity
// block's set-up, its accumulator slots). Measured on the Taylor impact, vectorised loop on
// 2 threads: a fixed part of 4 pairs balances the threads' busy time (1.73 / 1.73 s; 0: 1.76 /
// 1.70; equal row counts: 1.80 / 1.67). The general loop takes the same (not tuned there).
constexpr long long kRowWork = 4;

template <class Spill>
void InternalForce::splitRows(const NeighbourGraph& graph, int team,
                              std::vector<Spill>& spill) const {
  if (blocks_.team() == team && spill.size() == static_cast<std::size_t>(team)) return;
  if (blocks_.team() != team) blocks_ = RowBlocks::build(graph, pairs_, team, kRowWork);
  spill.resize(team);
  for (int o = 0; o < team; ++o) spill[o].resize(blocks_.spillTargets(o).size());
}

#if TLSPH_SIMD
// The shipped Taylor case's terms (stress and viscosity, no hourglass control), vectorised
// (framework/simd.hpp). Each row in two phases:
//  1. the viscosity coefficients, four pairs per instruction: positions and velocities of four
//     neighbours transposed into x, y, z lanes, so that |x_ij|^2, v_ij . x_ij, the square root
//     and the division are one instruction for the four;
//  2. the forces, one pair at a time with 3-vectors in registers: (V_j B_i + V_i B_j) g_ij as
//     six FMAs of matrix columns (for a body of one volume V, (B_i + B_j) g_ij as three
//     additions, scaled by V when the accumulators are read out), the viscous force as
//     coefficient times x_ij, both added to the padded accumulators: the shared ones within
//     the thread's rows, its spill past them (internal_force.hpp).
void InternalForce::computeStressAndViscosity(const Body& body, const ForceState& s,
                                              ParticleForces& out, ThreadBusy* busy) const {
  const NeighbourGraph& graph = body.graph();
  const CorrectedGradient& cg = body.gradient();
  const std::vector<Real>& V = body.V();
  const Index n = static_cast<Index>(body.size());
  const int threads = omp_get_max_threads();
  if (shared_.stress.size() != static_cast<std::size_t>(n)) shared_.resize(n);
  if (rowCoefficients_.size() != static_cast<std::size_t>(threads)) {
    Offset longest = 0;
    for (Index i = 0; i < n; ++i) longest = std::max(longest, graph.end(i) - pairs_.first[i]);
    rowCoefficients_.assign(threads, std::vector<Real>(static_cast<std::size_t>(longest)));
  }
  if (out.total.size() != static_cast<std::size_t>(n)) out.resize(n);
  const bool uniform = body.uniformVolume() > 0.0;
  const __m256d Vu = _mm256_set1_pd(body.uniformVolume());
  // Viscosity without its quadratic term, and of one k = -alpha h m^2 for a body of one mass.
  const bool linear = viscosity_.linear(), oneMass = s.uniformMass > 0.0;
  const __m256d kCommon =
      _mm256_set1_pd(viscosity_.linearFactor() * s.uniformMass * s.uniformMass);

#pragma omp parallel num_threads(threads)
  {
    const int t = omp_get_thread_num(), team = omp_get_num_threads();
#pragma omp single
    splitRows(graph, team, paddedSpill_);
    // implicit barrier: the split is complete
    std::optional<ThreadBusy::Scope> timed;
    if (busy) timed.emplace(*busy);
    const Index r0 = blocks_.begin(t), r1 = blocks_.end(t);
    PaddedForces& spill = paddedSpill_[t];
    // Zeroed before the restrict pointers below are taken: every later access goes through them.
    std::fill(shared_.stress.begin() + r0, shared_.stress.begin() + r1, Vec4Slot{});
    std::fill(shared_.viscous.begin() + r0, shared_.viscous.begin() + r1, Vec4Slot{});
    std::fill(spill.stress.begin(), spill.stress.end(), Vec4Slot{});
    std::fill(spill.viscous.begin(), spill.viscous.end(), Vec4Slot{});
    Vec4Slot* __restrict fs = shared_.stress.data();
    Vec4Slot* __restrict fv = shared_.viscous.data();
    Vec4Slot* __restrict ss = spill.stress.data();
    Vec4Slot* __restrict sv = spill.viscous.data();
    Real* __restrict coef = rowCoefficients_[t].data();
    // Raw pointers: through the vectors' references the compiler reloads their data pointers
    // after every store to the accumulators. (The gradients come through withGradients' view
    // below, whose pointers are locals of the loop.)
    const Vec3* __restrict x = s.x.data();
    const Mat3* __restrict B = s.B.data();
    const Index* __restrict nb = graph.neighbours.data();
    const Real* __restrict Vp = V.data();
    const Vec3* __restrict v = s.v.data();
    const Real *__restrict rhoP = s.rho.data(), *__restrict cP = s.c.data(),
               *__restrict mP = s.mass.data();
    auto subtract = [](Vec4Slot& slot, __m256d a) {
      _mm256_store_pd(slot.v, _mm256_sub_pd(_mm256_load_pd(slot.v), a));
    };
    auto add = [](Vec4Slot& slot, __m256d a) {
      _mm256_store_pd(slot.v, _mm256_add_pd(_mm256_load_pd(slot.v), a));
    };
    // The rows, for the form of the gradients the body has (corrected_gradient.hpp) and
    // whether its volumes are one.
    auto rows = [&](const auto& grad, auto uniformTag) {
      constexpr bool kUniform = decltype(uniformTag)::value;
      Offset spilled = 0;  // the thread's pairs so far that reach past its rows
      for (Index i = r0; i < r1; ++i) {
        const Offset k0 = pairs_.first[i], k1 = graph.end(i), p0 = pairs_.index[i];
        // What the rows `lead` ahead will read of particles that are likely not in the cache
        // (framework/prefetch_schedule.hpp): x, v, c, rho, B (V and m where they differ) and
        // the two shared accumulator slots, which the row will write (in the thread's rows
        // only: asking for another thread's lines to write would take them from its core).
        for (Offset q = prefetch_.begin(i); q < prefetch_.end(i); ++q) {
          const Index j = prefetch_.particles[q];
          prefetchObject(x[j]), prefetchObject(v[j]), prefetchObject(cP[j]);
          prefetchObject(rhoP[j]), prefetchObject(B[j]);
          if constexpr (!kUniform) prefetchObject(Vp[j]);
          if (!oneMass) prefetchObject(mP[j]);
          if (j < r1) prefetchObject(fs[j], true), prefetchObject(fv[j], true);
        }
        const __m256d xi = simd::load3(s.x[i].data()), vi = simd::load3(s.v[i].data());
        // Phase 1: four pairs at a time, then the rest of the row one by one.
        Offset k = k0;
        {
          const __m256d mi = _mm256_set1_pd(s.mass[i]), ci = _mm256_set1_pd(s.c[i]),
                        rhoi = _mm256_set1_pd(s.rho[i]), half = _mm256_set1_pd(0.5),
                        ki = _mm256_mul_pd(_mm256_set1_pd(viscosity_.linearFactor()), mi);
          for (; k + 4 <= k1; k += 4) {
            const Index* J = nb + k;
            __m256d d[3], w[3];
            simd::transpose3(_mm256_sub_pd(xi, simd::load3(x[J[0]].data())),
                             _mm256_sub_pd(xi, simd::load3(x[J[1]].data())),
                             _mm256_sub_pd(xi, simd::load3(x[J[2]].data())),
                             _mm256_sub_pd(xi, simd::load3(x[J[3]].data())), d);
            simd::transpose3(_mm256_sub_pd(vi, simd::load3(v[J[0]].data())),
                             _mm256_sub_pd(vi, simd::load3(v[J[1]].data())),
                             _mm256_sub_pd(vi, simd::load3(v[J[2]].data())),
                             _mm256_sub_pd(vi, simd::load3(v[J[3]].data())), w);
            const __m256d r2 =
                simd::fma(d[2], d[2], simd::fma(d[1], d[1], _mm256_mul_pd(d[0], d[0])));
            const __m256d dot =
                simd::fma(d[2], w[2], simd::fma(d[1], w[1], _mm256_mul_pd(d[0], w[0])));
            auto gather = [J](const Real* __restrict a) {
              return _mm256_set_pd(a[J[3]], a[J[2]], a[J[1]], a[J[0]]);
            };
            const __m256d rhoSum = _mm256_add_pd(rhoi, gather(rhoP));
            const __m256d cSum = _mm256_add_pd(ci, gather(cP));
            __m256d pc;
            if (linear) {
              const __m256d kij = oneMass ? kCommon : _mm256_mul_pd(ki, gather(mP));
              pc = viscosity_.linearPairCoefficients(p0 + (k - k0), kij, dot, r2, cSum, rhoSum);
            } else {
              pc = viscosity_.pairCoefficients(p0 + (k - k0), _mm256_mul_pd(mi, gather(mP)), dot,
                                               r2, _mm256_mul_pd(half, cSum),
                                               _mm256_mul_pd(half, rhoSum));
            }
            _mm256_storeu_pd(coef + (k - k0), pc);
          }
        }
        for (; k < k1; ++k) {
          const Index j = graph.neighbours[k];
          const Vec3 xij = s.x[i] - s.x[j];
          const Real r2 = xij.squaredNorm(), r = std::sqrt(r2);
          const Real rho = 0.5 * (s.rho[i] + s.rho[j]);
          const Real den = viscosity_.denominator(r2, r, rho);
          coef[k - k0] = r2 > 0.0 ? viscosity_.pairCoefficient(p0 + (k - k0), s.mass[i], s.mass[j],
                                                               xij, s.v[i] - s.v[j],
                                                               0.5 * (s.c[i] + s.c[j]), rho, r,
                                                               1.0 / den)
                                  : 0.0;
        }
        // Phase 2: the columns of V_j B_i + V_i B_j, then their product with g_ij. A body of
        // one volume V sums (B_i + B_j) g_ij and the read-out below scales it by V: four
        // instructions per pair less.
        const Real* Bi = B[i].data();
        const __m256d bi0 = simd::load3(Bi), bi1 = simd::load3(Bi + 3), bi2 = simd::load3(Bi + 6);
        const __m256d Vi = _mm256_set1_pd(Vp[i]);
        __m256d si = _mm256_setzero_pd(), ai = si;
        // Pair (i, j) at q, applied to the slots of j: shared or in the spill. Inlined, as the
        // general loop's pair (below).
        auto pair = [&](Offset q, Index j, Vec4Slot& stressJ, Vec4Slot& viscousJ)
                        __attribute__((always_inline)) {
          const Real* Bj = B[j].data();
          // Columns 0 and 1 of B_j by plain loads, whose lane 3 is the next column's first entry
          // (inside the matrix; it only reaches the accumulators' padding lane), instead of
          // masked loads: force pass 1.33 -> 1.09 ms (bench_pair_loops, best of 12), same bits.
          __m256d m0, m1, m2;
          if constexpr (kUniform) {
            m0 = _mm256_add_pd(bi0, _mm256_loadu_pd(Bj));
            m1 = _mm256_add_pd(bi1, _mm256_loadu_pd(Bj + 3));
            m2 = _mm256_add_pd(bi2, simd::load3(Bj + 6));
          } else {
            const __m256d Vj = _mm256_set1_pd(Vp[j]);
            m0 = simd::fma(Vi, _mm256_loadu_pd(Bj), _mm256_mul_pd(Vj, bi0));
            m1 = simd::fma(Vi, _mm256_loadu_pd(Bj + 3), _mm256_mul_pd(Vj, bi1));
            m2 = simd::fma(Vi, simd::load3(Bj + 6), _mm256_mul_pd(Vj, bi2));
          }
          const __m256d f =
              simd::fma(m2, _mm256_set1_pd(grad.component(q, 2)),
                        simd::fma(m1, _mm256_set1_pd(grad.component(q, 1)),
                                  _mm256_mul_pd(m0, _mm256_set1_pd(grad.component(q, 0)))));
          si = _mm256_add_pd(si, f);
          subtract(stressJ, f);
          const __m256d a = _mm256_mul_pd(_mm256_set1_pd(coef[q - k0]),
                                          _mm256_sub_pd(xi, simd::load3(x[j].data())));
          ai = _mm256_add_pd(ai, a);
          subtract(viscousJ, a);
        };
        blocks_.forEachPairOfRow(
            t, nb, k0, k1, spilled, [&](Offset q) { pair(q, nb[q], fs[nb[q]], fv[nb[q]]); },
            [&](Offset q, Index c) { pair(q, nb[q], ss[c], sv[c]); });
        add(fs[i], si);
        add(fv[i], ai);
      }
    };
    cg.withGradients([&](const auto& grad) {
      if (uniform)
        rows(grad, std::true_type{});
      else
        rows(grad, std::false_type{});
    });
    timed.reset();
#pragma omp barrier  // every accumulator is complete

    // The spills of the earlier threads that fall in this thread's rows, in thread order, then
    // the rows read out.
    blocks_.forEachSpillInto(t, [&](int o, std::size_t c, Index j) {
      add(fs[j], _mm256_load_pd(paddedSpill_[o].stress[c].v));
      add(fv[j], _mm256_load_pd(paddedSpill_[o].viscous[c].v));
    });
    for (Index i = r0; i < r1; ++i) {
      const __m256d st = _mm256_load_pd(fs[i].v), a = _mm256_load_pd(fv[i].v);
      simd::store3(out.viscous[i].data(), a);
      simd::store3(out.total[i].data(), uniform ? simd::fma(Vu, st, a) : _mm256_add_pd(st, a));
    }  // out.hourglass stays as resize() left it, zero: this loop has no hourglass term
  }
}
#endif

void InternalForce::compute(const Body& body, const ForceState& s, ParticleForces& out,
                            ThreadBusy* busy) const {
  // The pairs, the split and the spills index the constructor's body: another would read and
  // write out of bounds.
  if (body.size() != pairs_.first.size())
    throw std::invalid_argument("InternalForce::compute: body '" + body.name() + "' has " +
                                std::to_string(body.size()) + " particles; this force pass " +
                                "was built for a body of " + std::to_string(pairs_.first.size()));
  const NeighbourGraph& graph = body.graph();
  const CorrectedGradient& cg = body.gradient();
  const std::vector<Vec3>& X = body.X();
  const std::vector<Real>& V = body.V();
  const Index n = static_cast<Index>(body.size());
  const bool hg = hourglass_.active(), av = viscosity_.active();
  const int threads = omp_get_max_threads();
#if TLSPH_SIMD
  if (av && !hg) return computeStressAndViscosity(body, s, out, busy);
#endif
  if (out.total.size() != static_cast<std::size_t>(n)) out.resize(n);

#pragma omp parallel num_threads(threads)
  {
    const int t = omp_get_thread_num(), team = omp_get_num_threads();  // team <= threads
#pragma omp single
    splitRows(graph, team, spill_);
    // implicit barrier: the split is complete
    std::optional<ThreadBusy::Scope> timed;
    if (busy) timed.emplace(*busy);
    const Index r0 = blocks_.begin(t), r1 = blocks_.end(t);
    ParticleForces& spill = spill_[t];
    std::fill(out.total.begin() + r0, out.total.begin() + r1, Vec3::Zero());
    std::fill(out.hourglass.begin() + r0, out.hourglass.begin() + r1, Vec3::Zero());
    std::fill(out.viscous.begin() + r0, out.viscous.begin() + r1, Vec3::Zero());
    for (std::vector<Vec3>* a : {&spill.total, &spill.hourglass, &spill.viscous})
      std::fill(a->begin(), a->end(), Vec3::Zero());
    Vec3* __restrict fs = out.total.data();  // stress part until the read-out below
    Vec3* __restrict fh = out.hourglass.data();
    Vec3* __restrict fv = out.viscous.data();
    Offset spilled = 0;  // the thread's pairs so far that reach past its rows
    for (Index i = r0; i < r1; ++i) {
      Vec3 si = Vec3::Zero(), hi = Vec3::Zero(), vi_ = Vec3::Zero();
      const Vec3 Xi = X[i], xi = s.x[i], vi = s.v[i];
      const Mat3 Bi = s.B[i], Fi = s.F[i];
      const Real Vi = V[i];
      // Pair (i, j) applied to slot d of the arrays S, H, A: the shared ones (d = j) or the
      // spill. Called from two loops, GCC would not inline it (the hourglass case 20 % slower
      // on one thread): always_inline.
      auto pair = [&](Offset k, Offset p, Index j, Vec3* __restrict S, Vec3* __restrict H,
                      Vec3* __restrict A, Index d) __attribute__((always_inline)) {
        const Vec3 gk = cg.g(k);
        const Vec3 f = V[j] * (Bi * gk) + Vi * (s.B[j] * gk);
        si += f;
        S[d] -= f;
        if (!(hg || av)) return;
        // One division for both central terms: R = 1 / (r2 den), so 1 / r2 = R den and
        // 1 / den = R r2.
        const Vec3 xij = s.x[j] - xi;
        const Real r2 = xij.squaredNorm(), r = std::sqrt(r2);
        const Real rho = 0.5 * (s.rho[i] + s.rho[j]);
        const Real den = av ? viscosity_.denominator(r2, r, rho) : 1.0;
        const Real R = r2 > 0.0 ? 1.0 / (r2 * den) : 0.0;
        if (hg) {
          const Vec3 h = hourglass_.pairForce(p, Fi, s.F[j], X[j] - Xi, xij,
                                              0.5 * (s.hourglassModulus[i] + s.hourglassModulus[j]),
                                              R * den);
          hi += h;
          H[d] -= h;
        }
        if (av) {
          const Vec3 a = viscosity_.pairForce(p, s.mass[i], s.mass[j], -xij, vi - s.v[j],
                                              0.5 * (s.c[i] + s.c[j]), rho, r, R * r2);
          vi_ += a;
          A[d] -= a;
        }
      };
      const Index* nb = graph.neighbours.data();
      const Offset k0 = pairs_.first[i], p0 = pairs_.index[i];
      blocks_.forEachPairOfRow(
          t, nb, k0, graph.end(i), spilled,
          [&](Offset k) { pair(k, p0 + (k - k0), nb[k], fs, fh, fv, nb[k]); },
          [&](Offset k, Index c) {
            pair(k, p0 + (k - k0), nb[k], spill.total.data(), spill.hourglass.data(),
                 spill.viscous.data(), c);
          });
      fs[i] += si;
      fh[i] += hi;
      fv[i] += vi_;
    }
    timed.reset();
#pragma omp barrier  // every accumulator is complete

    // The spills of the earlier threads that fall in this thread's rows, in thread order, then
    // the rows read out.
    blocks_.forEachSpillInto(t, [&](int o, std::size_t c, Index j) {
      fs[j] += spill_[o].total[c];
      fh[j] += spill_[o].hourglass[c];
      fv[j] += spill_[o].viscous[c];
    });
    for (Index i = r0; i < r1; ++i) fs[i] = fs[i] + fh[i] + fv[i];
  }
}

}  // namespace tlsph
