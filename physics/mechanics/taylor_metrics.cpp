#include "physics/mechanics/taylor_metrics.hpp"

#include <cmath>
#include <limits>

namespace tlsph {

Real TaylorMetrics::error(const TaylorMetrics& ref) const {
  return (std::abs(diameterAt - ref.diameterAt) / ref.diameterAt +
          std::abs(faceDiameter - ref.faceDiameter) / ref.faceDiameter +
          std::abs(length - ref.length) / ref.length) /
         3.0;
}

TaylorMetrics measureTaylorSpecimen(const Body& body, const Vec3& axisIn, Real L0, Real fraction,
                                    TaylorExtent extent) {
  const Vec3 axis = axisIn.normalized();
  const std::vector<Vec3>& x = body.x();
  const std::size_t n = x.size();
  const Real half = 0.5 * body.spacing();
  const std::vector<Mat3>* F = extent == TaylorExtent::Deformed
                                   ? body.fields.find<Mat3>("deformation_gradient")
                                   : nullptr;
  // Half-extent of particle i along the unit direction e.
  auto extentAlong = [&](std::size_t i, const Vec3& e) {
    return F ? half * ((*F)[i].transpose() * e).norm() : half;
  };

  Vec3 centroid = Vec3::Zero();
  for (const Vec3& p : x) centroid += p;
  centroid /= static_cast<Real>(n);

  // Axial extent: H = (top + its extent) - (face - its extent).
  Real zFace = std::numeric_limits<Real>::infinity(), zTop = -zFace;
  for (std::size_t i = 0; i < n; ++i) {
    const Real z = (x[i] - centroid).dot(axis);
    zFace = std::min(zFace, z - extentAlong(i, axis));
    zTop = std::max(zTop, z + extentAlong(i, axis));
  }
  TaylorMetrics m;
  m.length = zTop - zFace;

  // Outer radius of each particle: radial distance of its centre plus its radial extent.
  auto outerRadius = [&](std::size_t i, Real& z) {
    const Vec3 d = x[i] - centroid;
    z = d.dot(axis);
    const Vec3 radial = d - z * axis;
    const Real r = radial.norm();
    const Vec3 er = r > 0.0 ? Vec3(radial / r) : Vec3::Zero();
    return r + (r > 0.0 ? extentAlong(i, er) : half);
  };

  // D: the largest outer radius of the particles (the mushroom's rim is at the impact face).
  Real rMax = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    Real z;
    rMax = std::max(rMax, outerRadius(i, z));
  }
  m.faceDiameter = 2.0 * rMax;

  // W: outer radius at z_w = face + fraction L0, interpolated linearly between the largest outer
  // radius of the particles within one spacing below z_w and within one spacing above it.
  const Real zw = zFace + fraction * L0;
  const Real dr = body.spacing();
  Real rBelow = 0.0, zBelow = zw, rAbove = 0.0, zAbove = zw;
  for (std::size_t i = 0; i < n; ++i) {
    Real z;
    const Real r = outerRadius(i, z);
    if (z <= zw && z > zw - dr && r > rBelow) {
      rBelow = r;
      zBelow = z;
    }
    if (z > zw && z < zw + dr && r > rAbove) {
      rAbove = r;
      zAbove = z;
    }
  }
  Real rw;
  if (rBelow > 0.0 && rAbove > 0.0 && zAbove > zBelow)
    rw = rBelow + (rAbove - rBelow) * (zw - zBelow) / (zAbove - zBelow);
  else
    rw = std::max(rBelow, rAbove);
  m.diameterAt = 2.0 * rw;
  return m;
}

}  // namespace tlsph
