#include "physics/mechanics/artificial_viscosity.hpp"

namespace tlsph {

ArtificialViscosity::ArtificialViscosity(const Body& body, Real alpha, Real beta)
    : alpha_(alpha), beta_(beta), h_(body.h()) {
  if (alpha <= 0.0 && beta <= 0.0) return;
  // |g_ij| = |dW/dr|: the raw kernel gradients are already stored per pair.
  const std::vector<Vec3>& g = body.gradient().grad;
  slope_.resize(g.size());
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < g.size(); ++k) slope_[k] = g[k].norm();
}

}  // namespace tlsph
