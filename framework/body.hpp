#pragma once
// A deformable body: its particles, its material section, its static reference-configuration
// data (neighbour graph, kernel gradients, correction matrices) and its named particle sets.
// Modules add their own fields to `fields`.
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "framework/corrected_gradient.hpp"
#include "framework/fields.hpp"
#include "framework/geometry.hpp"
#include "framework/input.hpp"
#include "framework/kernel.hpp"
#include "framework/neighbour_graph.hpp"

namespace tlsph {

// The value every entry of `a` has (bit for bit), or 0 when they differ or `a` is empty: a
// lattice body's volumes and masses, which the pair loops then take out of their sums.
Real commonValue(const std::vector<Real>& a);

// Names of the fields every body has, declared by the framework.
namespace field {
inline constexpr const char* kReferencePosition = "reference_position";  // X (m)
inline constexpr const char* kPosition = "position";                     // x (m)
inline constexpr const char* kVolume = "volume";                         // V, reference (m^3)
inline constexpr const char* kMass = "mass";                             // m = rho0 V (kg)
}  // namespace field

class Body {
 public:
  // `material` is the validated material section (see Body::materialSchema()).
  Body(std::string name, ParticleCloud cloud, Real spacing, Real smoothingRatio,
       KernelType kernel, Input material, Real initialTemperature);

  const std::string& name() const { return name_; }
  std::size_t size() const { return fields.size(); }
  Real spacing() const { return spacing_; }
  const Kernel& kernel() const { return kernel_; }
  Real h() const { return kernel_.h(); }
  Real density() const { return density_; }  // reference density rho0 (kg/m^3)
  Real initialTemperature() const { return initialTemperature_; }  // K
  const Input& material() const { return material_; }

  const NeighbourGraph& graph() const { return graph_; }
  const CorrectedGradient& gradient() const { return gradient_; }

  std::vector<Vec3>& X() { return *X_; }
  const std::vector<Vec3>& X() const { return *X_; }
  std::vector<Vec3>& x() { return *x_; }
  const std::vector<Vec3>& x() const { return *x_; }
  const std::vector<Real>& V() const { return *V_; }
  // V_i when every particle has the same reference volume (bit for bit, as a lattice fill
  // gives), else 0; set by buildReference. The pair loops then take V out of their sums.
  Real uniformVolume() const { return uniformVolume_; }
  const std::vector<Real>& m() const { return *m_; }
  // The smallest and largest X . axis over the particle centres (m), for a unit axis: the
  // metrics check their specimen's dimensions against it at set-up.
  std::pair<Real, Real> referenceExtent(const Vec3& axis) const;
  // The filled shape's outward normal over a lattice face (ParticleCloud::outwardNormal);
  // empty for a body read from a particle file.
  const std::function<Vec3(const Vec3&, const Vec3&)>& shapeNormal() const {
    return shapeNormal_;
  }

  // Named particle sets (boundary conditions, probes). "all" always exists.
  void addSet(const std::string& name, std::vector<Index> particles);
  bool hasSet(const std::string& name) const { return sets_.count(name) != 0; }
  // The set `name`; an InputError at `where` (the key that asked for it) when absent or empty.
  const std::vector<Index>& set(const std::string& name, const Input& where,
                                const std::string& key) const;
  const std::map<std::string, std::vector<Index>>& sets() const { return sets_; }

  // Builds the neighbour graph and the corrected gradients; called once after construction.
  void buildReference();

  static Schema materialSchema();

  FieldStore fields;
  // Initial velocity of every particle (m/s), from the case's body section; read by the module
  // that owns the velocity field.
  Vec3 initialVelocity = Vec3::Zero();

 private:
  std::string name_;
  Real spacing_;
  Kernel kernel_;
  Real density_;
  Real initialTemperature_;
  Input material_;
  NeighbourGraph graph_;
  CorrectedGradient gradient_;
  Real uniformVolume_ = 0.0;
  std::vector<Vec3>* X_;
  std::vector<Vec3>* x_;
  std::vector<Real>* V_;
  std::vector<Real>* m_;
  std::map<std::string, std::vector<Index>> sets_;
  std::function<Vec3(const Vec3&, const Vec3&)> shapeNormal_;
};

}  // namespace tlsph
