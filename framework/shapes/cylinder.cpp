// Solid cylinder with an arbitrary axis, as a body or a region.
#include <cmath>
#include <numbers>

#include "framework/geometry.hpp"
#include "framework/shapes/frame.hpp"

namespace tlsph {
namespace {

class CylinderGeometry : public Geometry {
 public:
  static Schema schema() {
    Schema s("cylinder", "Solid circular cylinder from its base centre along an axis.");
    s.vec3("base", "m", "centre of the base face").defaultValue("[0, 0, 0]");
    s.vec3("axis", "1", "direction of the axis (normalised here)")
        .defaultValue("[0, 0, 1]")
        .nonZero();
    s.real("radius", "m", "radius").positive();
    s.real("length", "m", "length along the axis").positive();
    return s;
  }
  explicit CylinderGeometry(const Input& in)
      : base_(in.vec3("base")), frame_(in.vec3("axis")), radius_(in.real("radius")),
        length_(in.real("length")) {}

  // Axial layers: round(L/dr), so both end faces are exact. In each layer a square lattice of
  // spacing dr centred on the axis, keeping centres inside the radius. Volumes are scaled so that
  // they add up to the exact cylinder volume (mass is then exact).
  ParticleCloud fill(Real dr) const override {
    ParticleCloud c;
    const long nz = std::max(1L, std::lround(length_ / dr));
    const Real dz = length_ / nz;
    const long nr = static_cast<long>(std::ceil(radius_ / dr)) + 1;
    std::vector<std::pair<Real, Real>> layer;
    for (long j = -nr; j < nr; ++j)
      for (long i = -nr; i < nr; ++i) {
        const Real a = (i + 0.5) * dr, b = (j + 0.5) * dr;
        if (a * a + b * b < radius_ * radius_) layer.emplace_back(a, b);
      }
    const Real v = std::numbers::pi * radius_ * radius_ * dz / static_cast<Real>(layer.size());
    for (long k = 0; k < nz; ++k)
      for (const auto& [a, b] : layer) {
        c.X.push_back(base_ + a * frame_.e1 + b * frame_.e2 + (k + 0.5) * dz * frame_.axis);
        c.V.push_back(v);
      }
    // A face along the axis lies on an end face, any other on the mantle.
    c.outwardNormal = [base = base_, frame = frame_](const Vec3& p,
                                                     const Vec3& direction) -> Vec3 {
      const Real along = direction.dot(frame.axis);
      if (std::abs(along) > 0.5) return along > 0 ? frame.axis : Vec3(-frame.axis);
      const Vec3 d = p - base;
      const Vec3 radial = d - d.dot(frame.axis) * frame.axis;
      return radial.norm() > 0 ? Vec3(radial.normalized()) : direction;
    };
    return c;
  }

  Real volume() const override { return std::numbers::pi * radius_ * radius_ * length_; }
  bool contains(const Vec3& p) const override {
    const Real tol = 1e-9 * std::max(radius_, length_);
    const Vec3 d = p - base_;
    const Real z = d.dot(frame_.axis);
    const Real r = (d - z * frame_.axis).norm();
    return z >= -tol && z <= length_ + tol && r <= radius_ + tol;
  }

 private:
  Vec3 base_;
  AxisFrame frame_;
  Real radius_, length_;
};

}  // namespace
TLSPH_REGISTER(GeometryRegistry, CylinderGeometry, "cylinder")
}  // namespace tlsph
