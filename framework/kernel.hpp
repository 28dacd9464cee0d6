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
  Real value(Real r) const;       // W(r), normalised so its integral over R^3 is 1
  Real derivative(Real r) const;  // dW/dr
  // grad_{X_i} W(|X_i - X_j|) for rij = X_i - X_j; zero at rij = 0 and outside the support.
  Vec3 gradient(const Vec3& rij) const;

 private:
  KernelType type_;
  Real h_;
  Real norm_;  // dimensional normalisation constant (1/h^3 included)
};

}  // namespace tlsph
