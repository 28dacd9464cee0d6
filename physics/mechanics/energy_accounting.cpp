#include "physics/mechanics/energy_accounting.hpp"

#include <cmath>
#include <sstream>

namespace tlsph {

Real EnergyAccount::balanceError() const {
  const Real scale = std::max(maxInput, std::abs(input()));
  return scale > 0.0 ? std::abs(imbalance()) / scale : 0.0;
}

void EnergyAccount::record(HistoryRow& row) const {
  row.set("kinetic_energy", "J", kinetic);
  row.set("internal_energy", "J", internal);
  row.set("elastic_energy", "J", elastic());
  row.set("plastic_dissipation", "J", plastic);
  row.set("hourglass_energy", "J", hourglass);
  row.set("viscous_dissipation", "J", viscous);
  row.set("contact_energy", "J", contact);
  row.set("friction_dissipation", "J", friction);
  row.set("tool_work", "J", toolWork);
  row.set("boundary_work", "J", bcWork);
  row.set("integration_defect", "J", integrationDefect);
  row.set("energy_balance_error", "1", balanceError());
  row.set("kinetic_internal_ratio", "1", internal != 0.0 ? kinetic / std::abs(internal) : 0.0);
}

nlohmann::json EnergyAccount::summary() const {
  nlohmann::json j;
  j["kinetic_energy_J"] = kinetic;
  j["initial_kinetic_energy_J"] = initialKinetic;
  j["internal_energy_J"] = internal;
  j["elastic_energy_J"] = elastic();
  j["plastic_dissipation_J"] = plastic;
  j["hourglass_energy_J"] = hourglass;
  j["viscous_dissipation_J"] = viscous;
  j["contact_energy_J"] = contact;
  j["friction_dissipation_J"] = friction;
  j["tool_work_J"] = toolWork;
  j["boundary_work_J"] = bcWork;
  j["integration_defect_J"] = integrationDefect;
  j["balance_error"] = balanceError();
  return j;
}

std::string EnergyGuard::describe(const EnergyAccount& e) const {
  std::ostringstream os;
  os.precision(4);
  os << "energy balance error " << e.balanceError() << " > bound " << bound
     << " (mechanics.energy_error_bound): kinetic " << e.kinetic << " J + internal " << e.internal
     << " J + hourglass " << e.hourglass << " J + viscous " << e.viscous << " J + contact "
     << e.contact << " J against the input " << e.input() << " J (largest so far " << e.maxInput
     << " J)";
  return os.str();
}

}  // namespace tlsph
