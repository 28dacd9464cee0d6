#include "framework/kernel.hpp"

#include <cmath>
#include <numbers>

#include "framework/errors.hpp"

namespace tlsph {

KernelType kernelTypeFromName(const std::string& name) {
  if (name == "wendland-c2") return KernelType::WendlandC2;
  if (name == "cubic-spline") return KernelType::CubicSpline;
  throw InputError("unknown kernel '" + name + "', expected wendland-c2 or cubic-spline");
}

const char* kernelName(KernelType type) {
  return type == KernelType::WendlandC2 ? "wendland-c2" : "cubic-spline";
}

Kernel::Kernel(KernelType type, Real h) : type_(type), h_(h) {
  const Real pi = std::numbers::pi;
  norm_ = (type == KernelType::WendlandC2 ? 21.0 / (16.0 * pi) : 1.0 / pi) / (h * h * h);
  invH_ = 1.0 / h;
  normOverH_ = norm_ / h;
}

}  // namespace tlsph
