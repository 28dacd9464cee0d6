#include "physics/thermal/thermal_integrator.hpp"

namespace tlsph {

nlohmann::json IntegratorStats::toJson() const {
  return nlohmann::json{{"steps", steps},
                        {"rhs_evaluations", rhsEvaluations},
                        {"linear_iterations", linearIterations},
                        {"nonlinear_iterations", nonlinearIterations},
                        {"failed_steps", failedSteps},
                        {"resets", resets}};
}

nlohmann::json ThermalIntegrator::summary() const {
  nlohmann::json j = stats().toJson();
  j["type"] = name();
  return j;
}

}  // namespace tlsph
