#pragma once
// Free-surface particles of a body, found from its reference configuration: which particles lie
// on the boundary, their outward unit normal, the surface area each one carries and its exposed
// cube faces. Used by the surface boundary conditions (heat flux, convection, radiation,
// contact conductance) and available to any module that needs the boundary of a body.
//
// Lattice bodies (every fill, and a particle file laid out on one orthogonal lattice). Each
// particle is the centre of a cell of the lattice; a cell face is exposed where the lattice
// neighbour across it is missing. The surface particles are those with an exposed face: the
// cells of the body's staircase, including the ones a step sets back from the outer layer (a
// cylinder's mantle at 0.5 mm has 448 of them, which a test along the normal alone lost).
// A face of direction d and area A_d = V / (the lattice step along d) carries
//   a_f = A_d * max(0, d . n_f),
// n_f the shape's outward normal over the face (ParticleCloud::outwardNormal). The staircase's
// faces and the true surface over them have the same vector area, so the projected faces add
// up to the true area up to the curvature over a cell (and the fills' volume scaling, which
// A_d carries): measured 0.24 % below a cylinder's area at 10 cells per radius, 0.33 % and
// 0.054 % below a sphere's at 10 and 20; exact on a box, also with unequal steps. Counting
// the faces themselves (the staircase) gave 1.20x the cylinder's area and 1.5x the sphere's.
// A particle file carries no shape: its faces count whole, n_f = d (exact on lattice-aligned
// faces, the staircase's area on others).
//
// Other bodies (a particle file off a lattice). The raw kernel gradient of the constant field,
// s_i = sum_j V_j grad W(X_i - X_j), vanishes inside a uniform neighbourhood and points into the
// body where the surface cuts it. A particle is on the surface when |s_i| h exceeds `threshold`
// AND no neighbour lies beyond it along n_i = -s_i/|s_i| by more than `outwardFraction` of its
// spacing V_i^(1/3) (the outer layer only). Its faces are the coordinate directions in which
// n_i is at least half its largest component (1, 2, 3 for face, edge and corner normals), of
// V_i^(2/3) each.
//
// The normal is the kernel gradient's n_i on every body (the sum of the exposed directions
// where s_i is round-off). The current-configuration area follows from Nanson's formula
// a = J |F^-T n_f| a_f face by face (done by the users, e.g. the thermal module).
#include <vector>

#include "framework/body.hpp"

namespace tlsph {

struct SurfaceParticles {
  std::vector<char> isSurface;  // 1 for surface particles, per particle
  std::vector<Vec3> normal;     // outward unit normal (reference configuration); 0 inside
  std::vector<Real> area;       // reference surface area carried by the particle (m^2); 0 inside
  // Exposed cell faces: 1 on a face, 2 on an edge, 3 at a corner (more where a particle file's
  // lattice is one cell thin); 0 inside.
  std::vector<int> faces;
  // The outward direction of a particle's exposed face where it has exactly one on a lattice,
  // else `normal`: a face particle touches another body across this face (body_conductance).
  std::vector<Vec3> faceNormal;
  std::vector<Index> indices;   // the surface particles, ascending
  bool lattice = false;         // the faces come from the lattice (else from the kernel)
  // Each particle's faces, faceBegin[i] .. faceBegin[i + 1]: their areas (adding up to
  // `area`) and outward directions (the shape's normal over the face, else the face's own
  // direction; off a lattice the counted coordinate directions, sharing `area` equally).
  std::vector<std::size_t> faceBegin;
  std::vector<Real> faceArea;
  std::vector<Vec3> faceOutward;

  Real totalArea() const;

  // The kernel-gradient detection's settings (off a lattice only).
  struct Options {
    Real threshold = 0.1;        // minimum |s_i| h (dimensionless kernel-gradient deficiency)
    Real outwardFraction = 0.7;  // outer neighbour beyond this fraction of V^(1/3): not surface
  };
  static SurfaceParticles detect(const Body& body, const Options& options);
  static SurfaceParticles detect(const Body& body) { return detect(body, Options{}); }
};

}  // namespace tlsph
