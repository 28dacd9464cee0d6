#include "physics/mechanics/body_contact.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "physics/mechanics/contact_law.hpp"

namespace tlsph {

namespace {
// Cell coordinates are packed into one key, 21 bits each.
constexpr int kBits = 21;
constexpr std::int64_t kCells = std::int64_t{1} << kBits;
constexpr std::uint64_t kMask = static_cast<std::uint64_t>(kCells - 1);

std::uint64_t pack(std::int64_t cx, std::int64_t cy, std::int64_t cz) {
  return (static_cast<std::uint64_t>(cx) << (2 * kBits)) |
         (static_cast<std::uint64_t>(cy) << kBits) | static_cast<std::uint64_t>(cz);
}

// Merges a thread's closest pair into the team's: the smallest ratio, then the lowest indices,
// as a serial scan in candidate order would keep it.
void mergeClosest(const BodyContact::Closest& mine, BodyContact::Closest& best) {
  auto rank = [](const BodyContact::Closest& c) { return std::make_tuple(c.ratio, c.a, c.i, c.j); };
  if (mine.a >= 0 && (best.a < 0 || rank(mine) < rank(best))) best = mine;
}
}  // namespace

int BodyContact::add(Side side) {
  const std::size_t n = side.x->size();
  Buffers b;
  b.cand.reserve(n);
  b.force.assign(n, Vec3::Zero());
  b.power.assign(n, 0.0);
  if (friction_ != 0.0) b.vHalf.assign(n, Vec3::Zero()), b.pairs.assign(n, 1);
  b.mark.assign(n, 0);
  b.listed.reserve(n);
  sides_.push_back(std::move(side));
  buf_.push_back(std::move(b));
  box_.resize(sides_.size());
  pairForce_.assign(sides_.size() * sides_.size(), Vec3::Zero());
  return sides() - 1;
}

void BodyContact::clearForces() {
  for (Buffers& b : buf_) {
    for (Index i : b.listed) {
      b.force[i].setZero();
      b.power[i] = 0.0;
      b.mark[i] = 0;
    }
    b.listed.clear();
  }
}

long BodyContact::compute(Real dt) {
  clearForces();
  closest_ = Closest{};
  touching_ = 0;
  for (Vec3& f : pairForce_) f.setZero();
  for (std::size_t k = 0; k < sides_.size(); ++k) {
    const std::vector<Vec3>& x = *sides_[k].x;
    const Index n = static_cast<Index>(x.size());
    constexpr Real inf = std::numeric_limits<Real>::infinity();
    Real lx = inf, ly = inf, lz = inf, hx = -inf, hy = -inf, hz = -inf;
#pragma omp parallel for schedule(static) reduction(min : lx, ly, lz) reduction(max : hx, hy, hz)
    for (Index i = 0; i < n; ++i) {
      lx = std::min(lx, x[i].x()), ly = std::min(ly, x[i].y()), lz = std::min(lz, x[i].z());
      hx = std::max(hx, x[i].x()), hy = std::max(hy, x[i].y()), hz = std::max(hz, x[i].z());
    }
    box_[k] = {Vec3(lx, ly, lz), Vec3(hx, hy, hz)};
  }
  lastCollected_ = -1;
  for (int a = 0; a < sides(); ++a)
    for (int b = a + 1; b < sides(); ++b) contactPair(a, b, dt, false);
  return touching_;
}

Real BodyContact::computeFrictionPower(Real dt) {
  frictionPower_ = 0.0;
  if (friction_ == 0.0) return 0.0;
  for (Buffers& b : buf_)
    for (Index i : b.listed) b.power[i] = 0.0;
  // The positions, and so the boxes, the candidates and the pairs, are those of compute().
  // With two bodies the candidates of their one pair are still in the buffers (most of the
  // cost of a pair's candidates is the pass over the positions); with more, later pairs have
  // replaced them, and they are collected again.
  if (sides() == 2) {
    if (lastCollected_ == static_cast<int>(pairIndex(0, 1)))
      powerPass(0, 1, dt), powerPass(1, 0, dt);
    return frictionPower_;
  }
  for (int a = 0; a < sides(); ++a)
    for (int b = a + 1; b < sides(); ++b) contactPair(a, b, dt, true);
  return frictionPower_;
}

void BodyContact::contactPair(int a, int b, Real dt, bool power) {
  const Real reach = side(a).radius + side(b).radius;
  if (!(reach > 0.0) || side(a).x->empty() || side(b).x->empty()) return;
  const auto& [loA, hiA] = box_[static_cast<std::size_t>(a)];
  const auto& [loB, hiB] = box_[static_cast<std::size_t>(b)];
  const Vec3 slack = Vec3::Constant(reach);
  // Side a's candidates lie within R of b's box and b's within R of a's; the boxes apart by
  // more than R on an axis have none.
  if (((loA - slack).array() > hiB.array()).any() || ((loB - slack).array() > hiA.array()).any())
    return;
  origin_ = loA.cwiseMin(loB) - slack;
  const Real extent = (hiA.cwiseMax(hiB) + slack - origin_).maxCoeff();
  // Cells of edge R, unless the region spans more than 2^20 of them (the keys' range).
  cell_ = std::max(reach, extent / static_cast<Real>(kCells / 2));
  auto collect = [&](int k, const Vec3& lo, const Vec3& hi) {
    Buffers& buf = buf_[static_cast<std::size_t>(k)];
    std::vector<std::pair<Key, Index>>& cand = buf.cand;
    cand.clear();
    const std::vector<Vec3>& x = *side(k).x;
    const bool keepVelocity = !power && !buf.vHalf.empty();
    for (Index i = 0; i < static_cast<Index>(x.size()); ++i) {
      // Outside the region, or not finite (the state check names it after the step; a NaN
      // would make a meaningless cell key).
      if (!((x[i].array() >= lo.array()).all() && (x[i].array() <= hi.array()).all())) continue;
      if (keepVelocity) buf.vHalf[i] = (*side(k).v)[i];
      const Vec3 c = ((x[i] - origin_) / cell_).array().floor();
      cand.emplace_back(pack(static_cast<std::int64_t>(c.x()), static_cast<std::int64_t>(c.y()),
                             static_cast<std::int64_t>(c.z())),
                        i);
    }
    std::sort(cand.begin(), cand.end());
    return !cand.empty();
  };
  if (!collect(a, loB - slack, hiB + slack) || !collect(b, loA - slack, hiA + slack)) return;
  lastCollected_ = static_cast<int>(pairIndex(a, b));
  if (friction_ != 0.0) countPass(a, b), countPass(b, a);
  if (power) {
    powerPass(a, b, dt);
    powerPass(b, a, dt);
    return;
  }
  Vec3 onA = Vec3::Zero(), onB = Vec3::Zero();
  pass(a, b, dt, onA, touching_, closest_);
  long mirrored = 0;  // the same pairs seen from b: counted once
  Closest unused;
  pass(b, a, dt, onB, mirrored, unused);
  pairForce_[pairIndex(a, b)] = onA;
}

// Calls visit(j, d, r2) for each particle j of the other side's sorted candidates `theirs` whose
// centre xo[j] is closer to xi than sqrt(reach2), d = xi - xo[j], r2 = |d|^2: the lookup of the
// 27 cells around xi's cell `key`.
template <class Visit>
void forEachWithin(std::uint64_t key, const Vec3& xi,
                   const std::vector<std::pair<std::uint64_t, Index>>& theirs,
                   const std::vector<Vec3>& xo, Real reach2, Visit&& visit) {
  const std::int64_t cx = static_cast<std::int64_t>(key >> (2 * kBits));
  const std::int64_t cy = static_cast<std::int64_t>((key >> kBits) & kMask);
  const std::int64_t cz = static_cast<std::int64_t>(key & kMask);
  for (std::int64_t dx = -1; dx <= 1; ++dx)
    for (std::int64_t dy = -1; dy <= 1; ++dy)
      for (std::int64_t dz = -1; dz <= 1; ++dz) {
        const std::int64_t qx = cx + dx, qy = cy + dy, qz = cz + dz;
        if (qx < 0 || qy < 0 || qz < 0 || qx >= kCells || qy >= kCells || qz >= kCells) continue;
        const std::uint64_t q = pack(qx, qy, qz);
        auto it = std::lower_bound(theirs.begin(), theirs.end(), std::make_pair(q, Index{0}));
        for (; it != theirs.end() && it->first == q; ++it) {
          const Index j = it->second;
          const Vec3 d = xi - xo[j];
          const Real r2 = d.squaredNorm();
          if (r2 < reach2) visit(j, d, r2);
        }
      }
}

Vec3 BodyContact::pairLaw(int from, Index i, int to, Index j, const Vec3& d, Real dist,
                          Real reach, Real k, const Vec3& w, Real dt, Vec3& friction) const {
  const Real mi = (*side(from).mass)[i], mj = (*side(to).mass)[j];
  const Real reduced = mi * mj / (mi + mj);
  if (friction_ == 0.0)
    return penaltyContactForce(k, damping_, reduced, reduced, reach - dist, d / dist, w, w, 0.0,
                               dt, friction);
  return penaltyContactForce(k, damping_, reduced, stickMass(from, i, to, j), reach - dist,
                             d / dist, w, (*side(from).trial)[i] - (*side(to).trial)[j],
                             friction_, dt, friction);
}

void BodyContact::pass(int from, int to, Real dt, Vec3& sum, long& touching, Closest& closest) {
  const Side& me = side(from);
  const Side& other = side(to);
  Buffers& mine = buf_[static_cast<std::size_t>(from)];
  const Buffers& yours = buf_[static_cast<std::size_t>(to)];
  const std::vector<std::pair<Key, Index>>& theirs = yours.cand;
  const Real reach = me.radius + other.radius, reach2 = reach * reach;
  const Real k = me.stiffness * other.stiffness / (me.stiffness + other.stiffness);
  const std::vector<Vec3>&x = *me.x, &v = *me.v, &xo = *other.x, &vo = *other.v;
  const Index n = static_cast<Index>(mine.cand.size());
  Real sx = 0.0, sy = 0.0, sz = 0.0;
  long count = 0;
#pragma omp parallel reduction(+ : sx, sy, sz, count)
  {
    Closest best;
#pragma omp for schedule(static) nowait
    for (Index c = 0; c < n; ++c) {
      const Key key = mine.cand[static_cast<std::size_t>(c)].first;
      const Index i = mine.cand[static_cast<std::size_t>(c)].second;
      Vec3 f = Vec3::Zero();
      bool touched = false;
      forEachWithin(key, x[i], theirs, xo, reach2, [&](Index j, const Vec3& d, Real r2) {
        const Real dist = std::sqrt(r2);
        ++count;
        if (dist / reach < best.ratio) best = {dist / reach, from, to, i, j, reach};
        if (!(dist > 0.0)) return;  // coincident centres: no normal (checkState stops)
        Vec3 friction;
        f += pairLaw(from, i, to, j, d, dist, reach, k, v[i] - vo[j], dt, friction);
        touched = true;
      });
      if (!touched) continue;
      mine.force[i] += f;
      if (mine.mark[i] == 0) mine.mark[i] = 1;
      sx += f.x(), sy += f.y(), sz += f.z();
    }
#pragma omp critical
    mergeClosest(best, closest);
  }
  for (const auto& [key, i] : mine.cand)
    if (mine.mark[i] == 1) mine.listed.push_back(i), mine.mark[i] = 2;
  sum += Vec3(sx, sy, sz);
  touching += count;
}

void BodyContact::countPass(int from, int to) {
  Buffers& mine = buf_[static_cast<std::size_t>(from)];
  const Buffers& yours = buf_[static_cast<std::size_t>(to)];
  const Real reach = side(from).radius + side(to).radius;
  const std::vector<Vec3>&x = *side(from).x, &xo = *side(to).x;
  const Index n = static_cast<Index>(mine.cand.size());
#pragma omp parallel for schedule(static)
  for (Index c = 0; c < n; ++c) {
    const auto& [key, i] = mine.cand[static_cast<std::size_t>(c)];
    std::uint32_t pairs = 0;
    forEachWithin(key, x[i], yours.cand, xo, reach * reach,
                  [&](Index, const Vec3&, Real r2) { pairs += r2 > 0.0; });
    mine.pairs[i] = std::max<std::uint32_t>(pairs, 1);
  }
}

void BodyContact::powerPass(int from, int to, Real dt) {
  const Side& me = side(from);
  const Side& other = side(to);
  Buffers& mine = buf_[static_cast<std::size_t>(from)];
  const Buffers& yours = buf_[static_cast<std::size_t>(to)];
  const Real reach = me.radius + other.radius, reach2 = reach * reach;
  const Real k = me.stiffness * other.stiffness / (me.stiffness + other.stiffness);
  const std::vector<Vec3>&x = *me.x, &v = *me.v, &xo = *other.x, &vo = *other.v;
  const Index n = static_cast<Index>(mine.cand.size());
  Real total = 0.0;
#pragma omp parallel for schedule(static) reduction(+ : total)
  for (Index c = 0; c < n; ++c) {
    const Key key = mine.cand[static_cast<std::size_t>(c)].first;
    const Index i = mine.cand[static_cast<std::size_t>(c)].second;
    Real power = 0.0;
    forEachWithin(key, x[i], yours.cand, xo, reach2, [&](Index j, const Vec3& d, Real r2) {
      const Real dist = std::sqrt(r2);
      if (!(dist > 0.0)) return;
      Vec3 friction;  // the force pass's, from the same positions and velocities
      pairLaw(from, i, to, j, d, dist, reach, k, mine.vHalf[i] - yours.vHalf[j], dt, friction);
      power -= 0.5 * friction.dot(v[i] - vo[j]);
    });
    mine.power[i] += power;
    total += power;
  }
  frictionPower_ += total;
}

void BodyContact::addTo(int k, std::vector<Vec3>& force) const {
  const Buffers& b = buf_[static_cast<std::size_t>(k)];
  for (Index i : b.listed) force[i] += b.force[i];
}

void BodyContact::frictionPowerTo(int k, std::vector<Real>& power) const {
  const Buffers& b = buf_[static_cast<std::size_t>(k)];
  std::fill(power.begin(), power.end(), 0.0);  // a pass, but nothing stale after a restart
  for (Index i : b.listed) power[i] = b.power[i];
}

}  // namespace tlsph
