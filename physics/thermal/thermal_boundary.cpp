#include "physics/thermal/thermal_boundary.hpp"

#include "framework/registry.hpp"

namespace tlsph {
namespace {

// The surface conditions' choice of faces by direction (flux, convection, radiation).
void addFacing(Schema& s) {
  s.vec3("facing", "1",
         "only the faces whose outward normal lies within facing_angle of this direction "
         "(normalised here), e.g. [0, 0, 1] for a top face: a set of the top layer also holds "
         "the rims' side faces, which double the area of a face 4 particles wide")
      .optional()
      .nonZero();
  s.real("facing_angle", "deg", "largest angle between a face's normal and `facing`")
      .defaultValue(45.0)
      .positive()
      .atMost(180.0);
}

}  // namespace

Schema ThermalBoundaryCondition::schema(const std::string& type) {
  Schema s("thermal-bc-" + type, "");
  if (type == "temperature") {
    s = Schema("thermal-bc-temperature",
               "Prescribed temperature at the particles of a set (their centres: put the set "
               "on the face itself).");
    s.string("type", "kind of boundary condition").oneOf(types());
    s.string("body", "the body it acts on (may be left out when the scene has one body)")
        .optional();
    s.string("set", "particle set whose temperature is prescribed");
    s.real("value", "K", "the prescribed temperature").positive();
  } else if (type == "flux") {
    s = Schema("thermal-bc-flux", "Prescribed heat flux through the surface particles of a set.");
    s.string("type", "kind of boundary condition").oneOf(types());
    s.string("body", "the body it acts on (may be left out when the scene has one body)")
        .optional();
    s.string("set", "particle set; only its surface particles take the flux")
        .defaultValue("surface");
    s.real("value", "W/m^2", "heat flux density, positive into the body");
    addFacing(s);
  } else if (type == "convection") {
    s = Schema("thermal-bc-convection",
               "Convective exchange h (ambient - T) through the surface particles of a set.");
    s.string("type", "kind of boundary condition").oneOf(types());
    s.string("body", "the body it acts on (may be left out when the scene has one body)")
        .optional();
    s.string("set", "particle set; only its surface particles exchange heat")
        .defaultValue("surface");
    s.real("h", "W/(m^2 K)", "heat transfer coefficient").nonNegative();
    s.real("ambient", "K", "ambient (fluid) temperature").positive();
    addFacing(s);
  } else if (type == "radiation") {
    s = Schema("thermal-bc-radiation",
               "Radiation to surroundings, emissivity sigma (ambient^4 - T^4) through the "
               "surface particles of a set (Abaqus's *SRADIATE), linear over each coupling "
               "window from its start: by the tangent when cooling (second order in the "
               "window's temperature change), by the chord to ambient when heating (first "
               "order, never past ambient).");
    s.string("type", "kind of boundary condition").oneOf(types());
    s.string("body", "the body it acts on (may be left out when the scene has one body)")
        .optional();
    s.string("set", "particle set; only its surface particles radiate")
        .defaultValue("surface");
    s.real("emissivity", "1", "emissivity of the surface (grey body)").positive().atMost(1.0);
    s.real("ambient", "K", "temperature of the surroundings").positive();
    addFacing(s);
  } else if (type == "source") {
    s = Schema("thermal-bc-source",
               "Volumetric heat source at every particle of a set, per unit reference volume.");
    s.string("type", "kind of boundary condition").oneOf(types());
    s.string("body", "the body it acts on (may be left out when the scene has one body)")
        .optional();
    s.string("set", "particle set that is heated").defaultValue("all");
    s.real("value", "W/m^3", "power density, positive heats");
  } else if (type == "body_contact") {
    s = Schema("thermal-bc-body_contact",
               "Contact conductance between two thermal bodies (Abaqus's gap conductance): "
               "facing surface particles of the two sets exchange a (T_other - T) / (1/h + "
               "r_i + r_j), a their share of the contact area and r the conduction "
               "resistances of half a particle, symmetric and conserving the heat. The pairs "
               "and their areas are found from the current configuration at every coupling "
               "window. One entry per pair of bodies.");
    s.string("type", "kind of boundary condition").oneOf(types());
    s.string("body", "one of the two bodies");
    s.string("set", "particle set of `body`; only its surface particles conduct")
        .defaultValue("surface");
    s.string("other_body", "the other body (a different body with thermal properties)");
    s.string("other_set", "particle set of `other_body`; only its surface particles conduct")
        .defaultValue("surface");
    s.real("conductance", "W/(m^2 K)", "contact (gap) conductance").nonNegative();
    s.real("gap", "m",
           "largest distance between the two particles' surfaces (each lies half its body's "
           "spacing out from its centre) at which the contact conducts, beyond a slack of 2 % "
           "of the touching distance; 0: while they touch, as the mechanics' contact does at "
           "contact_gap 0.5")
        .defaultValue(0.0).nonNegative();
  } else {
    s = Schema("thermal-bc-contact",
               "Contact conductance to a rigid tool: the surface particles of a set that are "
               "within `gap` of the tool surface take P (T_tool - T) / (1/h + r), P the "
               "particle's contact patch (one cube face, however many it exposes) and r the "
               "conduction resistance of half the particle.");
    s.string("type", "kind of boundary condition").oneOf(types());
    s.string("body", "the body it acts on (may be left out when the scene has one body)")
        .optional();
    s.string("set", "particle set; only its surface particles exchange heat")
        .defaultValue("surface");
    s.string("tool", "name of the tool (its temperature is the tool's `temperature`)");
    s.real("conductance", "W/(m^2 K)", "contact (gap) conductance").nonNegative();
    s.real("gap", "m",
           "largest signed distance from a particle centre to the tool surface at which the "
           "contact conducts; about half a particle spacing for touching surfaces")
        .nonNegative();
  }
  return s;
}

namespace {
[[maybe_unused]] const bool registeredHelp = [] {
  for (const auto& t : ThermalBoundaryCondition::types())
    HelpIndex::instance().add(HelpEntry{"thermal-boundary-condition", "thermal-bc-" + t,
                                        [t] { return ThermalBoundaryCondition::schema(t); }});
  return true;
}();
}  // namespace

}  // namespace tlsph
