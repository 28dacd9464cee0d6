#pragma once
// The corrected total-Lagrangian deformation gradient (method.md §1-2):
//   F_i = sum_j V_j (x_j - x_i) (L_i^{-1} g_ij)^T,   Fdot_i likewise with the velocities.
// The per-pair weights w_ij = V_j L_i^{-1} g_ij are static (reference configuration), so they
// are computed once; F and Fdot then cost one pass over the pairs.
#include <vector>

#include "framework/body.hpp"

namespace tlsph {

class DeformationGradient {
 public:
  DeformationGradient() = default;
  explicit DeformationGradient(const Body& body);

  // w_ij = V_j L_i^{-1} g_ij, one per directed pair of the body's neighbour graph.
  const std::vector<Vec3>& weights() const { return w_; }

  // F_i and Fdot_i of one particle from positions x and velocities v.
  void evaluate(const NeighbourGraph& graph, Index i, const std::vector<Vec3>& x,
                const std::vector<Vec3>& v, Mat3& F, Mat3& Fdot) const {
    Mat3 A = Mat3::Zero(), B = Mat3::Zero();
    const Vec3 xi = x[i], vi = v[i];
    for (Offset k = graph.begin(i); k < graph.end(i); ++k) {
      const Index j = graph.neighbours[k];
      A.noalias() += (x[j] - xi) * w_[k].transpose();
      B.noalias() += (v[j] - vi) * w_[k].transpose();
    }
    F = A;
    Fdot = B;
  }
  // F_i alone (for tests and diagnostics).
  Mat3 gradient(const NeighbourGraph& graph, Index i, const std::vector<Vec3>& u) const;

 private:
  std::vector<Vec3> w_;
};

}  // namespace tlsph
