#include "physics/mechanics/mechanical_material.hpp"

#include <sstream>

namespace tlsph {

MechanicalMaterial MechanicalMaterial::fromBody(const Body& body) {
  const Input& mat = body.material();
  MechanicalMaterial m;
  m.density = body.density();
  if (!mat.has("elastic"))
    throw InputError(mat.where() + ": " + (mat.path().empty() ? "material" : mat.path()) +
                     ": body '" + body.name() +
                     "' is moved by the mechanics module but its material has no 'elastic' "
                     "section. Please add `elastic: {youngs_modulus: ..., poisson_ratio: ...}`");
  m.elastic = ElasticConstants::fromInput(mat.section("elastic"));
  // An empty section stands for an absent one: the defaults (no plasticity, linear EOS).
  static const Input empty = Input::loadString("{}", "<defaults>");
  m.flowStress = mat.has("flow_stress")
                     ? FlowStressRegistry::instance().create(mat.section("flow_stress"))
                     : FlowStressRegistry::instance().create(empty, "none");
  if (!(body.initialTemperature() < m.flowStress->meltTemperature())) {
    std::ostringstream found;
    found.precision(12);
    found << m.flowStress->meltTemperature() << " K, not above the initial_temperature "
          << body.initialTemperature() << " K of body '" << body.name() << "'";
    mat.section("flow_stress")
        .fail("melt_temperature", found.str(),
              "a body that starts solid, below the melt temperature (the flow stress is zero "
              "from there up): check the body's initial_temperature and its unit (K)");
  }
  m.eos = mat.has("eos") && mat.section("eos").node()["type"]
              ? EquationOfStateRegistry::instance().create(mat.section("eos"), m.density,
                                                           m.elastic.bulkModulus)
              : EquationOfStateRegistry::instance().create(
                    mat.has("eos") ? mat.section("eos") : empty, m.density,
                    m.elastic.bulkModulus, "linear");
  return m;
}

}  // namespace tlsph
