// Solid sphere, as a body or a region.
#include <cmath>

#include "framework/geometry.hpp"

namespace tlsph {
namespace {

class SphereGeometry : public Geometry {
 public:
  static Schema schema() {
    Schema s("sphere", "Solid sphere.");
    s.vec3("center", "m", "centre");
    s.real("radius", "m", "radius").positive();
    return s;
  }
  explicit SphereGeometry(const Input& in) : c_(in.vec3("center")), r_(in.real("radius")) {}

  ParticleCloud fill(Real dr) const override {
    ParticleCloud cloud;
    const long n = static_cast<long>(std::ceil(r_ / dr)) + 1;
    for (long k = -n; k < n; ++k)
      for (long j = -n; j < n; ++j)
        for (long i = -n; i < n; ++i) {
          const Vec3 p = c_ + dr * Vec3(i + 0.5, j + 0.5, k + 0.5);
          if ((p - c_).norm() < r_) {
            cloud.X.push_back(p);
            cloud.V.push_back(dr * dr * dr);
          }
        }
    return cloud;
  }
  Real volume() const override { return 4.0 / 3.0 * 3.14159265358979 * r_ * r_ * r_; }
  bool contains(const Vec3& p) const override { return (p - c_).norm() <= r_ * (1 + 1e-9); }

 private:
  Vec3 c_;
  Real r_;
};

}  // namespace
TLSPH_REGISTER(GeometryRegistry, SphereGeometry, "sphere")
}  // namespace tlsph
