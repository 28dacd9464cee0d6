#pragma once
// Kernel gradients of the static neighbour graph and their first-order correction (method.md
// §1): L_i = sum_j V_j g_ij (X_j - X_i)^T and gt_ij = L_i^{-1} g_ij, so that
// sum_j V_j (X_j - X_i) gt_ij^T = I and any linear field is differentiated exactly, at free
// surfaces too.
#include <string>
#include <vector>

#include "framework/kernel.hpp"
#include "framework/neighbour_graph.hpp"

namespace tlsph {

struct CorrectedGradient {
  std::vector<Vec3> grad;  // raw g_ij = grad_{X_i} W(|X_i - X_j|), one per directed pair
  std::vector<Mat3> Linv;  // L_i^{-1}, one per particle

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
