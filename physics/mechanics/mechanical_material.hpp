#pragma once
// What the mechanics module needs of a body's material: elastic constants, flow stress model
// and equation of state, each built from its own subsection of the material.
#include <memory>

#include "framework/body.hpp"
#include "physics/mechanics/elastic_constants.hpp"
#include "physics/mechanics/equation_of_state.hpp"
#include "physics/mechanics/flow_stress.hpp"

namespace tlsph {

struct MechanicalMaterial {
  Real density = 0.0;  // rho0 (kg/m^3)
  ElasticConstants elastic;
  std::unique_ptr<FlowStress> flowStress;      // "none" (elastic) when the section is absent
  std::unique_ptr<EquationOfState> eos;        // linear when the section is absent

  // Reads the body's validated material section. The elastic section is required: an
  // InputError names the material and says what to add.
  static MechanicalMaterial fromBody(const Body& body);
};

}  // namespace tlsph
