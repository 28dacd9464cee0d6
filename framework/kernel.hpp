#pragma once
// SPH smoothing kernels in 3D with support radius 2h: Wendland C2 (default; positive Fourier
// transform, so no pairing instability) and the cubic B-spline.
#include <string>

#include "framework/types.hpp"

namespace tlsph {

enum class KernelType { WendlandC2, CubicSpline };
KernelType kernelTypeFromName(const std::string& name);  // "wendland-c2" | "cubic-spline"
const char* kernelName(KernelType type);

class Kernel {
 public:
  Kernel(KernelType type, Real h);
  KernelType type() const { return type_; }
  Real h() const { return h_; }
  Real support() const { return 2.0 * h_; }
  // Inline: set-up loops over every pair of a million-particle body call these.
  Real value(Real r) const {  // W(r), normalised so its integral over R^3 is 1
    const Real q = r * invH_;
    if (q >= 2.0) return 0.0;
    if (type_ == KernelType::WendlandC2) {
      const Real a = 1.0 - 0.5 * q;
      return norm_ * a * a * a * a * (2.0 * q + 1.0);
    }
    if (q < 1.0) return norm_ * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
    const Real b = 2.0 - q;
    return norm_ * 0.25 * b * b * b;
  }
  Real derivative(Real r) const {  // dW/dr
    const Real q = r * invH_;
    if (q >= 2.0) return 0.0;
    if (type_ == KernelType::WendlandC2) {
      const Real a = 1.0 - 0.5 * q;
      return -5.0 * normOverH_ * q * a * a * a;
    }
    if (q < 1.0) return normOverH_ * (-3.0 * q + 2.25 * q * q);
    const Real b = 2.0 - q;
    return -normOverH_ * 0.75 * b * b;
  }
  // grad_{X_i} W(|X_i - X_j|) for rij = X_i - X_j; zero at rij = 0 and outside the support.
  Vec3 gradient(const Vec3& rij) const {
    const Real r = rij.norm();
    if (r <= 0.0 || r >= support()) return Vec3::Zero();
    return (derivative(r) / r) * rij;
  }

 private:
  KernelType type_;
  Real h_;
  Real norm_;  // dimensional normalisation constant (1/h^3 included)
  Real invH_, normOverH_;  // 1/h and norm/h, so that the inline evaluations do not divide
};

}  // namespace tlsph
