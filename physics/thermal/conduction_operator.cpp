#include "physics/thermal/conduction_operator.hpp"

#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "framework/errors.hpp"

namespace tlsph {
namespace {

// Pseudo-inverse of a symmetric positive semi-definite 3x3 matrix (a free particle in the
// plane of a partial prescribed face has no normal moment: least norm in the span).
Mat3 pseudoInverse(const Mat3& M) {
  Eigen::SelfAdjointEigenSolver<Mat3> es(M);
  const Vec3 ev = es.eigenvalues();
  const Real top = ev.cwiseAbs().maxCoeff();
  Vec3 inv = Vec3::Zero();
  for (int d = 0; d < 3; ++d)
    if (ev(d) > 1e-8 * top) inv(d) = 1.0 / ev(d);
  return es.eigenvectors() * inv.asDiagonal() * es.eigenvectors().transpose();
}

// The projector onto the directions orthogonal to the outward normals of the free surface near
// row i: the exposed faces of i and of its free neighbours (within the kernel's support, where
// the Galerkin rows carry the surface's natural boundary term). Identity inside the body; next
// to a flat face a plane, an edge a line, a corner 0; next to a curved face the directions
// orthogonal to all the normals in the support (a cylinder's mantle: its axis).
Mat3 tangentProjector(const SurfaceParticles* surface, const NeighbourGraph& graph,
                      const std::vector<char>& prescribed, Index i) {
  Mat3 P = Mat3::Identity();
  if (!surface) return P;
  std::array<Vec3, 3> basis;  // orthonormal, Gram-Schmidt over the faces' normals
  int found = 0;
  auto add = [&](Index j) {
    if (prescribed[j] || !surface->isSurface[j]) return;
    for (std::size_t f = surface->faceBegin[j]; f < surface->faceBegin[j + 1] && found < 3; ++f) {
      Vec3 v = surface->faceOutward[f];
      for (int u = 0; u < found; ++u) v -= v.dot(basis[u]) * basis[u];
      if (v.norm() > 1e-6) basis[found++] = v.normalized();
    }
  };
  add(i);
  for (Offset p = graph.begin(i); p < graph.end(i); ++p) add(graph.neighbours[p]);
  for (int u = 0; u < found; ++u) P -= basis[u] * basis[u].transpose();
  return P;
}

}  // namespace

void ConductionOperator::build(const Body& body, const std::vector<char>& prescribed,
                               Real stabilisation, const SurfaceParticles* surface) {
  if (!(stabilisation > 0.0))
    throw SetupError("conduction operator: the stabilisation must be positive (the checkerboard "
                     "mode is undamped without it)");
  body_ = &body;
  c_ = stabilisation;
  n_ = body.size();
  const Index n = static_cast<Index>(n_);
  const auto& X = body.X();
  const auto& V = body.V();
  const auto& graph = body.graph();
  const auto& grad = body.gradient();
  const Kernel& kernel = body.kernel();
  const std::size_t pairs = graph.numPairs();
  prescribed_ = prescribed;
  prescribed_.resize(n_, 0);
  Linv_ = grad.Linv;
  Khat_.assign(n_, Mat3::Identity());
  P_.resize(n_);
  S_.assign(n_, Vec3::Zero());
  w_.resize(n_);
  cg_.resize(pairs);
  dX_.resize(pairs);
  beta_.resize(pairs);
  reverse_.clear();  // galerkinPairEntries' (a new graph)
  ai_.assign(pairs, 1.0);
  aj_.assign(pairs, 1.0);
  grad_.assign(n_, Vec3::Zero());
  b_.assign(n_, Vec3::Zero());
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    w_[i] = prescribed_[i] ? 0.5 : 1.0;
    Vec3 S = Vec3::Zero();
    for (Offset p = graph.begin(i); p < graph.end(i); ++p) {
      const Index j = graph.neighbours[p];
      const Vec3 d = X[j] - X[i];
      const Real r = d.norm();
      S += V[j] * grad.g(p);
      cg_[p] = V[j] * (Linv_[i] * grad.g(p));
      dX_[p] = d;
      beta_[p] = r > 0.0 ? c_ * V[i] * V[j] * (-kernel.derivative(r) / r) : 0.0;
    }
    S_[i] = S;
  }
  longestRow_ = 0;
  for (Index i = 0; i < n; ++i) longestRow_ = std::max(longestRow_, graph.end(i) - graph.begin(i));
  unit_.assign(n_, 1.0);

