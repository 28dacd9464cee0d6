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
  for (int a = 0; a < sides(); ++a)
    for (int b = a + 1; b < sides(); ++b) contactPair(a, b, dt);
  return touching_;
}

void BodyContact::contactPair(int a, int b, Real dt) {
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
    std::vector<std::pair<Key, Index>>& cand = buf_[static_cast<std::size_t>(k)].cand;
    cand.clear();
    const std::vector<Vec3>& x = *side(k).x;
    for (Index i = 0; i < static_cast<Index>(x.size()); ++i) {
      // Outside the region, or not finite (the state check names it after the step; a NaN
      // would make a meaningless cell key).
      if (!((x[i].array() >= lo.array()).all() && (x[i].array() <= hi.array()).all())) continue;
      const Vec3 c = ((x[i] - origin_) / cell_).array().floor();
      cand.emplace_back(pack(static_cast<std::int64_t>(c.x()), static_cast<std::int64_t>(c.y()),
                             static_cast<std::int64_t>(c.z())),
                        i);
    }
    std::sort(cand.begin(), cand.end());
    return !cand.empty();
  };
  if (!collect(a, loB - slack, hiB + slack) || !collect(b, loA - slack, hiA + slack)) return;
  Vec3 onA = Vec3::Zero(), onB = Vec3::Zero();
  pass(a, b, dt, onA, touching_, closest_);
  long mirrored = 0;  // the same pairs seen from b: counted once
  Closest unused;
  pass(b, a, dt, onB, mirrored, unused);
  pairForce_[pairIndex(a, b)] = onA;
}

void BodyContact::pass(int from, int to, Real dt, Vec3& sum, long& touching, Closest& closest) {
  const Side& me = side(from);
  const Side& other = side(to);
  Buffers& mine = buf_[static_cast<std::size_t>(from)];
  const std::vector<std::pair<Key, Index>>& theirs = buf_[static_cast<std::size_t>(to)].cand;
  const Real reach = me.radius + other.radius, reach2 = reach * reach;
  const Real k = me.stiffness * other.stiffness / (me.stiffness + other.stiffness);
  const std::vector<Vec3>&x = *me.x, &v = *me.v, &xo = *other.x, &vo = *other.v;
  const std::vector<Real>&m = *me.mass, &mo = *other.mass;
  const Index n = static_cast<Index>(mine.cand.size());
  Real sx = 0.0, sy = 0.0, sz = 0.0;
  long count = 0;
#pragma omp parallel reduction(+ : sx, sy, sz, count)
  {
    Closest best;
#pragma omp for schedule(static) nowait
    for (Index c = 0; c < n; ++c) {
      const auto [key, i] = mine.cand[static_cast<std::size_t>(c)];
      const std::int64_t cx = static_cast<std::int64_t>(key >> (2 * kBits));
      const std::int64_t cy = static_cast<std::int64_t>((key >> kBits) & kMask);
      const std::int64_t cz = static_cast<std::int64_t>(key & kMask);
      Vec3 f = Vec3::Zero();
      Real power = 0.0;
      bool touched = false;
      for (std::int64_t dx = -1; dx <= 1; ++dx)
        for (std::int64_t dy = -1; dy <= 1; ++dy)
          for (std::int64_t dz = -1; dz <= 1; ++dz) {
            const std::int64_t qx = cx + dx, qy = cy + dy, qz = cz + dz;
            if (qx < 0 || qy < 0 || qz < 0 || qx >= kCells || qy >= kCells || qz >= kCells)
              continue;
            const Key q = pack(qx, qy, qz);
            auto it = std::lower_bound(theirs.begin(), theirs.end(), std::make_pair(q, Index{0}));
            for (; it != theirs.end() && it->first == q; ++it) {
              const Index j = it->second;
              const Vec3 d = x[i] - xo[j];
              const Real r2 = d.squaredNorm();
              if (!(r2 < reach2)) continue;
              const Real dist = std::sqrt(r2);
              ++count;
              if (dist / reach < best.ratio) best = {dist / reach, from, to, i, j, reach};
              if (!(dist > 0.0)) continue;  // coincident centres: no normal (checkState stops)
              const Real reduced = m[i] * mo[j] / (m[i] + mo[j]);
              Real p;
              f += penaltyContactForce(k, damping_, reduced, reach - dist, d / dist,
                                       v[i] - vo[j], friction_, dt, p);
              power += 0.5 * p;
              touched = true;
            }
          }
      if (!touched) continue;
      mine.force[i] += f;
      mine.power[i] += power;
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

void BodyContact::addTo(int k, std::vector<Vec3>& force, std::vector<Real>& power) const {
  const Buffers& b = buf_[static_cast<std::size_t>(k)];
  std::fill(power.begin(), power.end(), 0.0);  // a pass, but nothing stale after a restart
  for (Index i : b.listed) {
    force[i] += b.force[i];
    power[i] = b.power[i];
  }
}

}  // namespace tlsph
