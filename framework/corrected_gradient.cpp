#include "framework/corrected_gradient.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <sstream>

#include "framework/errors.hpp"

namespace tlsph {

namespace {

// A float 3-vector by its bits: equal keys are equal values (and -0 differs from +0, which
// only costs a table entry).
using GradientKey = std::array<std::uint32_t, 3>;

GradientKey keyOf(const GradientVector& g) {
  GradientKey key;
  std::memcpy(key.data(), g.data(), sizeof key);
  return key;
}

// The stored (single-precision) gradient at rij = X_i - X_j. Out of line, so that both passes
// of build() run the same instructions: Kernel::gradient is inline, and two inlined copies may
// be contracted into FMAs differently, which would round differently.
[[gnu::noinline]] GradientVector roundedGradient(const Kernel& kernel, const Vec3& rij) {
  return kernel.gradient(rij).cast<float>();
}

// An open-addressing map of at most CorrectedGradient::kMaxTable keys to their insertion
// ranks: the build's per-thread collection of distinct gradients, then the key -> table index
// map (keys inserted in table order).
class GradientDictionary {
 public:
  static constexpr std::size_t kSlots = 4 * CorrectedGradient::kMaxTable;
  GradientDictionary() : used_(kSlots, 0), keys_(kSlots), values_(kSlots) {}
  // Inserts key; false when the map is full and key is new.
  bool insert(const GradientKey& key) {
    const std::size_t s = slot(key);
    if (used_[s]) return true;
    if (size_ == CorrectedGradient::kMaxTable) return false;
    used_[s] = 1, keys_[s] = key, values_[s] = static_cast<std::uint8_t>(size_++);
    return true;
  }
  // The rank of a key that was inserted.
  std::uint8_t rank(const GradientKey& key) const { return values_[slot(key)]; }
  std::vector<GradientKey> keys() const {
    std::vector<GradientKey> out;
    for (std::size_t s = 0; s < kSlots; ++s)
      if (used_[s]) out.push_back(keys_[s]);
    return out;
  }

 private:
  // The slot holding key, or the empty slot where it belongs (the set is at most 1/4 full).
  std::size_t slot(const GradientKey& key) const {
    std::uint32_t h = key[0] * 0x9E3779B1u ^ key[1] * 0x85EBCA77u ^ key[2] * 0xC2B2AE3Du;
    h ^= h >> 15;
    std::size_t s = h % kSlots;
    while (used_[s] && keys_[s] != key) s = (s + 1) % kSlots;
    return s;
  }
  std::vector<std::uint8_t> used_;
  std::vector<GradientKey> keys_;
  std::vector<std::uint8_t> values_;
  std::size_t size_ = 0;
};

}  // namespace

CorrectedGradient CorrectedGradient::build(const std::vector<Vec3>& X, const std::vector<Real>& V,
                                           const NeighbourGraph& graph, const Kernel& kernel,
                                           const std::string& bodyName) {
  const Index n = static_cast<Index>(X.size());
  CorrectedGradient cg;
  cg.Linv.resize(n);
  auto rawGradient = [&](Index i, Offset k) {
    return roundedGradient(kernel, X[i] - X[graph.neighbours[k]]);
  };
  // Pass 1: the distinct values, up to kMaxTable + 1, without storing any (at 10^6 particles
  // the plain array is 0.6 GB, which would set the run's peak memory if built and then
  // compacted). Each thread collects its own; the table is their union, sorted by bits so that
  // it does not depend on the thread count.
  bool fits = true;
  std::vector<GradientKey> keys;
#pragma omp parallel
  {
    GradientDictionary mine;
    bool ok = true;
#pragma omp for schedule(static)
    for (Index i = 0; i < n; ++i)
      for (Offset k = graph.begin(i); ok && k < graph.end(i); ++k)
        ok = mine.insert(keyOf(rawGradient(i, k)));
#pragma omp critical
    {
      fits = fits && ok;
      const std::vector<GradientKey> found = mine.keys();
      keys.insert(keys.end(), found.begin(), found.end());
    }
  }
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  fits = fits && keys.size() <= kMaxTable && graph.numPairs() > 0;
  // Pass 2: the pairs' indices into the table (compact), or their values (plain). Every value
  // is in the table: pass 1 saw each pair's value through the same out-of-line call.
  if (fits) {
    GradientDictionary index;
    for (const GradientKey& key : keys) {
      index.insert(key);
      GradientVector g;
      std::memcpy(g.data(), key.data(), sizeof key);
      cg.table.push_back({g[0], g[1], g[2], 0.0});
    }
    cg.id.resize(graph.numPairs());
#pragma omp parallel for schedule(static)
    for (Index i = 0; i < n; ++i)
      for (Offset k = graph.begin(i); k < graph.end(i); ++k)
        cg.id[k] = index.rank(keyOf(rawGradient(i, k)));
  } else {
    cg.grad.resize(graph.numPairs());
#pragma omp parallel for schedule(static)
    for (Index i = 0; i < n; ++i)
      for (Offset k = graph.begin(i); k < graph.end(i); ++k) cg.grad[k] = rawGradient(i, k);
  }
  // The first singular particle found, reported after the parallel loop.
  Index bad = -1;
  // L is summed from the stored (rounded) values in a pass of its own: in one loop with the
  // store, GCC 12 at -O3 forwarded the unrounded double into L (a float store and reload in
  // the same iteration did not round), and the patch test then failed at 1e-8, the float
  // precision.
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    Mat3 L = Mat3::Zero();
    for (Offset k = graph.begin(i); k < graph.end(i); ++k) {
      const Index j = graph.neighbours[k];
      L += V[j] * cg.g(k) * (X[j] - X[i]).transpose();  // the rounded g every consumer reads
    }
    // A well-posed L has eigenvalues of order 1 (it is I for a full, uniform neighbourhood);
    // the condition test rejects flat or nearly empty neighbourhoods.
    const Real det = L.determinant();
    if (!(std::abs(det) > 1e-6) || !std::isfinite(det)) {
#pragma omp critical
      if (bad < 0 || i < bad) bad = i;
      cg.Linv[i] = Mat3::Identity();
    } else {
      cg.Linv[i] = L.inverse();
    }
  }
  if (bad >= 0) {
    std::ostringstream os;
    os << "body '" << bodyName << "': the kernel correction matrix of particle " << bad
       << " at X = (" << X[bad].transpose() << ") m is singular: it has " << graph.degree(bad)
       << " neighbours within 2h = " << kernel.support()
       << " m, not enough for a 3D gradient (increase smoothing_ratio, or the body is thinner "
          "than the kernel support in some direction)";
    throw SetupError(os.str());
  }
  return cg;
}

Mat3 CorrectedGradient::vectorGradient(Index i, const std::vector<Vec3>& u,
                                       const std::vector<Real>& V,
                                       const NeighbourGraph& graph) const {
  Mat3 A = Mat3::Zero();
  for (Offset k = graph.begin(i); k < graph.end(i); ++k) {
    const Index j = graph.neighbours[k];
    A += V[j] * (u[j] - u[i]) * g(k).transpose();
  }
  return A * Linv[i].transpose();
}

}  // namespace tlsph
