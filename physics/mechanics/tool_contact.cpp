#include "physics/mechanics/tool_contact.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "physics/mechanics/contact_law.hpp"

namespace tlsph {

namespace {
// Particles per screening block: the distances of a block to one tool fit in L1 beside the
// block's positions.
constexpr Index kScreenBlock = 256;
}  // namespace

bool ToolContact::forceOn(const Tool& tool, const Vec3& x, const Vec3& v, Real m,
                          const Vec3& trial, Real dt, Vec3& f, Vec3& friction) const {
  Vec3 normal;
  const Real pen = radius_ - tool.signedDistance(x, normal);
  if (!(pen > 0.0)) return false;
  f = penaltyContactForce(k_, p_.damping, m, m, pen, normal, v - tool.velocity(),
                          trial - tool.velocity(), tool.friction(), dt, friction);
  return true;
}

long ToolContact::compute(const std::vector<std::unique_ptr<Tool>>& tools,
                          const std::vector<Vec3>& x, const std::vector<Vec3>& v,
                          const std::vector<Real>& mass, const std::vector<Vec3>& trial,
                          Real dt, std::vector<Vec3>& fContact,
                          Real* toolSum, ToolFriction& friction, Real* deepest) const {
  const Index n = static_cast<Index>(x.size());
  const int nt = static_cast<int>(tools.size());
  for (int t = 0; t < 3 * nt; ++t) toolSum[t] = 0.0;
  Real lowest = std::numeric_limits<Real>::infinity();
  if (deepest) *deepest = lowest;
  if (nt == 0) {
#pragma omp parallel for schedule(static)
    for (Index i = 0; i < n; ++i) fContact[i].setZero();
    return 0;
  }
  // Blocks of particles, tool by tool: the tool's batched distances screen the block, and the
  // few particles near its surface get the exact test and force (forceOn). A particle's forces
  // are summed in tool order, as one loop over the tools per particle would.
  const Index blocks = (n + kScreenBlock - 1) / kScreenBlock;
  long touching = 0;
#pragma omp parallel reduction(+ : toolSum[:3 * nt], touching) reduction(min : lowest)
  {
    Real d[kScreenBlock];
#pragma omp for schedule(static)
    for (Index blk = 0; blk < blocks; ++blk) {
      const Index i0 = blk * kScreenBlock, i1 = std::min(n, i0 + kScreenBlock);
      for (Index i = i0; i < i1; ++i) fContact[i].setZero();
      if (!friction.empty())
        for (Index i = i0; i < i1; ++i) friction.force[i].setZero(), friction.toolPower[i] = 0.0;
      for (int t = 0; t < nt; ++t) {
        const Tool& tool = *tools[t];
        tool.signedDistances(&x[i0], static_cast<std::size_t>(i1 - i0), d);
        for (Index i = i0; i < i1; ++i) {
          lowest = std::min(lowest, d[i - i0]);
          Vec3 fc, ft;
          if (!(d[i - i0] < screen_) ||
              !forceOn(tool, x[i], v[i], mass[i], trial.empty() ? v[i] : trial[i], dt, fc, ft))
            continue;
          ++touching;
          fContact[i] += fc;
          if (!friction.empty()) {
            friction.force[i] += ft;
            friction.toolPower[i] += ft.dot(tool.velocity());
          }
          toolSum[3 * t] += fc.x();
          toolSum[3 * t + 1] += fc.y();
          toolSum[3 * t + 2] += fc.z();
        }
      }
    }
  }
  if (deepest) *deepest = lowest;
  return touching;
}

}  // namespace tlsph
