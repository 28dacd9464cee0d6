// A rigid finite cylinder (a punch, a roller).
#include "framework/shapes/frame.hpp"
#include "framework/tool.hpp"

namespace tlsph {
namespace {

class CylinderTool : public Tool {
 public:
  static Schema schema() {
    Schema s = baseSchema("cylinder-tool", "Rigid finite cylinder.");
    s.vec3("base", "m", "centre of the base face at t = 0");
    s.vec3("axis", "1", "axis direction").defaultValue("[0, 0, 1]").nonZero();
    s.real("radius", "m", "radius").positive();
    s.real("length", "m", "length along the axis").positive();
    return s;
  }
  explicit CylinderTool(const Input& in)
      : Tool(in), base_(in.vec3("base")), frame_(in.vec3("axis")), r_(in.real("radius")),
        len_(in.real("length")) {}

  // Signed distance of a capped cylinder in its (radial, axial) half-plane.
  Real signedDistance(const Vec3& p0, Vec3& normal) const override {
    const Vec3 d = p0 - displacement() - base_;
    const Real z = d.dot(frame_.axis);
    const Vec3 radial = d - z * frame_.axis;
    const Real r = radial.norm();
    const Vec3 er = r > 0 ? Vec3(radial / r) : frame_.e1;
    const Real qr = r - r_;
    const Real qz = std::abs(z - 0.5 * len_) - 0.5 * len_;
    const Vec3 ez = (z >= 0.5 * len_ ? 1.0 : -1.0) * frame_.axis;
    if (qr <= 0 && qz <= 0) {
      normal = qr > qz ? er : ez;
      return std::max(qr, qz);
    }
    const Real a = std::max(qr, 0.0), b = std::max(qz, 0.0);
    normal = (a * er + b * ez).normalized();
    return std::hypot(a, b);
  }

 private:
  Vec3 base_;
  AxisFrame frame_;
  Real r_, len_;
};

}  // namespace
TLSPH_REGISTER(ToolRegistry, CylinderTool, "cylinder")
}  // namespace tlsph
