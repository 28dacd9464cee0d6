#include "physics/mechanics/deformation_gradient.hpp"

namespace tlsph {

DeformationGradient::DeformationGradient(const Body& body) {
  const NeighbourGraph& graph = body.graph();
  const CorrectedGradient& cg = body.gradient();
  const std::vector<Real>& V = body.V();
  const Index n = static_cast<Index>(body.size());
  w_.resize(graph.numPairs());
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i)
    for (Offset k = graph.begin(i); k < graph.end(i); ++k)
      w_[k] = V[graph.neighbours[k]] * (cg.Linv[i] * cg.grad[k]);
}

Mat3 DeformationGradient::gradient(const NeighbourGraph& graph, Index i,
                                   const std::vector<Vec3>& u) const {
  Mat3 A = Mat3::Zero();
  for (Offset k = graph.begin(i); k < graph.end(i); ++k)
    A.noalias() += (u[graph.neighbours[k]] - u[i]) * w_[k].transpose();
  return A;
}

}  // namespace tlsph
