#include "framework/morton_order.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace tlsph {
namespace {

// Spreads the low 21 bits of v so that bit b lands on bit 3b.
std::uint64_t spread3(std::uint64_t v) {
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffULL;
  v = (v | v << 16) & 0x1f0000ff0000ffULL;
  v = (v | v << 8) & 0x100f00f00f00f00fULL;
  v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
  v = (v | v << 2) & 0x1249249249249249ULL;
  return v;
}

}  // namespace

std::uint64_t mortonKey(std::uint32_t ix, std::uint32_t iy, std::uint32_t iz) {
  return spread3(ix) | spread3(iy) << 1 | spread3(iz) << 2;
}

std::vector<std::size_t> mortonOrder(const std::vector<Vec3>& X, Real cell) {
  std::vector<std::size_t> order(X.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  if (X.empty() || !(cell > 0.0)) return order;
  Vec3 lo = X[0];
  for (const Vec3& p : X) lo = lo.cwiseMin(p);
  // 2^21 cells per axis: 2e6 spacings, beyond any shared-memory body; clamp keeps the key
  // well-defined (if coarser) for a body that is not.
  constexpr Real kMax = (1 << 21) - 1;
  std::vector<std::uint64_t> key(X.size());
  for (std::size_t i = 0; i < X.size(); ++i) {
    std::uint32_t c[3];
    for (int d = 0; d < 3; ++d)
      c[d] = static_cast<std::uint32_t>(std::clamp(std::floor((X[i](d) - lo(d)) / cell + 0.5), 0.0, kMax));
    key[i] = mortonKey(c[0], c[1], c[2]);
  }
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return key[a] < key[b]; });
  return order;
}

void sortAlongMortonCurve(ParticleCloud& cloud, Real cell) {
  const std::vector<std::size_t> order = mortonOrder(cloud.X, cell);
  std::vector<Vec3> X;
  std::vector<Real> V;
  X.reserve(order.size());
  V.reserve(order.size());
  for (std::size_t k : order) {
    X.push_back(cloud.X[k]);
    V.push_back(cloud.V[k]);
  }
  // Only the particles move: the rest of the cloud (the shape's normal) stays.
  cloud.X = std::move(X);
  cloud.V = std::move(V);
}

}  // namespace tlsph
