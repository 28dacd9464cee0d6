#include "physics/thermal/thermal_integrator.hpp"

#include "framework/errors.hpp"

namespace tlsph {

void ThermalRhs::truncatedOperator(Real, const Real*, Eigen::SparseMatrix<Real>&) {
  throw SetupError("this temperature equation has no Galerkin conduction operator (see "
                   "offersTruncatedOperator): use the pairwise or jacobi preconditioner");
}

nlohmann::json IntegratorStats::toJson() const {
  return nlohmann::json{{"steps", steps},
                        {"rhs_evaluations", rhsEvaluations},
                        {"rhs_reused", rhsReused},
                        {"linear_iterations", linearIterations},
                        {"nonlinear_iterations", nonlinearIterations},
                        {"failed_steps", failedSteps},
                        {"resets", resets},
                        {"quadrature_fallbacks", quadratureFallbacks}};
}

void IntegratorStats::save(StateWriter& w) const {
  w.put("stats.steps", steps);
  w.put("stats.rhs_evaluations", rhsEvaluations);
  w.put("stats.rhs_reused", rhsReused);
  w.put("stats.linear_iterations", linearIterations);
  w.put("stats.nonlinear_iterations", nonlinearIterations);
  w.put("stats.failed_steps", failedSteps);
  w.put("stats.resets", resets);
  w.put("stats.quadrature_fallbacks", quadratureFallbacks);
}

void IntegratorStats::restore(const StateReader& r) {
  steps = r.integer("stats.steps");
  rhsEvaluations = r.integer("stats.rhs_evaluations");
  rhsReused = r.has("stats.rhs_reused") ? r.integer("stats.rhs_reused") : 0;  // older files
  linearIterations = r.integer("stats.linear_iterations");
  nonlinearIterations = r.integer("stats.nonlinear_iterations");
  failedSteps = r.integer("stats.failed_steps");
  resets = r.integer("stats.resets");
  quadratureFallbacks = r.integer("stats.quadrature_fallbacks");
}

nlohmann::json ThermalIntegrator::summary() const {
  nlohmann::json j = stats().toJson();
  j["type"] = name();
  return j;
}

}  // namespace tlsph
