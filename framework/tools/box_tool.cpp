// A rigid axis-aligned box (a die, a bar, an anvil).
#include "framework/tool.hpp"

namespace tlsph {
namespace {

class BoxTool : public Tool {
 public:
  static Schema schema() {
    Schema s = baseSchema("box-tool", "Rigid axis-aligned box.");
    s.vec3("min", "m", "corner with the smallest coordinates at t = 0");
    s.vec3("max", "m", "corner with the largest coordinates at t = 0");
    return s;
  }
  explicit BoxTool(const Input& in) : Tool(in), lo_(in.vec3("min")), hi_(in.vec3("max")) {
    if (!((hi_ - lo_).array() > 0).all()) in.fail("max", "max <= min", "max > min in x, y and z");
  }
  // Exact signed distance of a box; the normal is that of the nearest face (outside) or of the
  // face of least penetration (inside).
  Real signedDistance(const Vec3& p0, Vec3& normal) const override {
    const Vec3 p = p0 - displacement();
    const Vec3 c = 0.5 * (lo_ + hi_), half = 0.5 * (hi_ - lo_);
    const Vec3 q = (p - c).cwiseAbs() - half;
    if ((q.array() <= 0).all()) {
      int axis;
      const Real d = q.maxCoeff(&axis);
      normal = Vec3::Zero();
      normal[axis] = p[axis] >= c[axis] ? 1.0 : -1.0;
      return d;
    }
    const Vec3 outside = q.cwiseMax(0.0);
    Vec3 dir;
    for (int k = 0; k < 3; ++k) dir[k] = (p[k] >= c[k] ? 1.0 : -1.0) * outside[k];
    normal = dir.normalized();
    return outside.norm();
  }

 private:
  Vec3 lo_, hi_;
};

}  // namespace
TLSPH_REGISTER(ToolRegistry, BoxTool, "box")
}  // namespace tlsph
