#pragma once
// Free-surface particles of a body, found from its reference configuration: which particles lie
// on the boundary, their outward unit normal and the surface area each one carries. Used by
// surface boundary conditions (heat flux, convection, contact conductance) and available to any
// module that needs the boundary of a body.
//
// Detection. The raw kernel gradient of the constant field, s_i = sum_j V_j grad W(X_i - X_j),
// vanishes inside a uniform neighbourhood and points into the body where the neighbourhood is
// cut by the surface (it is the gradient of the smoothed indicator of the body). A particle is
// on the surface when |s_i| h exceeds `threshold` AND no neighbour lies beyond it along
// n_i = -s_i/|s_i| by more than `outwardFraction` of its spacing V_i^(1/3): the second test
// keeps only the outermost layer (the layer below has a neighbour one spacing further out).
//
// Area. A lattice particle is the centre of a cube of side V_i^(1/3); a surface particle
// exposes as many cube faces as there are lattice directions in which it has no outer
// neighbour: 1 on a face, 2 on an edge, 3 at a corner. These are the components of the normal
// n_i that are at least half its largest one (1, 2, 3 for face, edge and corner normals), so
//   a_i = V_i^(2/3) * #{d : |n_d| >= max|n| / 2},
// exact for faces, edges and corners of lattice-aligned bodies (the box test checks the total
// area and the normals). On surfaces cut obliquely through the lattice it counts the exposed
// cube faces of the staircase, so it overestimates the true area (by up to |n|_1 <= sqrt(3)):
// a better estimate for curved surfaces is open. The current-configuration area follows from
// Nanson's formula a = J |F^-T N| A (done by the users, e.g. the thermal module).
#include <vector>

#include "framework/body.hpp"

namespace tlsph {

struct SurfaceParticles {
  std::vector<char> isSurface;  // 1 for surface particles, per particle
  std::vector<Vec3> normal;     // outward unit normal (reference configuration); 0 inside
  std::vector<Real> area;       // reference surface area carried by the particle (m^2); 0 inside
  std::vector<Index> indices;   // the surface particles, ascending

  Real totalArea() const;

  struct Options {
    Real threshold = 0.1;        // minimum |s_i| h (dimensionless kernel-gradient deficiency)
    Real outwardFraction = 0.7;  // outer neighbour beyond this fraction of V^(1/3): not surface
  };
  static SurfaceParticles detect(const Body& body, const Options& options);
  static SurfaceParticles detect(const Body& body) { return detect(body, Options{}); }
};

}  // namespace tlsph
