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
}

Real Kernel::value(Real r) const {
  const Real q = r / h_;
  if (q >= 2.0) return 0.0;
  if (type_ == KernelType::WendlandC2) {
    const Real a = 1.0 - 0.5 * q;
    return norm_ * a * a * a * a * (2.0 * q + 1.0);
  }
  if (q < 1.0) return norm_ * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
  const Real b = 2.0 - q;
  return norm_ * 0.25 * b * b * b;
}

Real Kernel::derivative(Real r) const {
  const Real q = r / h_;
  if (q >= 2.0) return 0.0;
  if (type_ == KernelType::WendlandC2) {
    const Real a = 1.0 - 0.5 * q;
    return -norm_ / h_ * 5.0 * q * a * a * a;
  }
  if (q < 1.0) return norm_ / h_ * (-3.0 * q + 2.25 * q * q);
  const Real b = 2.0 - q;
  return -norm_ / h_ * 0.75 * b * b;
}

Vec3 Kernel::gradient(const Vec3& rij) const {
  const Real r = rij.norm();
  if (r <= 0.0 || r >= support()) return Vec3::Zero();
  return (derivative(r) / r) * rij;
}

}  // namespace tlsph
