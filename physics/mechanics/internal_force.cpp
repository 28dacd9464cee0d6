#include "physics/mechanics/internal_force.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <type_traits>

namespace tlsph {

InternalForce::InternalForce(const Body& body, HourglassControl hourglass,
                             ArtificialViscosity viscosity)
    : pairs_(UndirectedPairs::build(body.graph())),
      prefetch_(PrefetchSchedule::build(body.graph(), pairs_.first.data())),
      hourglass_(std::move(hourglass)),
      viscosity_(std::move(viscosity)) {}

#if TLSPH_SIMD
// The shipped Taylor case's terms (stress and viscosity, no hourglass control), vectorised
// (framework/simd.hpp). Each row in two phases:
//  1. the viscosity coefficients, four pairs per instruction: positions and velocities of four
//     neighbours transposed into x, y, z lanes, so that |x_ij|^2, v_ij . x_ij, the square root
//     and the division are one instruction for the four;
//  2. the forces, one pair at a time with 3-vectors in registers: (V_j B_i + V_i B_j) g_ij as
//     six FMAs of matrix columns (for a body of one volume V, (B_i + B_j) g_ij as three
//     additions, scaled by V in the sum over the threads), the viscous force as coefficient
//     times x_ij, both added to the thread's padded accumulators.
void InternalForce::computeStressAndViscosity(const Body& body, const ForceState& s,
                                              ParticleForces& out, ThreadBusy* busy) const {
  const NeighbourGraph& graph = body.graph();
  const CorrectedGradient& cg = body.gradient();
  const std::vector<Real>& V = body.V();
  const Index n = static_cast<Index>(body.size());
  const int threads = omp_get_max_threads();
  if (padded_.size() != static_cast<std::size_t>(threads) ||
      padded_[0].stress.size() != static_cast<std::size_t>(n)) {
    padded_.resize(threads);
    for (PaddedForces& f : padded_) f.stress.resize(n), f.viscous.resize(n);
  }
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
    // Thread t takes the rows [r0, r1) and, a pair (i, j) being stored in the row of i < j,
    // writes only the particles r0 .. reach[t]: only those slots of its accumulators are
    // zeroed and summed. With T threads that is about (T + 1) / 2 arrays of slots, not T.
#pragma omp single
    if (rowBegin_.size() != static_cast<std::size_t>(team) + 1) {
      rowBegin_.resize(team + 1);
      reach_.resize(team);
      // Contiguous blocks of about equal work: a row costs its pairs plus a fixed part
      // (its own loads, the viscosity block's set-up, its accumulator slots). Measured on
      // the Taylor impact (2 threads): a fixed part of 4 pairs balances the threads' busy
      // time (1.73 / 1.73 s; 0: 1.76 / 1.70; equal row counts: 1.80 / 1.67). A row goes to
      // the block where most of its work falls.
      constexpr long long kPerRow = 4;
      auto work = [&](Index r) { return kPerRow + (graph.end(r) - pairs_.first[r]); };
      long long total = 0;
      for (Index r = 0; r < n; ++r) total += work(r);
      rowBegin_[0] = 0;
      long long done = 0;
      Index row = 0;
      for (int o = 1; o < team; ++o) {
        const long long target = total * o / team;
        while (row < n && 2 * done + work(row) <= 2 * target) done += work(row++);
        rowBegin_[o] = row;
      }
      rowBegin_[team] = n;
      for (int o = 0; o < team; ++o) {
        Index last = rowBegin_[o + 1] - 1;
        for (Index i = rowBegin_[o]; i < rowBegin_[o + 1]; ++i)
          if (graph.end(i) > pairs_.first[i])  // a row is sorted: its last neighbour is largest
            last = std::max(last, graph.neighbours[graph.end(i) - 1]);
        reach_[o] = last;
      }
    }  // implicit barrier: the split is complete
    std::optional<ThreadBusy::Scope> timed;
    if (busy) timed.emplace(*busy);
    const Index r0 = rowBegin_[t], r1 = rowBegin_[t + 1];
    Vec4Slot* __restrict fs = padded_[t].stress.data();
    Vec4Slot* __restrict fv = padded_[t].viscous.data();
    std::fill(fs + r0, fs + reach_[t] + 1, Vec4Slot{});
    std::fill(fv + r0, fv + reach_[t] + 1, Vec4Slot{});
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
      for (Index i = r0; i < r1; ++i) {
        const Offset k0 = pairs_.first[i], k1 = graph.end(i), p0 = pairs_.index[i];
        // What the rows `lead` ahead will read of particles that are likely not in the cache
        // (framework/prefetch_schedule.hpp): x, v, c, rho, B (V and m where they differ) and
        // the thread's two accumulator slots, which the row will write.
        for (Offset q = prefetch_.begin(i); q < prefetch_.end(i); ++q) {
          const Index j = prefetch_.particles[q];
          prefetchObject(x[j]), prefetchObject(v[j]), prefetchObject(cP[j]);
          prefetchObject(rhoP[j]), prefetchObject(B[j]);
          if constexpr (!kUniform) prefetchObject(Vp[j]);
          if (!oneMass) prefetchObject(mP[j]);
          prefetchObject(fs[j], true), prefetchObject(fv[j], true);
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
        // one volume V sums (B_i + B_j) g_ij and the sum below scales it by V: four
        // instructions per pair less.
        const Real* Bi = B[i].data();
        const __m256d bi0 = simd::load3(Bi), bi1 = simd::load3(Bi + 3), bi2 = simd::load3(Bi + 6);
        const __m256d Vi = _mm256_set1_pd(Vp[i]);
        __m256d si = _mm256_setzero_pd(), ai = si;
        for (k = k0; k < k1; ++k) {
          const Index j = nb[k];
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
              simd::fma(m2, _mm256_set1_pd(grad.component(k, 2)),
                        simd::fma(m1, _mm256_set1_pd(grad.component(k, 1)),
                                  _mm256_mul_pd(m0, _mm256_set1_pd(grad.component(k, 0)))));
          si = _mm256_add_pd(si, f);
          subtract(fs[j], f);
          const __m256d a = _mm256_mul_pd(_mm256_set1_pd(coef[k - k0]),
                                          _mm256_sub_pd(xi, simd::load3(x[j].data())));
          ai = _mm256_add_pd(ai, a);
          subtract(fv[j], a);
        }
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

#pragma omp for schedule(static)
    for (Index i = 0; i < n; ++i) {
      __m256d st = _mm256_setzero_pd(), a = st;
      for (int o = 0; o < team && rowBegin_[o] <= i; ++o) {
        if (i > reach_[o]) continue;
        st = _mm256_add_pd(st, _mm256_load_pd(padded_[o].stress[i].v));
        a = _mm256_add_pd(a, _mm256_load_pd(padded_[o].viscous[i].v));
      }
      simd::store3(out.viscous[i].data(), a);
      simd::store3(out.total[i].data(), uniform ? simd::fma(Vu, st, a) : _mm256_add_pd(st, a));
    }  // out.hourglass stays as resize() left it, zero: this loop has no hourglass term
  }
}
#endif

void InternalForce::compute(const Body& body, const ForceState& s, ParticleForces& out,
                            ThreadBusy* busy) const {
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
  if (scratch_.size() != static_cast<std::size_t>(threads - 1) ||
      (threads > 1 && scratch_[0].total.size() != static_cast<std::size_t>(n))) {
    scratch_.resize(threads - 1);
    for (ParticleForces& f : scratch_) f.resize(n);
  }
  if (out.total.size() != static_cast<std::size_t>(n)) out.resize(n);

#pragma omp parallel num_threads(threads)
  {
    const int t = omp_get_thread_num(), team = omp_get_num_threads();  // team <= threads
    std::optional<ThreadBusy::Scope> timed;
    if (busy) timed.emplace(*busy);
    ParticleForces& acc = t == 0 ? out : scratch_[t - 1];
    std::fill(acc.total.begin(), acc.total.end(), Vec3::Zero());
    std::fill(acc.hourglass.begin(), acc.hourglass.end(), Vec3::Zero());
    std::fill(acc.viscous.begin(), acc.viscous.end(), Vec3::Zero());
    Vec3* __restrict fs = acc.total.data();  // stress part until the sum below
    Vec3* __restrict fh = acc.hourglass.data();
    Vec3* __restrict fv = acc.viscous.data();
#pragma omp for schedule(static) nowait
    for (Index i = 0; i < n; ++i) {
      Vec3 si = Vec3::Zero(), hi = Vec3::Zero(), vi_ = Vec3::Zero();
      const Vec3 Xi = X[i], xi = s.x[i], vi = s.v[i];
      const Mat3 Bi = s.B[i], Fi = s.F[i];
      const Real Vi = V[i];
      for (Offset k = pairs_.first[i], p = pairs_.index[i]; k < graph.end(i); ++k, ++p) {
        const Index j = graph.neighbours[k];
        const Vec3 gk = cg.g(k);
        const Vec3 f = V[j] * (Bi * gk) + Vi * (s.B[j] * gk);
        si += f;
        fs[j] -= f;
        if (!(hg || av)) continue;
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
          fh[j] -= h;
        }
        if (av) {
          const Vec3 a = viscosity_.pairForce(p, s.mass[i], s.mass[j], -xij, vi - s.v[j],
                                              0.5 * (s.c[i] + s.c[j]), rho, r, R * r2);
          vi_ += a;
          fv[j] -= a;
        }
      }
      fs[i] += si;
      fh[i] += hi;
      fv[i] += vi_;
    }
    timed.reset();
#pragma omp barrier  // every accumulator is complete

#pragma omp for schedule(static)
    for (Index i = 0; i < n; ++i) {
      Vec3 st = out.total[i], h = out.hourglass[i], a = out.viscous[i];
      for (int o = 0; o + 1 < team; ++o) {
        st += scratch_[o].total[i];
        h += scratch_[o].hourglass[i];
        a += scratch_[o].viscous[i];
      }
      out.hourglass[i] = h;
      out.viscous[i] = a;
      out.total[i] = st + h + a;
    }
  }
}

}  // namespace tlsph
