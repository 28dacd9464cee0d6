#pragma once
// An irregular cloud from a lattice fill, as a particle file would give: every point moved by
// up to `amplitude` (m) in each direction, seeded. Its kernel gradients are all distinct, so a
// body built on it stores them in the plain form of CorrectedGradient, where a lattice gets
// the compact one (framework/corrected_gradient.hpp).
#include <random>

#include "framework/geometry.hpp"

namespace tlsph::testing {

inline void jitter(ParticleCloud& cloud, Real amplitude, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<Real> u(-amplitude, amplitude);
  for (Vec3& X : cloud.X) X += Vec3(u(gen), u(gen), u(gen));
}

}  // namespace tlsph::testing
