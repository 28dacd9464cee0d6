// An infinite rigid plane (a wall, a flat die). The tool fills the half-space behind the plane:
// points with (p - point) . normal < 0 are inside it.
#include "framework/tool.hpp"

namespace tlsph {
namespace {

class PlaneTool : public Tool {
 public:
  static Schema schema() {
    Schema s = baseSchema("plane", "Infinite rigid plane; the tool is the half-space behind it.");
    s.vec3("point", "m", "a point of the plane at t = 0");
    s.vec3("normal", "1", "normal pointing out of the tool, towards the bodies").nonZero();
    return s;
  }
  explicit PlaneTool(const Input& in) : Tool(in), point_(in.vec3("point")), n_(in.vec3("normal")) {
    n_.normalize();
  }
  Real signedDistance(const Vec3& p, Vec3& normal) const override {
    normal = n_;
    return (p - point_ - displacement()).dot(n_);
  }
  // p . n - o . n with o the plane's point now: one subtraction per coordinate less than
  // signedDistance. They differ by a few ulps of |p| and |o| (not of the distance: far from
  // the origin the difference cancels), which is what Tool allows the screening.
  void signedDistances(const Vec3* p, std::size_t n, Real* d) const override {
    const Vec3 o = point_ + displacement();
    const Real nx = n_.x(), ny = n_.y(), nz = n_.z();
    const Real offset = o.dot(n_);
    for (std::size_t k = 0; k < n; ++k)
      d[k] = p[k].x() * nx + p[k].y() * ny + p[k].z() * nz - offset;
  }

 private:
  Vec3 point_, n_;
};

}  // namespace
TLSPH_REGISTER(ToolRegistry, PlaneTool, "plane")
}  // namespace tlsph
