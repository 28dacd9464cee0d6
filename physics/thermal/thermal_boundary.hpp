#pragma once
// Thermal boundary conditions, one entry of the thermal module's `boundary_conditions` list
// each, acting on a particle set of a body (schemas thermal-bc-temperature, thermal-bc-flux,
// thermal-bc-convection, thermal-bc-radiation, thermal-bc-contact, ...). Free surfaces are
// adiabatic unless told otherwise.
//  temperature  T = value at the particles of the set (at their centres);
//  flux         q = value (W/m^2, > 0 into the body) through the surface particles of the set;
//  convection   q = h (ambient - T) through the surface particles of the set;
//  radiation    q = emissivity sigma (ambient^4 - T^4) through the surface particles of the set
//               (sigma the Stefan-Boltzmann constant), to surroundings at `ambient`, linear in
//               T over a window from its start T_w: cooling (T_w > Ta) by the tangent,
//               q = eps sigma (Ta^4 + 3 T_w^4 - 4 T_w^3 T), exact in the flux and its slope at
//               T_w, second order in the window's temperature change, relaxing towards a
//               temperature between Ta and T_w; heating by the chord to Ta, q = eps sigma
//               (T_w^2 + Ta^2)(T_w + Ta)(Ta - T), first order but never past Ta (q is concave
//               in T, so the tangent lies above it and would heat past Ta: 300 K in 1500 K
//               surroundings reached 1690 K in one 40 s window of a 10 mm steel cube);
//               flux, convection and radiation through all of their faces, or with `facing`
//               only through the faces whose outward normal lies within `facing_angle` of it
//               (facingFaces);
//  contact      heat P (T_tool - T) / (1/conductance + r) into the surface particles of the set
//               that are within `gap` of the tool's surface (signed distance, current
//               configuration): P the particle's contact patch, one cube face V^(2/3) J |F^-T N|
//               (not all its exposed faces: a rim particle touches the tool with one), r the
//               conduction resistance of half the particle (body_conductance.hpp), so that a
//               large conductance holds the face, not the particle's centre, at T_tool;
//  body_contact q = conductance (T_other - T) across the contact with another thermal body,
//               between the facing surface particles of the set and of `other_set` that are
//               within `gap` of each other (body_conductance.hpp: symmetric, conservative);
//  source       a volumetric heat source of `value` W/m^3 (per unit reference volume) at every
//               particle of the set (not only its surface), e.g. induction or laser heating.
// The set "surface" (the default of the surface conditions) is the body's automatically
// detected surface (framework/surface.hpp); a case may not define a set of that name. `facing`
// chooses the faces once, by their reference normals.
#include <string>
#include <vector>

#include "framework/scene.hpp"

namespace tlsph {

struct ThermalBoundaryCondition {
  enum class Kind { Temperature, Flux, Convection, Radiation, Contact, Source, BodyContact };
  Kind kind = Kind::Temperature;
  std::string type;            // as written in the case file
  std::size_t body = 0;        // index into the thermal module's bodies
  std::vector<Index> particles;
  Real value = 0.0;            // K (temperature), W/m^2 (flux), W/m^3 (source)
  Real h = 0.0;                // W/(m^2 K) (convection, contact)
  Real ambient = 0.0;          // K (convection, radiation)
  Real emissivity = 0.0;       // (radiation)
  Real gap = 0.0;              // m (contact, body_contact)
  const Tool* tool = nullptr;  // (contact)
  std::size_t other = 0;       // (body_contact) the other body, index like `body`
  std::vector<Index> otherParticles;  // (body_contact) its surface particles of other_set
  std::size_t pair = 0;        // (body_contact) index of its pairs in the thermal module
  // (flux, convection, radiation with `facing`) the faces of particles[k] that look the way
  // of `facing`, facingFaces[facingBegin[k] .. facingBegin[k + 1]), indices into the body's
  // SurfaceParticles faces; empty: all of every particle's faces.
  std::vector<std::size_t> facingBegin, facingFaces;

  static constexpr Real kStefanBoltzmann = 5.670374419e-8;  // W/(m^2 K^4), CODATA 2018

  static Schema schema(const std::string& type);
  static std::vector<std::string> types() {
    return {"temperature", "flux", "convection", "radiation", "contact", "source",
            "body_contact"};
  }
};

}  // namespace tlsph