  // Dirichlet row correction: free particles with prescribed particles within 4h (found
  // through the two-ring of the graph, which contains every particle within 4h on a lattice).
  corrRow_.clear();
  cacheKSet_ = false;  // the k-keyed caches: a new size and operator
  corrValid_ = false;
  kappaValid_ = false;
  diagValid_ = false;
  corrOffset_.assign(1, 0);
  corrPartner_.clear();
  corrC_.clear();
  corrMinv_.clear();
  skippedRows_ = 0;
  if (std::none_of(prescribed_.begin(), prescribed_.end(), [](char c) { return c; })) return;
  const Kernel wide(KernelType::WendlandC2, 2.0 * kernel.h());
  std::vector<char> seen(n_, 0);
  std::vector<Index> found;
  for (Index i = 0; i < n; ++i) {
    if (prescribed_[i]) continue;
    found.clear();
    for (Offset p = graph.begin(i); p < graph.end(i); ++p) {
      const Index j = graph.neighbours[p];
      for (Offset q = graph.begin(j); q <= graph.end(j); ++q) {
        const Index b = q < graph.end(j) ? graph.neighbours[q] : j;
        if (!prescribed_[b] || seen[b]) continue;
        seen[b] = 1;
        if ((X[b] - X[i]).norm() < wide.support()) found.push_back(b);
      }
    }
    for (Offset p = graph.begin(i); p < graph.end(i); ++p) {  // reset the markers
      const Index j = graph.neighbours[p];
      seen[j] = 0;
      for (Offset q = graph.begin(j); q < graph.end(j); ++q) seen[graph.neighbours[q]] = 0;
    }
    if (found.empty()) continue;
    std::sort(found.begin(), found.end());
    Mat3 M = Mat3::Zero();
    for (Index b : found) {
      const Vec3 d = X[i] - X[b];
      const Real omega = wide.value(d.norm());
      M += omega * d * d.transpose();
      corrPartner_.push_back(b);
      corrC_.push_back(omega * d);
    }
    // Only the linear fields along the free surface near the row: one with a gradient across
    // it is not steady there (the surface is adiabatic, or carries its own condition), and
    // making it steady took away the surface's natural boundary condition where a free face
    // facing the held one lay within the rows' reach (4h from the held face, plus the 2h
    // support: about 7 spacings). A 2 mm cube held on one face then had a field that never
    // decayed at 4 and 5 spacings, and decayed 1.42x too fast at 6. (Free faces perpendicular
    // to a flat held face change nothing: there the correction is the same either way.)
    const Mat3 P = tangentProjector(surface, graph, prescribed_, i);
    if (P.norm() < 1e-6) {  // no direction left to correct (a corner, a sphere)
      corrPartner_.resize(corrOffset_.back());
      corrC_.resize(corrOffset_.back());
      ++skippedRows_;
      continue;
    }
    corrRow_.push_back(i);
    corrOffset_.push_back(static_cast<Offset>(corrPartner_.size()));
    corrMinv_.push_back(pseudoInverse(P * M * P) * P);
  }
}

void ConductionOperator::update(const Body& body, const std::vector<Mat3>* F) {
  diagCurrent_ = false;
  corrValid_ = false;
  kappaValid_ = false;
  const Index n = static_cast<Index>(n_);
  const auto& graph = body.graph();
  const auto& V = body.V();
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    Mat3 K = Mat3::Identity();
    if (F) {
      const Mat3& f = (*F)[i];
      const Mat3 finv = f.inverse();
      K = f.determinant() * finv * finv.transpose();
    }
    Khat_[i] = K;
    P_[i] = w_[i] * V[i] * K * Linv_[i];
  }
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i)
    for (Offset p = graph.begin(i); p < graph.end(i); ++p) {
      const Index j = graph.neighbours[p];
      const Vec3 e = dX_[p].normalized();
      ai_[p] = e.dot(Khat_[i] * e);
      aj_[p] = e.dot(Khat_[j] * e);
    }
  // Rows whose diagonal the correction would lower by more than half are left alone (with
  // unit conductivity; the correction scales with k like the rest of the row).
  weakRows_ = 0;
  weakRow_.assign(corrRow_.size(), 0);
  if (corrRow_.empty()) return;
  reserveRowWork();
  const Real* unitKappa = pairKappas(unit_.data()).data();
  for (std::size_t r = 0; r < corrRow_.size(); ++r) {
    if (correctionDiagonal(r, rowCorrection(r, unit_.data())) <
        -0.5 * diagonalEntry(corrRow_[r], unit_.data(), unitKappa, rowPos_[0], rowC_[0])) {
      weakRow_[r] = 1;
      ++weakRows_;
    }
  }
}

