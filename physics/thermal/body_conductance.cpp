#include "physics/thermal/body_conductance.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include "framework/errors.hpp"

namespace tlsph {
namespace {

constexpr Real kPi = 3.14159265358979323846;
constexpr Real kFacing = 0.5;  // cos 60 degrees
constexpr Real kTouching = 0.02;

// The area of the lens where two disks of radii r1 and r2, centres d apart, overlap.
Real lensArea(Real r1, Real r2, Real d) {
  if (d >= r1 + r2) return 0.0;
  const Real small = std::min(r1, r2);
  if (d <= std::abs(r1 - r2)) return kPi * small * small;
  const Real c1 = std::clamp((d * d + r1 * r1 - r2 * r2) / (2.0 * d * r1), -1.0, 1.0);
  const Real c2 = std::clamp((d * d + r2 * r2 - r1 * r1) / (2.0 * d * r2), -1.0, 1.0);
  const Real kite = (-d + r1 + r2) * (d + r1 - r2) * (d - r1 + r2) * (d + r1 + r2);
  return r1 * r1 * std::acos(c1) + r2 * r2 * std::acos(c2) - 0.5 * std::sqrt(std::max(kite, 0.0));
}

// Cell coordinates packed into one key, 21 bits each (the region spans at most 2^20 cells).
constexpr int kBits = 21;
constexpr std::int64_t kCells = std::int64_t{1} << kBits;

std::uint64_t cellKey(std::int64_t cx, std::int64_t cy, std::int64_t cz) {
  return (static_cast<std::uint64_t>(cx) << (2 * kBits)) |
         (static_cast<std::uint64_t>(cy) << kBits) | static_cast<std::uint64_t>(cz);
}

bool finite(const Vec3& p) {
  return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z());
}

}  // namespace

void BodyConductance::update(const Side& a, const Side& b) {
  pairs_.clear();
  area_ = 0.0, conductance_ = 0.0;
  sumA_.resize(a.size, 0.0);
  sumB_.resize(b.size, 0.0);
  if (a.particles->empty() || b.particles->empty()) return;
  const auto& xa = *a.x;
  const auto& xb = *b.x;
  // The farthest apart two centres of a conducting pair can be: the patches' distance along the
  // pair's normal at most gap beyond touching, their tangential offset below rho_i + rho_j.
  Real rhoA = 0.0, rhoB = 0.0;
  for (Index i : *a.particles) rhoA = std::max(rhoA, (*a.patch)[i]);
  for (Index j : *b.particles) rhoB = std::max(rhoB, (*b.patch)[j]);
  rhoA = std::sqrt(rhoA / kPi), rhoB = std::sqrt(rhoB / kPi);
  const Real normalReach = (1.0 + kTouching) * 0.5 * (a.spacing + b.spacing) + gap_;
  const Real reach = std::hypot(normalReach, rhoA + rhoB);
  // B's particles by cell, cells of edge >= reach, over B's box widened by the reach.
  constexpr Real inf = std::numeric_limits<Real>::infinity();
  Vec3 lo = Vec3::Constant(inf), hi = Vec3::Constant(-inf);
  for (Index j : *b.particles)
    if (finite(xb[j])) lo = lo.cwiseMin(xb[j]), hi = hi.cwiseMax(xb[j]);
  if (!(lo.x() <= hi.x())) return;
  lo.array() -= reach, hi.array() += reach;
  const Real cell = std::max(reach, (hi - lo).maxCoeff() / static_cast<Real>(kCells / 2));
  auto coordinate = [&](const Vec3& p, int d) {
    return static_cast<std::int64_t>(std::floor((p[d] - lo[d]) / cell));
  };
  cells_.clear();
  for (Index j : *b.particles)
    if (finite(xb[j]))
      cells_.emplace_back(
          cellKey(coordinate(xb[j], 0), coordinate(xb[j], 1), coordinate(xb[j], 2)), j);
  std::sort(cells_.begin(), cells_.end());
  // The lens areas w_p, kept in Pair::g until the shares are known.
  for (Index i : *a.particles) {
    const Vec3& p = xa[i];
    // Outside B's widened box (no pair), or not finite (the state check names it).
    if (!finite(p) || (p.array() < lo.array()).any() || (p.array() > hi.array()).any()) continue;
    const Vec3& ni = (*a.normal)[i];
    const Real ri = std::sqrt((*a.patch)[i] / kPi);
    const int fi = (*a.faces)[i];
    const std::int64_t c[3] = {coordinate(p, 0), coordinate(p, 1), coordinate(p, 2)};
    for (std::int64_t dx = -1; dx <= 1; ++dx)
      for (std::int64_t dy = -1; dy <= 1; ++dy)
        for (std::int64_t dz = -1; dz <= 1; ++dz) {
          const std::int64_t q[3] = {c[0] + dx, c[1] + dy, c[2] + dz};
          if (std::min({q[0], q[1], q[2]}) < 0) continue;
          const std::uint64_t key = cellKey(q[0], q[1], q[2]);
          auto it = std::lower_bound(cells_.begin(), cells_.end(), std::make_pair(key, Index{0}));
          for (; it != cells_.end() && it->first == key; ++it) {
            const Index j = it->second;
            const Vec3& nj = (*b.normal)[j];
            const Vec3 d = xb[j] - p;
            // The contact plane: the face normal of the one of the two with fewer exposed cube
            // faces (a face particle's over a rim's, whose normal tilts towards the side face
            // and would shrink the rim's lenses, by about 40 % on a block's edge), else the mean.
            const int fj = (*b.faces)[j];
            const Vec3 e = fi < fj   ? ni
                           : fj < fi ? Vec3(-nj)
                                     : Vec3((ni - nj).normalized());
            // Facing each other: both normals within 60 degrees of the contact plane's (the
            // end particles of two thin bars are all rims or corners, whose normals meet at
            // 90 or 71 degrees: n_i . n_j >= 0 would lose them).
            if (e.dot(ni) < kFacing || -e.dot(nj) < kFacing) continue;
            if (d.squaredNorm() > reach * reach) continue;  // beyond the cells' guarantee
            const Real along = d.dot(e);
            // The gap along the contact plane's normal, with a slack of kTouching of the
            // touching distance for the round-off and the normals' small tilts.
            const Real touch = 0.5 * (a.spacing + b.spacing);
            const Real delta = along - touch;
            if (delta > gap_ + kTouching * touch || delta < -touch) continue;
            const Real w = lensArea(ri, std::sqrt((*b.patch)[j] / kPi), (d - along * e).norm());
            if (w <= 0.0) continue;
            pairs_.push_back({i, j, w});
            sumA_[i] += w;
            sumB_[j] += w;
          }
        }
  }
  for (Pair& pr : pairs_) {
    const Real w = pr.g;
    const Real share =
        std::min((*a.patch)[pr.i] * w / sumA_[pr.i], (*b.patch)[pr.j] * w / sumB_[pr.j]);
    area_ += share;
    // In series with the conduction between each centre and its patch (resistance
    // r = half the particle's thickness over k, m^2 K / W): a finite-volume flux between the
    // two centres, so that a large h converges to perfect contact rather than forcing the two
    // centres, half a spacing on either side of the interface, to one temperature.
    const Real r = (*a.resistance)[pr.i] + (*b.resistance)[pr.j];
    pr.g = seriesConductance(h_, share, r);
    conductance_ += pr.g;
  }
  for (const Pair& pr : pairs_) sumA_[pr.i] = 0.0, sumB_[pr.j] = 0.0;
}

