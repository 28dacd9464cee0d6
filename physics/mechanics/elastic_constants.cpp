#include "physics/mechanics/elastic_constants.hpp"

#include "framework/registry.hpp"

namespace tlsph {

namespace {
[[maybe_unused]] const bool registeredHelp = [] {
  HelpIndex::instance().add({"material-section", "elastic", &ElasticConstants::schema});
  return true;
}();
}  // namespace

Schema ElasticConstants::schema() {
  Schema s("elastic", "Isotropic linear elasticity (hypoelastic, Jaumann rate) of a material.");
  s.real("youngs_modulus", "Pa", "Young's modulus E").positive();
  // nu = 0.5 would make the bulk modulus infinite; a negative nu is admissible physically but
  // no metal has one and it usually means a typo.
  s.real("poisson_ratio", "1", "Poisson's ratio nu").atLeast(0.0).atMost(0.5, true);
  return s;
}

ElasticConstants ElasticConstants::fromModuli(Real E, Real nu) {
  ElasticConstants c;
  c.youngsModulus = E;
  c.poissonRatio = nu;
  c.shearModulus = E / (2.0 * (1.0 + nu));
  c.bulkModulus = E / (3.0 * (1.0 - 2.0 * nu));
  return c;
}

ElasticConstants ElasticConstants::fromInput(const Input& raw) {
  const Input in = raw.validated(schema());
  return fromModuli(in.real("youngs_modulus"), in.real("poisson_ratio"));
}

}  // namespace tlsph
