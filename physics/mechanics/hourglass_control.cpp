#include "physics/mechanics/hourglass_control.hpp"

namespace tlsph {

HourglassControl::HourglassControl(const Body& body, Real alpha) {
  if (alpha <= 0.0) return;
  const NeighbourGraph& graph = body.graph();
  const std::vector<Vec3>& X = body.X();
  const std::vector<Real>& V = body.V();
  const Index n = static_cast<Index>(body.size());
  coef_.resize(graph.numPairs());
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i)
    for (Offset k = graph.begin(i); k < graph.end(i); ++k) {
      const Index j = graph.neighbours[k];
      const Real r2 = (X[j] - X[i]).squaredNorm();
      coef_[k] = 0.5 * alpha * V[i] * V[j] * body.kernel().value(std::sqrt(r2)) / r2;
    }
}

}  // namespace tlsph
