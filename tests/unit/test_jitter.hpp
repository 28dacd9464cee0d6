#pragma once
// An irregular cloud from a lattice fill, as a particle file would give: every point moved by
// up to `amplitude` (m) in each direction, seeded. Its kernel gradients are all distinct, so a
// body built on it stores them in the plain form of CorrectedGradient, where a lattice gets
// the compact one (framework/corrected_gradient.hpp).
#include <random>

#include "framework/geometry.hpp"

namespace tlsph::testing {

// volumeSpread > 0 also scales each volume by a factor in [1 - spread, 1 + spread] (after
// the positions, so the positions are those of the same seed without it): a cloud of unequal
// volumes, for which the pair loops keep V_j inside their sums (Body::uniformVolume is 0).
inline void jitter(ParticleCloud& cloud, Real amplitude, unsigned seed, Real volumeSpread = 0.0) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<Real> u(-amplitude, amplitude);
  for (Vec3& X : cloud.X) X += Vec3(u(gen), u(gen), u(gen));
  std::uniform_real_distribution<Real> w(-volumeSpread, volumeSpread);
  if (volumeSpread > 0.0)
    for (Real& V : cloud.V) V *= 1.0 + w(gen);
}

}  // namespace tlsph::testing