Vec3 ConductionOperator::rowMoment(std::size_t r, const Real* k) const {
  const Index i = corrRow_[r];
  const auto& graph = body_->graph();
  const CorrectedGradient& g = body_->gradient();
  Vec3 m = k[i] * (P_[i] * S_[i]);
  Vec3 s = Vec3::Zero();
  for (Offset p = graph.begin(i); p < graph.end(i); ++p) {
    const Index j = graph.neighbours[p];
    s.noalias() += k[j] * (P_[j] * g.g(p));
  }
  return m + body_->V()[i] * s;
}

void ConductionOperator::apply(const Real* T, const Real* k, Real* Q) {
  const Index n = static_cast<Index>(n_);
  const auto& graph = body_->graph();
  const CorrectedGradient& g = body_->gradient();
  const auto& V = body_->V();
  // Pass 1: corrected gradients.
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    Vec3 s = Vec3::Zero();
    const Real Ti = T[i];
    for (Offset p = graph.begin(i); p < graph.end(i); ++p)
      s.noalias() += (T[graph.neighbours[p]] - Ti) * cg_[p];
    grad_[i] = s;
  }
  // Pass 2: stabilisation pair terms and the flux-like vectors b_i = L_i^-T phi_i.
  const Real* kappa = pairKappas(k).data();
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    const Real Ti = T[i];
    const Vec3 gi = grad_[i];
    Vec3 phi = (-w_[i] * V[i] * k[i]) * (Khat_[i] * gi);
    Real q = 0.0;
    for (Offset p = graph.begin(i); p < graph.end(i); ++p) {
      const Index j = graph.neighbours[p];
      const Real r = (T[j] - Ti) - 0.5 * (gi + grad_[j]).dot(dX_[p]);
      const Real s = kappa[p] * r;
      q += s;
      phi.noalias() += (0.5 * s) * dX_[p];
    }
    Q[i] = q;
    b_[i] = Linv_[i].transpose() * phi;
  }
  // Pass 3: the adjoint of the gradient.
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    Real s = 0.0;
    for (Offset p = graph.begin(i); p < graph.end(i); ++p) s += b_[graph.neighbours[p]].dot(g.g(p));
    Q[i] += -V[i] * s - b_[i].dot(S_[i]);
  }
  // Rows next to prescribed temperatures: linear fields made exactly steady.
  const long rows = static_cast<long>(corrRow_.size());
  if (rows == 0) return;
  const std::vector<Vec3>& Y = rowCorrections(k);
#pragma omp parallel for schedule(static)
  for (long r = 0; r < rows; ++r) {
    if (weakRow_[r]) continue;
    const Index i = corrRow_[r];
    const Vec3& y = Y[r];
    Vec3 s = Vec3::Zero();
    for (Offset q = corrOffset_[r]; q < corrOffset_[r + 1]; ++q)
      s.noalias() += (T[corrPartner_[q]] - T[i]) * corrC_[q];
    Q[i] += y.dot(s);
  }
}

void ConductionOperator::dirichletReactions(const Real* T, const Real* k, const Real* Q,
                                            Real* R) {
  for (std::size_t i = 0; i < n_; ++i)
    if (prescribed_[i]) R[i] = -Q[i];
  if (corrRow_.empty()) return;
  const std::vector<Vec3>& Y = rowCorrections(k);
  for (std::size_t r = 0; r < corrRow_.size(); ++r) {  // serial: rows share partners
    if (weakRow_[r]) continue;
    const Index i = corrRow_[r];
    for (Offset q = corrOffset_[r]; q < corrOffset_[r + 1]; ++q) {
      const Index b = corrPartner_[q];
      R[b] += Y[r].dot(corrC_[q]) * (T[b] - T[i]);
    }
  }
}

