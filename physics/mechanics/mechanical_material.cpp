#include "physics/mechanics/mechanical_material.hpp"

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
  m.eos = mat.has("eos") && mat.section("eos").node()["type"]
              ? EquationOfStateRegistry::instance().create(mat.section("eos"), m.density,
                                                           m.elastic.bulkModulus)
              : EquationOfStateRegistry::instance().create(
                    mat.has("eos") ? mat.section("eos") : empty, m.density,
                    m.elastic.bulkModulus, "linear");
  return m;
}

}  // namespace tlsph
