// Solid sphere, as a body or a region.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "framework/geometry.hpp"

namespace tlsph {
namespace {

class SphereGeometry : public Geometry {
 public:
  static Schema schema() {
    Schema s("sphere", "Solid sphere. As a body: a cubic lattice of the spacing, centred on the "
                       "centre, its particle volumes scaled to add up to the sphere's volume.");
    s.vec3("center", "m", "centre");
    s.real("radius", "m", "radius").positive();
    return s;
  }
  explicit SphereGeometry(const Input& in) : c_(in.vec3("center")), r_(in.real("radius")) {}

  // The lattice cells inside the sphere, with volumes scaled so that they add up to the exact
  // sphere volume, as the box and the cylinder do: with dr^3 each, a 56-particle sphere had
  // 14 % too much mass (measured 1.139 at r 2.5 mm, dr 1.1 mm; 1.033 at r 4 mm).
  ParticleCloud fill(Real dr) const override {
    ParticleCloud cloud;
    const long n = static_cast<long>(std::ceil(r_ / dr)) + 1;
    for (long k = -n; k < n; ++k)
      for (long j = -n; j < n; ++j)
        for (long i = -n; i < n; ++i) {
          const Vec3 p = c_ + dr * Vec3(i + 0.5, j + 0.5, k + 0.5);
          if ((p - c_).norm() < r_) cloud.X.push_back(p);
        }
    const auto count = std::max<std::size_t>(1, cloud.X.size());
    cloud.V.assign(cloud.X.size(), volume() / static_cast<Real>(count));
    cloud.outwardNormal = [c = c_](const Vec3& p, const Vec3& direction) -> Vec3 {
      const Vec3 d = p - c;
      return d.norm() > 0 ? Vec3(d.normalized()) : direction;
    };
    return cloud;
  }
  Real volume() const override { return 4.0 / 3.0 * std::numbers::pi * r_ * r_ * r_; }
  bool contains(const Vec3& p) const override { return (p - c_).norm() <= r_ * (1 + 1e-9); }

 private:
  Vec3 c_;
  Real r_;
};

}  // namespace
TLSPH_REGISTER(GeometryRegistry, SphereGeometry, "sphere")
}  // namespace tlsph
