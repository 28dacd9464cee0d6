#include "physics/mechanics/tool_contact.hpp"

#include <cmath>

namespace tlsph {

long ToolContact::compute(const std::vector<std::unique_ptr<Tool>>& tools,
                          const std::vector<Vec3>& x, const std::vector<Vec3>& v,
                          const std::vector<Real>& mass, Real dt, std::vector<Vec3>& fContact,
                          Real* toolSum, std::vector<Real>& frictionPower) const {
  const Index n = static_cast<Index>(x.size());
  const int nt = static_cast<int>(tools.size());
  for (int t = 0; t < 3 * nt; ++t) toolSum[t] = 0.0;
  if (nt == 0) {
#pragma omp parallel for schedule(static)
    for (Index i = 0; i < n; ++i) {
      fContact[i].setZero();
      frictionPower[i] = 0.0;
    }
    return 0;
  }
  long touching = 0;
#pragma omp parallel for schedule(static) reduction(+ : toolSum[:3 * nt], touching)
  for (Index i = 0; i < n; ++i) {
    Vec3 f = Vec3::Zero();
    Real power = 0.0;
    for (int t = 0; t < nt; ++t) {
      const Tool& tool = *tools[t];
      Vec3 normal;
      const Real d = tool.signedDistance(x[i], normal);
      const Real pen = radius_ - d;
      if (!(pen > 0.0)) continue;
      ++touching;
      const Vec3 vrel = v[i] - tool.velocity();
      const Real vn = vrel.dot(normal);
      Real fn = k_ * pen;
      if (p_.damping > 0.0 && vn < 0.0) fn -= 2.0 * p_.damping * std::sqrt(k_ * mass[i]) * vn;
      Vec3 fc = fn * normal;
      const Vec3 vt = vrel - vn * normal;
      const Real vtNorm = vt.norm();
      const Real mu = tool.friction();
      if (vtNorm > 0.0 && mu != 0.0) {
        const Real stop = mass[i] * vtNorm / dt;  // stops the sliding within one step
        const Real ft = mu < 0.0 ? stop : std::min(mu * fn, stop);
        fc -= (ft / vtNorm) * vt;
        power += ft * vtNorm;
      }
      f += fc;
      toolSum[3 * t] += fc.x();
      toolSum[3 * t + 1] += fc.y();
      toolSum[3 * t + 2] += fc.z();
    }
    fContact[i] = f;
    frictionPower[i] = power;
  }
  return touching;
}

}  // namespace tlsph
