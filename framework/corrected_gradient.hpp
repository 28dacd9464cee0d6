#pragma once
// Kernel gradients of the static neighbour graph and their first-order correction (method.md
// §1): L_i = sum_j V_j g_ij (X_j - X_i)^T and gt_ij = L_i^{-1} g_ij, so that
// sum_j V_j (X_j - X_i) gt_ij^T = I and any linear field is differentiated exactly, at free
// surfaces too.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "framework/kernel.hpp"
#include "framework/neighbour_graph.hpp"

namespace tlsph {

// The raw gradients are stored in single precision: they are the largest per-pair data (one
// per directed pair). L_i is summed from the rounded gradients, so the correction stays exact
// (the patch test holds to round-off in double precision): every consumer reads the same
// rounded g_ij.
using GradientVector = Eigen::Vector3f;

// The raw gradients of a body in one of two forms, read the same way through a view (view[k]
// is g_ij of directed pair k):
//  - compact: at most 256 distinct values (a lattice-filled body has one per lattice offset
//    within the support, 56 at h = 1.2 dr), a one-byte index per pair into a table of them;
//  - plain: one value per pair (a body read from an irregular particle file).
// The compact form holds the same values bit for bit (a run gives the same answer to the last
// digit) in 1 byte per pair instead of 12: at 10^6 particles 1.33 KB per particle instead of
// 1.93, and the two mechanics pair loops read 11 bytes per pair less (whole Taylor runs about
// 3 % faster; bench/README.md, twelfth pass).
// component(k, c) is g_ij[c] in double precision. The compact form keeps its table in double
// precision (the floats, exactly), so that the AVX2 pair loops broadcast a component straight
// from memory (a load only) instead of converting a float first (two more instructions per
// component and pair); view[k] gives the float back.
using GradientEntry = std::array<Real, 4>;  // x, y, z, 0
struct CompactGradients {
  const std::uint8_t* id;
  const GradientEntry* table;
  GradientVector operator[](Offset k) const {
    const GradientEntry& t = table[id[k]];
    return GradientVector(static_cast<float>(t[0]), static_cast<float>(t[1]),
                          static_cast<float>(t[2]));
  }
  Real component(Offset k, int c) const { return table[id[k]][c]; }
};
struct PlainGradients {
  const GradientVector* grad;
  const GradientVector& operator[](Offset k) const { return grad[k]; }
  Real component(Offset k, int c) const { return grad[k][c]; }
};

struct CorrectedGradient {
  static constexpr std::size_t kMaxTable = 256;  // distinct values of the compact form
  std::vector<std::uint8_t> id;       // compact form: per directed pair, into table
  std::vector<GradientEntry> table;   // compact form: the distinct raw gradients (see above)
  std::vector<GradientVector> grad;   // plain form: raw g_ij = grad_{X_i} W(|X_i - X_j|)
  std::vector<Mat3> Linv;             // L_i^{-1}, one per particle

  bool compact() const { return !table.empty(); }
  // f(grads) with the form this body has: the pair loops are written once, for either.
  template <class F>
  decltype(auto) withGradients(F&& f) const {
    if (compact()) return f(CompactGradients{id.data(), table.data()});
    return f(PlainGradients{grad.data()});
  }
  // g_ij of directed pair k, in double precision, with one (predictable) test of the form per
  // call: for set-up code and the loops not written against withGradients (the hourglass form
  // of the force pass, the conduction operator, whose third pass compiled against the view
  // rounded differently in the last digit).
  Vec3 g(Offset k) const {
    return withGradients([k](const auto& view) {
      return Vec3(view.component(k, 0), view.component(k, 1), view.component(k, 2));
    });
  }

  // Throws SetupError naming the particle, its position and its neighbour count when L_i is
  // singular (fewer neighbours than a 3D gradient needs, or all in one plane).
  static CorrectedGradient build(const std::vector<Vec3>& X, const std::vector<Real>& V,
                                 const NeighbourGraph& graph, const Kernel& kernel,
                                 const std::string& bodyName = "body");

  // The corrected gradient of a vector field u: sum_j V_j (u_j - u_i) (L_i^{-1} g_ij)^T.
  // With u = x this is the deformation gradient F_i.
  Mat3 vectorGradient(Index i, const std::vector<Vec3>& u, const std::vector<Real>& V,
                      const NeighbourGraph& graph) const;
};

}  // namespace tlsph
