// Axis-aligned box, as a body (lattice fill) or a region (particle selection).
#include <cmath>
#include <sstream>

#include "framework/geometry.hpp"

namespace tlsph {
namespace {

class BoxGeometry : public Geometry {
 public:
  static Schema schema() {
    Schema s("box", "Axis-aligned box between two corners.");
    s.vec3("min", "m", "corner with the smallest coordinates");
    s.vec3("max", "m", "corner with the largest coordinates");
    return s;
  }
  explicit BoxGeometry(const Input& in) : lo_(in.vec3("min")), hi_(in.vec3("max")) {
    for (int d = 0; d < 3; ++d)
      if (!(hi_[d] >= lo_[d])) {
        std::ostringstream found;
        found.precision(12);
        found << "max[" << d << "] = " << hi_[d] << " m below min[" << d << "] = " << lo_[d]
              << " m";
        in.fail("max", found.str(), "max >= min in every direction");
      }
  }

  // The box is split into round(L/dr) layers per direction so that the faces are exact and the
  // particle volumes add up to the box volume.
  ParticleCloud fill(Real dr) const override {
    ParticleCloud c;
    long n[3];
    Real step[3];
    for (int d = 0; d < 3; ++d) {
      n[d] = std::max(1L, std::lround((hi_[d] - lo_[d]) / dr));
      step[d] = (hi_[d] - lo_[d]) / n[d];
    }
    const Real v = step[0] * step[1] * step[2];
    for (long k = 0; k < n[2]; ++k)
      for (long j = 0; j < n[1]; ++j)
        for (long i = 0; i < n[0]; ++i) {
          c.X.emplace_back(lo_[0] + (i + 0.5) * step[0], lo_[1] + (j + 0.5) * step[1],
                           lo_[2] + (k + 0.5) * step[2]);
          c.V.push_back(v);
        }
    // The lattice's faces are the box's: each lies on the face of its own direction.
    c.outwardNormal = [](const Vec3&, const Vec3& direction) { return direction; };
    return c;
  }

  Real volume() const override { return (hi_ - lo_).prod(); }
  bool contains(const Vec3& p) const override {
    const Real tol = 1e-9 * std::max(1e-12, (hi_ - lo_).norm());
    return (p.array() >= lo_.array() - tol).all() && (p.array() <= hi_.array() + tol).all();
  }

 private:
  Vec3 lo_, hi_;
};

}  // namespace
TLSPH_REGISTER(GeometryRegistry, BoxGeometry, "box")
}  // namespace tlsph