// A_ii = sum_m w_m V_m c_mi^T K_m c_mi + sum_{pairs pq} kappa_pq (dr_pq/dT_i)^2 (+ correction)
// with c_mi = dgrad_m/dT_i: c_ii = -L_i^-1 S_i, c_ji = -V_i L_j^-1 g_ij for neighbours j;
//   pair (i, j):             dr_ij/dT_i = -1 - (c_ii + c_ji) . X_ij / 2,
//   pair (p, q), p,q != i:   dr_pq/dT_i = -(c_pi + c_qi) . X_pq / 2   (c_qi = 0 unless q ~ i).
// The second ring (pairs of neighbours p of i with their neighbours q) makes this O(deg^2)
// per particle: it is computed for the preconditioner, not per right-hand side.
Real ConductionOperator::diagonalEntry(Index i, const Real* k, const Real* kappa,
                                       std::vector<Offset>& pos, std::vector<Vec3>& c) const {
  const auto& graph = body_->graph();
  const CorrectedGradient& g = body_->gradient();
  const auto& V = body_->V();
  const Offset b0 = graph.begin(i), b1 = graph.end(i);
  const Vec3 cii = -(Linv_[i] * S_[i]);
  Real a = w_[i] * V[i] * k[i] * cii.dot(Khat_[i] * cii);
  c.resize(static_cast<std::size_t>(b1 - b0));
  for (Offset p = b0; p < b1; ++p) {
    const Index j = graph.neighbours[p];
    pos[j] = p - b0;
    c[p - b0] = -V[i] * (Linv_[j] * g.g(p));  // c_ji = dgrad_j/dT_i
  }
  for (Offset p = b0; p < b1; ++p) {
    const Index j = graph.neighbours[p];
    const Vec3& cji = c[p - b0];
    a += w_[j] * V[j] * k[j] * cji.dot(Khat_[j] * cji);
    // the pair (i, j)
    const Real kij = kappa[p];
    const Real dri = -1.0 - 0.5 * (cii + cji).dot(dX_[p]);
    a += kij * dri * dri;
    // the pairs (j, q), q != i: weight 1/2 when q ~ i too (visited from j and from q)
    for (Offset t = graph.begin(j); t < graph.end(j); ++t) {
      const Index q = graph.neighbours[t];
      if (q == i) continue;
      const Offset pq = pos[q];
      const Real dr = pq >= 0 ? -0.5 * (cji + c[pq]).dot(dX_[t]) : -0.5 * cji.dot(dX_[t]);
      a += (pq >= 0 ? 0.5 : 1.0) * kappa[t] * dr * dr;
    }
  }
  for (Offset p = b0; p < b1; ++p) pos[graph.neighbours[p]] = -1;
  return a;
}

void ConductionOperator::galerkinPairEntries(const Real* k, Real* out) {
  const Index n = static_cast<Index>(n_);
  const auto& graph = body_->graph();
  const CorrectedGradient& g = body_->gradient();
  const auto& V = body_->V();
  const Index* nbr = graph.neighbours.data();
  const std::size_t threads = static_cast<std::size_t>(omp_get_max_threads());
  if (rowDense_.size() < threads) rowDense_.resize(threads);
  if (reverse_.size() != graph.numPairs()) {  // the graph is static: once
    reverse_.resize(graph.numPairs());
#pragma omp parallel for schedule(static)
    for (Index i = 0; i < n; ++i)
      for (Offset p = graph.begin(i); p < graph.end(i); ++p) {
        const Index j = nbr[p];
        reverse_[p] = static_cast<std::int32_t>(
            std::lower_bound(nbr + graph.begin(j), nbr + graph.end(j), i) - nbr - graph.begin(j));
      }
  }
  // Entry (i, j) of G^T W V K G sums, over the particles m whose gradient reads both T_i and
  // T_j (m = i, m = j and their common neighbours), w_m V_m k_m G_mi . Khat_m G_mj with
  // G_mi = dgrad_m / dT_i: G_mm = -L_m^-1 S_m, G_mj = cg_(m, j), G_mi = -V_i L_m^-1 g_im.
  // Row i computes its entries j > i (the matrix is symmetric): it adds the part j > i of
  // each neighbour m's row (the rows are sorted: the part after i) into a dense row, with no
  // test of membership in the inner loop and no two consecutive sums into one place, reads
  // its own entries off it and clears what it touched.
#pragma omp parallel
  {
    std::vector<Real>& row = rowDense_[omp_get_thread_num()];
    if (row.size() != n_) row.assign(n_, 0.0);
#pragma omp for schedule(dynamic, 64)
    for (Index i = 0; i < n; ++i) {
      const Offset b0 = graph.begin(i), b1 = graph.end(i);
      const Vec3 ui = (w_[i] * V[i] * k[i]) * (Khat_[i] * (-(Linv_[i] * S_[i])));  // m = i
      for (Offset p = b0; p < b1; ++p) {
        const Index m = nbr[p];
        const Vec3 um = (w_[m] * V[m] * k[m]) * (Khat_[m] * (-V[i] * (Linv_[m] * g.g(p))));
        if (m > i) row[m] += ui.dot(cg_[p]) - um.dot(Linv_[m] * S_[m]);  // m = i and m = j
        for (Offset t = graph.begin(m) + reverse_[p] + 1; t < graph.end(m); ++t)
          row[nbr[t]] += um.dot(cg_[t]);  // m a common neighbour
      }
      for (Offset p = b0; p < b1; ++p) out[p] = row[nbr[p]];
      for (Offset p = b0; p < b1; ++p) {
        const Index m = nbr[p];
        row[m] = 0.0;
        for (Offset t = graph.begin(m) + reverse_[p] + 1; t < graph.end(m); ++t)
          row[nbr[t]] = 0.0;
      }
    }
#pragma omp for schedule(static)
    for (Index i = 0; i < n; ++i)  // the entries j < i: row j's entry i
      for (Offset p = graph.begin(i); p < graph.end(i) && nbr[p] < i; ++p)
        out[p] = out[graph.begin(nbr[p]) + reverse_[p]];
  }
}