void BodyConductance::addDiagonal(Real* coefA, Real* coefB) const {
  for (const Pair& p : pairs_) coefA[p.i] += p.g, coefB[p.j] += p.g;
}

// Serial: an interface holds a surface layer's worth of pairs, small against the conduction
// operator's volume of pairs, and a parallel scatter into B would need atomics.
void BodyConductance::addCoupling(const Real* TA, const Real* TB, Real* qA, Real* qB) const {
  for (const Pair& p : pairs_) {
    qA[p.i] += p.g * TB[p.j];
    qB[p.j] += p.g * TA[p.i];
  }
}

void BodyConductance::save(std::vector<Real>& out) const {
  out.clear();
  out.push_back(area_);
  out.push_back(conductance_);
  for (const Pair& p : pairs_) {
    out.push_back(static_cast<Real>(p.i));
    out.push_back(static_cast<Real>(p.j));
    out.push_back(p.g);
  }
}

void BodyConductance::restore(const std::vector<Real>& in, std::size_t sizeA, std::size_t sizeB,
                              const std::string& what) {
  if (in.size() < 2 || (in.size() - 2) % 3 != 0)
    throw InputError("checkpoint: " + what + " has " + std::to_string(in.size()) +
                     " values; expected 2 + 3 per pair");
  pairs_.clear();
  area_ = in[0];
  conductance_ = in[1];
  for (std::size_t k = 2; k < in.size(); k += 3) {
    if (!(in[k] >= 0 && in[k] < sizeA && in[k + 1] >= 0 && in[k + 1] < sizeB))
      throw InputError("checkpoint: " + what + " names particles " + std::to_string(in[k]) +
                       " and " + std::to_string(in[k + 1]) + "; expected indices below the " +
                       "bodies' sizes " + std::to_string(sizeA) + " and " + std::to_string(sizeB) +
                       " (was it written for another case?)");
    pairs_.push_back({static_cast<Index>(in[k]), static_cast<Index>(in[k + 1]), in[k + 2]});
  }
}

Real BodyConductance::heatRate(const Real* TA, const Real* TB) const {
  Real q = 0.0;
  for (const Pair& p : pairs_) q += p.g * (TA[p.i] - TB[p.j]);
  return q;
}

}  // namespace tlsph
