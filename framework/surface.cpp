#include "framework/surface.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <optional>

namespace tlsph {
namespace {

// An orthogonal lattice: three unit axes and the step along each (m).
struct Lattice {
  std::array<Vec3, 3> axis;
  std::array<Real, 3> step;
};

// Offsets may miss the lattice by this fraction of a step (and axes be this far from
// orthogonal): a particle file written with 6 significant digits stays a lattice up to about
// 10^4 spacings from the origin (its rounding grows with |X|), a cloud jittered by 5 % of a
// spacing (up to 0.1 of a step between two particles) does not.
constexpr Real kLatticeTolerance = 0.01;

// A pair's offset in whole lattice steps, or nothing when it is not a whole number of steps
// (to kLatticeTolerance) along every axis.
std::optional<std::array<long, 3>> inSteps(const Lattice& lattice, const Vec3& d) {
  std::array<long, 3> c{};
  for (int k = 0; k < 3; ++k) {
    const Real steps = d.dot(lattice.axis[k]) / lattice.step[k];
    c[k] = std::lround(steps);
    if (!(std::abs(steps - static_cast<Real>(c[k])) <= kLatticeTolerance)) return std::nullopt;
  }
  return c;
}

// The body's lattice, if it has one: the axes are the shortest offsets from particle 0 to its
// neighbours, each orthogonal to those before it; every pair of the graph must be a whole
// number of steps along them, and every particle's volume within 1.5x of the cell's (the fills
// scale their volumes by a few per cent to the shape's; a particle file that mixes spacings
// would otherwise give its coarse particles the fine cell's faces). A body that is one cell
// thin has a singular correction matrix and never gets here (corrected_gradient.cpp).
std::optional<Lattice> findLattice(const Body& body) {
  const auto& X = body.X();
  const auto& V = body.V();
  const NeighbourGraph& graph = body.graph();
  if (body.size() < 2) return std::nullopt;
  Lattice lattice;
  for (int found = 0; found < 3; ++found) {
    Real best = std::numeric_limits<Real>::infinity();
    Vec3 along = Vec3::Zero();
    for (Offset p = graph.begin(0); p < graph.end(0); ++p) {
      const Vec3 d = X[graph.neighbours[p]] - X[0];
      const Real length = d.norm();
      bool orthogonal = true;
      for (int q = 0; q < found; ++q)
        orthogonal = orthogonal && std::abs(d.dot(lattice.axis[q])) <= kLatticeTolerance * length;
      if (orthogonal && length < best) {
        best = length;
        along = d;
      }
    }
    if (!(best < std::numeric_limits<Real>::infinity())) return std::nullopt;
    lattice.axis[found] = along / best;
    lattice.step[found] = best;
  }
  const Real cell = lattice.step[0] * lattice.step[1] * lattice.step[2];
  bool whole = true;
  const Index n = static_cast<Index>(body.size());
#pragma omp parallel for schedule(static) reduction(&& : whole)
  for (Index i = 0; i < n; ++i) {
    whole = whole && V[i] < 1.5 * cell && V[i] > cell / 1.5;
    for (Offset p = graph.begin(i); p < graph.end(i) && whole; ++p)
      whole = inSteps(lattice, X[graph.neighbours[p]] - X[i]).has_value();
  }
  if (!whole) return std::nullopt;
  return lattice;
}

}  // namespace

Real SurfaceParticles::totalArea() const {
  Real a = 0.0;
  for (Index i : indices) a += area[i];
  return a;
}

SurfaceParticles SurfaceParticles::detect(const Body& body, const Options& options) {
  const Index n = static_cast<Index>(body.size());
  const auto& X = body.X();
  const auto& V = body.V();
  const auto& graph = body.graph();
  const CorrectedGradient& cg = body.gradient();
  const Real h = body.h();
  const std::optional<Lattice> lattice = findLattice(body);
  const auto& shapeNormal = body.shapeNormal();
  // The six cell faces of a lattice particle as bits (2k: along +axis k, 2k+1: along -axis k),
  // set where the lattice neighbour across the face is missing.
  auto faceDirection = [&](int f) -> Vec3 {
    return (f % 2 == 0 ? 1.0 : -1.0) * lattice->axis[f / 2];
  };
  auto exposedFaces = [&](Index i) {
    unsigned covered = 0;
    for (Offset p = graph.begin(i); p < graph.end(i); ++p) {
      const auto c = inSteps(*lattice, X[graph.neighbours[p]] - X[i]);
      if (std::abs((*c)[0]) + std::abs((*c)[1]) + std::abs((*c)[2]) != 1) continue;
      for (int k = 0; k < 3; ++k)
        if ((*c)[k] != 0) covered |= 1u << (2 * k + ((*c)[k] > 0 ? 0 : 1));
    }
    return ~covered & 0x3Fu;
  };
  std::vector<unsigned char> exposed(lattice ? n : 0, 0);
  SurfaceParticles s;
  s.lattice = lattice.has_value();
  s.isSurface.assign(n, 0);
  s.normal.assign(n, Vec3::Zero());
  s.area.assign(n, 0.0);
  s.faces.assign(n, 0);
  s.faceNormal.assign(n, Vec3::Zero());
  auto deficiencyOf = [&](Index i) {
    Vec3 deficiency = Vec3::Zero();
    for (Offset k = graph.begin(i); k < graph.end(i); ++k)
      deficiency += V[graph.neighbours[k]] * cg.g(k);
    return deficiency;
  };
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    if (lattice) {
      const unsigned mask = exposedFaces(i);
      if (mask == 0) continue;
      s.isSurface[i] = 1;
      exposed[i] = static_cast<unsigned char>(mask);
      Vec3 sum = Vec3::Zero();
      for (int f = 0; f < 6; ++f)
        if (mask & (1u << f)) {
          sum += faceDirection(f);
          ++s.faces[i];
        }
      // Where the kernel gradient is round-off (it cancels only in a symmetric cloud), the
      // sum of the exposed directions.
      const Vec3 deficiency = deficiencyOf(i);
      if (deficiency.norm() * h > 1e-6 || sum.norm() < 0.5)
        s.normal[i] = -deficiency.normalized();
      else
        s.normal[i] = sum.normalized();
      s.faceNormal[i] = s.faces[i] == 1 ? sum : s.normal[i];
      continue;
    }
    const Vec3 deficiency = deficiencyOf(i);
    if (!(deficiency.norm() * h > options.threshold)) continue;
    const Vec3 nrm = -deficiency.normalized();
    const Real spacing = std::cbrt(V[i]);
    bool outermost = true;
    for (Offset k = graph.begin(i); k < graph.end(i) && outermost; ++k)
      if ((X[graph.neighbours[k]] - X[i]).dot(nrm) > options.outwardFraction * spacing)
        outermost = false;
    if (!outermost) continue;
    s.isSurface[i] = 1;
    s.normal[i] = nrm;
    s.faceNormal[i] = nrm;
    // Exposed cube faces: the lattice directions in which the normal is at least half its
    // largest component (1 on a face, 2 on an edge, 3 at a corner; robust to the slight tilt
    // of normals next to edges).
    const Real largest = nrm.lpNorm<Eigen::Infinity>();
    for (int d = 0; d < 3; ++d) s.faces[i] += std::abs(nrm[d]) >= 0.5 * largest ? 1 : 0;
    s.area[i] = spacing * spacing * s.faces[i];
  }
  // The faces, their areas and outward directions, in particle order.
  s.faceBegin.assign(n + 1, 0);
  for (Index i = 0; i < n; ++i) {
    s.faceBegin[i] = s.faceArea.size();
    if (!s.isSurface[i]) continue;
    s.indices.push_back(i);
    if (!lattice) {  // the counted faces, along the coordinate axes
      const Vec3& nrm = s.normal[i];
      const Real largest = nrm.lpNorm<Eigen::Infinity>();
      for (int d = 0; d < 3; ++d) {
        if (!(std::abs(nrm[d]) >= 0.5 * largest)) continue;
        s.faceArea.push_back(s.area[i] / s.faces[i]);
        s.faceOutward.push_back((nrm[d] > 0 ? 1.0 : -1.0) * Vec3::Unit(d));
      }
      continue;
    }
    for (int f = 0; f < 6; ++f) {
      if (!(exposed[i] & (1u << f))) continue;
      const Vec3 d = faceDirection(f);
      const Real step = lattice->step[f / 2];
      Vec3 outward = d;
      Real projection = 1.0;
      if (shapeNormal) {
        outward = shapeNormal(X[i] + 0.5 * step * d, d);
        projection = std::max(0.0, d.dot(outward));
      }
      s.faceArea.push_back(V[i] / step * projection);
      s.faceOutward.push_back(outward);
      s.area[i] += s.faceArea.back();
    }
  }
  s.faceBegin[n] = s.faceArea.size();
  return s;
}

}  // namespace tlsph