void ConductionOperator::keyConductivities(const Real* k) {
  if (cacheKSet_ && std::equal(k, k + n_, cacheK_.begin())) return;
  cacheK_.assign(k, k + n_);
  cacheKSet_ = true;
  kappaValid_ = corrValid_ = false;
}

const std::vector<Real>& ConductionOperator::pairKappas(const Real* k) {
  keyConductivities(k);
  if (kappaValid_) return kappa_;
  kappa_.resize(beta_.size());
  const Index n = static_cast<Index>(n_);
  const auto& graph = body_->graph();
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i)
    for (Offset p = graph.begin(i); p < graph.end(i); ++p)
      kappa_[p] = pairKappa(p, i, graph.neighbours[p], k);
  kappaValid_ = true;
  return kappa_;
}

const std::vector<Vec3>& ConductionOperator::rowCorrections(const Real* k) {
  keyConductivities(k);
  if (corrValid_) return corrY_;
  corrY_.resize(corrRow_.size());
  const long rows = static_cast<long>(corrRow_.size());
#pragma omp parallel for schedule(static)
  for (long r = 0; r < rows; ++r) corrY_[r] = rowCorrection(r, k);
  corrValid_ = true;
  return corrY_;
}

Real ConductionOperator::correctionDiagonal(std::size_t r, const Vec3& y) const {
  Vec3 s = Vec3::Zero();
  for (Offset q = corrOffset_[r]; q < corrOffset_[r + 1]; ++q) s += corrC_[q];
  return y.dot(s);
}

void ConductionOperator::reserveRowWork() {
  const std::size_t threads = static_cast<std::size_t>(omp_get_max_threads());
  if (rowPos_.size() < threads) rowPos_.resize(threads), rowC_.resize(threads);
  for (std::size_t t = 0; t < threads; ++t) {
    if (rowPos_[t].size() != n_) rowPos_[t].assign(n_, -1);
    rowC_[t].reserve(static_cast<std::size_t>(longestRow_));
  }
}

// The diagonal is O(deg^2) per particle (about 20 right-hand sides): it is cached and
// recomputed only when update() ran or the conductivities changed (exact requests), or when
// they have drifted beyond `drift` (diagonalHolds).
bool ConductionOperator::diagonalHolds(const Real* k, Real drift) const {
  if (!diagValid_) return false;
  if (drift <= 0.0) return diagCurrent_ && std::equal(k, k + n_, diagK_.begin());
  if (weakRow_ != diagWeak_) return false;  // a row's correction switched on or off
  for (std::size_t i = 0; i < n_; ++i)
    if (std::abs(k[i] - diagK_[i]) > drift * diagK_[i] ||
        (Khat_[i] - diagKhat_[i]).norm() > drift * diagKhat_[i].norm())
      return false;
  return true;
}

void ConductionOperator::diagonal(const Real* k, Real* Aii, Real drift) {
  const Index n = static_cast<Index>(n_);
  if (!diagonalHolds(k, drift)) {
    diagK_.assign(k, k + n_);
    diagKhat_.assign(Khat_.begin(), Khat_.end());
    diagWeak_ = weakRow_;
    diag_.resize(n_);
    reserveRowWork();
    const Real* kappa = pairKappas(k).data();
#pragma omp parallel
    {
      std::vector<Offset>& pos = rowPos_[omp_get_thread_num()];
      std::vector<Vec3>& c = rowC_[omp_get_thread_num()];
#pragma omp for schedule(dynamic, 64)
      for (Index i = 0; i < n; ++i) diag_[i] = diagonalEntry(i, k, kappa, pos, c);
    }
    const std::vector<Vec3>& Y = rowCorrections(k);  // the same rows apply() uses
    for (std::size_t r = 0; r < corrRow_.size(); ++r)
      if (!weakRow_[r]) diag_[corrRow_[r]] += correctionDiagonal(r, Y[r]);
    diagValid_ = diagCurrent_ = true;
  }
  std::copy(diag_.begin(), diag_.end(), Aii);
}

}  // namespace tlsph
