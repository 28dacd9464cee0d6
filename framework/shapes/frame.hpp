#pragma once
// An orthonormal frame (e1, e2, axis) around a unit axis, for shapes with an arbitrary axis.
#include "framework/types.hpp"

namespace tlsph {

struct AxisFrame {
  Vec3 e1, e2, axis;
  explicit AxisFrame(const Vec3& a) : axis(a.normalized()) {
    const Vec3 trial = std::abs(axis.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
    e1 = (trial - trial.dot(axis) * axis).normalized();
    e2 = axis.cross(e1);
  }
};

}  // namespace tlsph
