#include "framework/body.hpp"

#include <algorithm>
#include <limits>

namespace tlsph {

Schema Body::materialSchema() {
  Schema s("material",
           "A material: its reference density and one section per physics that uses it. Each "
           "section is validated by the module that reads it.");
  s.string("name", "name the bodies refer to");
  s.real("density", "kg/m^3", "reference (initial) mass density rho0").positive();
  s.section("elastic", "elastic constants, read by the mechanics module").optional()
      .documentedBy("elastic");
  s.section("flow_stress", "plastic flow stress model (type: johnson-cook, tabulated, ...)")
      .optional().documentedBy("flow-stress");
  s.section("eos", "equation of state for the pressure (type: linear, mie-gruneisen)")
      .optional().documentedBy("eos");
  s.section("thermal", "thermal properties, read by the thermal module and the exchanges")
      .optional().documentedBy("thermal-material");
  return s;
}

Body::Body(std::string name, ParticleCloud cloud, Real spacing, Real smoothingRatio,
           KernelType kernel, Input material, Real initialTemperature)
    : fields(name, cloud.X.size()),
      name_(std::move(name)),
      spacing_(spacing),
      kernel_(kernel, smoothingRatio * spacing),
      density_(material.real("density")),
      initialTemperature_(initialTemperature),
      material_(std::move(material)),
      shapeNormal_(std::move(cloud.outwardNormal)) {
  X_ = &fields.declare<Vec3>(field::kReferencePosition, "framework", "m", Vec3::Zero(), false);
  x_ = &fields.declare<Vec3>(field::kPosition, "framework", "m", Vec3::Zero(), false);
  V_ = &fields.declare<Real>(field::kVolume, "framework", "m^3", 0.0, false);
  m_ = &fields.declare<Real>(field::kMass, "framework", "kg", 0.0, false);
  *X_ = cloud.X;
  *x_ = cloud.X;
  *V_ = cloud.V;
  for (std::size_t i = 0; i < cloud.V.size(); ++i) (*m_)[i] = density_ * cloud.V[i];
  std::vector<Index> all(size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<Index>(i);
  sets_["all"] = std::move(all);
}

void Body::addSet(const std::string& name, std::vector<Index> particles) {
  sets_[name] = std::move(particles);
}

const std::vector<Index>& Body::set(const std::string& name, const Input& where,
                                    const std::string& key) const {
  auto it = sets_.find(name);
  if (it == sets_.end()) {
    std::string known;
    for (const auto& [k, v] : sets_) known += (known.empty() ? "" : ", ") + k;
    where.fail(key, "'" + name + "'", "a particle set of body '" + name_ + "': one of " + known);
  }
  if (it->second.empty())
    where.fail(key, "'" + name + "' (no particle of body '" + name_ + "' lies in its region)",
               "a non-empty particle set");
  return it->second;
}

void Body::buildReference() {
  graph_ = NeighbourGraph::build(X(), kernel_.support());
  gradient_ = CorrectedGradient::build(X(), V(), graph_, kernel_, name_);
  uniformVolume_ = commonValue(V());
}

Real commonValue(const std::vector<Real>& a) {
  const bool common =
      !a.empty() && std::all_of(a.begin(), a.end(), [&](Real v) { return v == a.front(); });
  return common ? a.front() : 0.0;
}

std::pair<Real, Real> Body::referenceExtent(const Vec3& axis) const {
  Real lo = std::numeric_limits<Real>::infinity(), hi = -lo;
  for (const Vec3& p : X()) lo = std::min(lo, p.dot(axis)), hi = std::max(hi, p.dot(axis));
  return {lo, hi};
}

}  // namespace tlsph
