#include "physics/mechanics/internal_force.hpp"

namespace tlsph {

InternalForce::InternalForce(const Body& body, HourglassControl hourglass,
                             ArtificialViscosity viscosity)
    : hourglass_(std::move(hourglass)), viscosity_(std::move(viscosity)) {
  const NeighbourGraph& graph = body.graph();
  const std::vector<Vec3>& g = body.gradient().grad;
  const std::vector<Real>& V = body.V();
  const Index n = static_cast<Index>(body.size());
  S_.assign(n, Vec3::Zero());
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i)
    for (Offset k = graph.begin(i); k < graph.end(i); ++k) S_[i] += V[graph.neighbours[k]] * g[k];
}

void InternalForce::compute(const Body& body, const ForceState& s, ParticleForces& out) const {
  const NeighbourGraph& graph = body.graph();
  const std::vector<Vec3>& g = body.gradient().grad;
  const std::vector<Vec3>& X = body.X();
  const std::vector<Real>& V = body.V();
  const Index n = static_cast<Index>(body.size());
  const bool hg = hourglass_.active(), av = viscosity_.active();
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    Vec3 stress = Vec3::Zero(), fh = Vec3::Zero(), fv = Vec3::Zero();
    const Vec3 Xi = X[i], xi = s.x[i], vi = s.v[i];
    const Mat3& Fi = s.F[i];
    for (Offset k = graph.begin(i); k < graph.end(i); ++k) {
      const Index j = graph.neighbours[k];
      stress.noalias() += s.B[j] * g[k];
      if (hg)
        fh += hourglass_.pairForce(k, Fi, s.F[j], X[j] - Xi, s.x[j] - xi,
                                   0.5 * (s.hourglassModulus[i] + s.hourglassModulus[j]));
      if (av)
        fv += viscosity_.pairForce(k, s.mass[i], s.mass[j], xi - s.x[j], vi - s.v[j],
                                   0.5 * (s.c[i] + s.c[j]), 0.5 * (s.rho[i] + s.rho[j]));
    }
    stress = s.B[i] * S_[i] + V[i] * stress;
    out.hourglass[i] = fh;
    out.viscous[i] = fv;
    out.total[i] = stress + fh + fv;
  }
}

}  // namespace tlsph
