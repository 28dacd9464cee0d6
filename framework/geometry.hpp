#pragma once
// Shapes: fill a body with particles on a cubic lattice, or select a region of particles for a
// particle set (boundary conditions, probes). Registered by name (box, cylinder, sphere, file).
#include <functional>
#include <string>
#include <vector>

#include "framework/input.hpp"
#include "framework/registry.hpp"

namespace tlsph {

struct ParticleCloud {
  std::vector<Vec3> X;  // reference positions (m)
  std::vector<Real> V;  // reference volumes (m^3)
  // The shape's outward unit normal over a face of the fill's lattice, given the face's centre
  // and its outward direction (one of the lattice axes), for the surface areas
  // (framework/surface.hpp); empty for particle files, whose shape is not known. The direction
  // says which of the shape's surfaces the face belongs to: a mantle face of a cylinder's end
  // layer lies nearer the end face when the layers are thinner than the spacing.
  std::function<Vec3(const Vec3& centre, const Vec3& direction)> outwardNormal;
};

class Geometry {
 public:
  static constexpr const char* category = "geometry";
  virtual ~Geometry() = default;
  // Particles on a cubic lattice of spacing dr whose centres lie inside the shape, each with
  // volume dr^3. File geometries ignore dr for positions and read volumes from the file.
  virtual ParticleCloud fill(Real dr) const = 0;
  // Volume of the shape (m^3), to estimate the particle count before filling; 0 if unknown.
  virtual Real volume() const = 0;
  // Whether a point lies inside (inclusive within a tolerance of 1e-9 of the shape's size).
  virtual bool contains(const Vec3& p) const = 0;
};

using GeometryRegistry = Registry<Geometry>;

// Reads particles from a CSV file (header x,y,z[,volume], metres) or a VTU file (points and an
// optional point-data array "volume"). Throws InputError naming file, line and value for
// unreadable, non-finite or duplicate particles.
ParticleCloud readParticleFile(const std::string& path, Real defaultVolume);

}  // namespace tlsph
