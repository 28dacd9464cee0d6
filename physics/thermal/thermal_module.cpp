#include "physics/thermal/thermal_module.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <limits>
#include <numbers>
#include <set>
#include <sstream>
#include <stdexcept>

#include "framework/errors.hpp"

namespace tlsph {
namespace {

// k_i = k(T_i) for the n particles of one body: the conductivities every evaluation of the
// conduction operator (and of its pairwise approximation) starts from.
void conductivities(const ThermalMaterial& material, const Real* T, Index n,
                    std::vector<Real>& k) {
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) k[i] = material.conductivity(T[i]);
}

}  // namespace

TLSPH_REGISTER(ModuleRegistry, ThermalModule, "thermal")

Schema ThermalModule::schema() {
  Schema s("thermal",
           "Heat conduction in every body whose material has a `thermal:` section "
           "(method.md §3): conduction in the reference configuration with the pulled-back "
           "conductivity J k F^-1 F^-T, volumetric sources from the heat_source field, and "
           "surface boundary conditions. Free surfaces are adiabatic unless a boundary "
           "condition says otherwise.");
  s.section("integrator",
            "time integrator of the temperature ODE, e.g. {type: arkode-dirk, rtol: 1e-6, "
            "atol: 1e-8}; one of arkode-dirk, arkode-imex, arkode-erk, forward-euler, auto "
            "(picks arkode-erk or arkode-dirk from the stiffness ratio)")
      .defaultValue("{type: arkode-dirk}").documentedBy("thermal-integrator");
  s.real("overshoot_tolerance", "1",
         "a temperature outside the physical range (initial, boundary and tool temperatures "
         "widened by the heat put in) by more than this fraction of the range stops the run "
         "as unstable; 0 allows no overshoot")
      .defaultValue(0.05).nonNegative();
  s.sectionList("boundary_conditions",
                "list of {type: temperature | flux | convection | radiation | contact | source | "
                "body_contact, body, set, ...}")
      .defaultValue("[]").documentedBy("thermal-bc-temperature");
  return s;
}

ThermalModule::ThermalModule(const Input& in, Scene& scene)
    : overshootTolerance_(in.real("overshoot_tolerance")) {
  integrator_ = ThermalIntegratorRegistry::instance().create(in.section("integrator"));
  for (auto& b : scene.bodies) {
    if (!b->material().has("thermal")) continue;
    ThermalBody tb;
    tb.body = b.get();
    tb.material = ThermalMaterial::of(*b, "thermal");
    linear_ = linear_ && tb.material.constantProperties();
    tb.temperature = &b->fields.declare<Real>(thermal_field::kTemperature, "thermal", "K",
                                             b->initialTemperature());
    tb.heatSource = &b->fields.declare<Real>(thermal_field::kHeatSource, "thermal", "W/m^3", 0.0);
    tb.surfaceArea =
        &b->fields.declare<Real>(thermal_field::kSurfaceArea, "thermal", "m^2", 0.0);
    tb.offset = size_;
    size_ += b->size();
    bodies_.push_back(std::move(tb));
  }
  if (bodies_.empty()) {
    std::string names;
    for (const auto& b : scene.bodies) names += (names.empty() ? "" : ", ") + b->name();
    throw SetupError("the thermal module is enabled (" + in.where() +
                     ") but no body's material has a `thermal:` section (bodies: " +
                     (names.empty() ? std::string("none") : names) +
                     "). Add one (see tlsph help thermal-material) or remove the module.");
  }
  // Validate every boundary condition now, so that errors come before anything runs.
  for (const Input& raw : in.sectionList("boundary_conditions")) {
    const std::string type = raw.typeName();
    const auto types = ThermalBoundaryCondition::types();
    if (std::find(types.begin(), types.end(), type) == types.end())
      Input(raw).validated(ThermalBoundaryCondition::schema("temperature"));  // fails on type
    Input bc = raw.validated(ThermalBoundaryCondition::schema(type));
    ThermalBoundaryCondition c;
    c.type = type;
    auto thermalBody = [&](const std::string& key) {
      Body& body = scene.body(bc.string(key), bc, key);
      auto it = std::find_if(bodies_.begin(), bodies_.end(),
                             [&](const ThermalBody& t) { return t.body == &body; });
      if (it == bodies_.end())
        bc.fail(key, "'" + body.name() + "' (its material has no thermal: section)",
                "a body with thermal properties");
      return static_cast<std::size_t>(it - bodies_.begin());
    };
    if (bc.has("body")) {
      c.body = thermalBody("body");
    } else if (bodies_.size() != 1) {
      bc.fail("body", "nothing", "the name of a body (the scene has several thermal bodies)");
    }
    if (type == "temperature") {
      c.kind = ThermalBoundaryCondition::Kind::Temperature;
      c.value = bc.real("value");
    } else if (type == "flux") {
      c.kind = ThermalBoundaryCondition::Kind::Flux;
      c.value = bc.real("value");
    } else if (type == "source") {
      c.kind = ThermalBoundaryCondition::Kind::Source;
      c.value = bc.real("value");
    } else if (type == "convection") {
      c.kind = ThermalBoundaryCondition::Kind::Convection;
      c.h = bc.real("h");
      c.ambient = bc.real("ambient");
    } else if (type == "radiation") {
      c.kind = ThermalBoundaryCondition::Kind::Radiation;
      c.emissivity = bc.real("emissivity");
      c.ambient = bc.real("ambient");
    } else if (type == "body_contact") {
      c.kind = ThermalBoundaryCondition::Kind::BodyContact;
      c.h = bc.real("conductance");
      c.gap = bc.real("gap");
      c.other = thermalBody("other_body");
      const std::string name = bodies_[c.other].body->name();
      if (c.other == c.body)
        bc.fail("other_body", "'" + name + "', the same body as `body`",
                "a different body (a body's contact with itself is not modelled)");
      for (const ThermalBoundaryCondition& e : bcs_)
        if (e.kind == c.kind && std::minmax(e.body, e.other) == std::minmax(c.body, c.other))
          bc.fail("other_body", "'" + name + "', whose contact with '" +
                                    bodies_[c.body].body->name() + "' an earlier entry sets",
                  "one body_contact entry per pair of bodies");
      c.pair = contacts_.size();
      contacts_.emplace_back(c.h, c.gap);
    } else {
      c.kind = ThermalBoundaryCondition::Kind::Contact;
      c.h = bc.real("conductance");
      c.gap = bc.real("gap");
      const std::string tool = bc.string("tool");
      for (const auto& t : scene.tools)
        if (t->name() == tool) c.tool = t.get();
      if (!c.tool) {
        std::string known;
        for (const auto& t : scene.tools) known += (known.empty() ? "" : ", ") + t->name();
        bc.fail("tool", "'" + tool + "'",
                "the name of a tool: one of " + (known.empty() ? std::string("(none)") : known));
      }
    }
    bcInputs_.push_back(bc);
    bcs_.push_back(c);
  }
}

void ThermalModule::initialize(Scene& scene) {
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    ThermalBody& tb = bodies_[b];
    Body& body = *tb.body;
    if (body.graph().numParticles() != body.size())
      throw SetupError("thermal: the neighbour graph of body '" + body.name() +
                       "' is not built (Body::buildReference must run before initialize)");
    tb.F = body.fields.find<Mat3>(thermal_field::kDeformationGradient);
    tb.surface = SurfaceParticles::detect(body);
    tb.faceArea.assign(tb.surface.faceArea.size(), 0.0);
    const std::size_t n = body.size();
    tb.prescribed.assign(n, 0);
    tb.prescribedValue.assign(n, 0.0);
    tb.heldBy.assign(n, -1);
    tb.linearCoefficient.assign(n, 0.0);
    tb.linearTarget.assign(n, 0.0);
    tb.flux.assign(n, 0.0);
    tb.k.assign(n, 0.0);
  }
  // Resolve the particle sets; surface conditions keep the surface particles of their set.
  for (std::size_t c = 0; c < bcs_.size(); ++c) {
    ThermalBoundaryCondition& bc = bcs_[c];
    const Input& in = bcInputs_[c];
    ThermalBody& tb = bodies_[bc.body];
    const std::string set = in.string("set");
    if (bc.kind == ThermalBoundaryCondition::Kind::Source) {
      bc.particles = tb.body->set(set, in, "set");  // the whole set: a volume source
      continue;
    }
    if (bc.kind == ThermalBoundaryCondition::Kind::Temperature) {
      bc.particles = tb.body->set(set, in, "set");
      for (Index i : bc.particles) {
        // Overlapping sets may hold a particle only at one temperature: otherwise the later
        // entry would silently win.
        if (tb.prescribed[i] && tb.prescribedValue[i] != bc.value) {
          std::size_t before = 0;  // the earlier condition holding i (an error path: a scan)
          while (bcs_[before].body != bc.body ||
                 bcs_[before].kind != ThermalBoundaryCondition::Kind::Temperature ||
                 std::find(bcs_[before].particles.begin(), bcs_[before].particles.end(), i) ==
                     bcs_[before].particles.end())
            ++before;
          std::ostringstream os;
          os << bc.value << " K at particle " << i << " of body '" << tb.body->name()
             << "', which the temperature condition on set '" << bcInputs_[before].string("set")
             << "' holds at " << tb.prescribedValue[i] << " K";
          in.fail("value", os.str(), "temperature conditions that agree where their sets overlap");
        }
        if (!tb.prescribed[i]) tb.heldBy[i] = static_cast<int>(c);
        tb.prescribed[i] = 1;
        tb.prescribedValue[i] = bc.value;
        (*tb.temperature)[i] = bc.value;
      }
      continue;
    }
    // The surface particles of the set named by `key` on body tb.
    auto surfaceOf = [&](const ThermalBody& tb, const std::string& key) {
      const std::string name = in.string(key);
      std::vector<Index> particles;
      if (name == "surface") {  // built in (a body set may not take the name)
        particles = tb.surface.indices;
      } else {
        for (Index i : tb.body->set(name, in, key))
          if (tb.surface.isSurface[i]) particles.push_back(i);
      }
      if (particles.empty())
        in.fail(key, "'" + name + "' (none of its particles is on the surface of body '" +
                         tb.body->name() + "')",
                "a set that contains surface particles");
      return particles;
    };
    bc.particles = surfaceOf(tb, "set");
    if (in.has("facing_angle") && !in.has("facing")) {
      std::ostringstream found;
      found << in.real("facing_angle") << " degrees without `facing`";
      in.fail("facing_angle", found.str(),
              "`facing` (the direction the angle is measured from) or no facing_angle");
    }
    if (in.has("facing")) {
      // Keep the particles with a face within the angle, and those faces.
      const Vec3 facing = in.vec3("facing").normalized();
      const Real cosAngle = std::cos(in.real("facing_angle") * std::numbers::pi / 180.0);
      const SurfaceParticles& surface = tb.surface;
      std::vector<Index> kept;
      Real closest = -1.0;  // the largest cosine of any face, for the error
      bc.facingBegin.push_back(0);
      for (Index i : bc.particles) {
        for (std::size_t f = surface.faceBegin[i]; f < surface.faceBegin[i + 1]; ++f) {
          if (!(surface.faceArea[f] > 0.0)) continue;  // a face the shape's normal hides
          const Real c = surface.faceOutward[f].dot(facing);
          closest = std::max(closest, c);
          if (c >= cosAngle) bc.facingFaces.push_back(f);
        }
        if (bc.facingFaces.size() == bc.facingBegin.back()) continue;
        kept.push_back(i);
        bc.facingBegin.push_back(bc.facingFaces.size());
      }
      if (kept.empty()) {
        std::ostringstream found;
        found << "[" << facing.x() << ", " << facing.y() << ", " << facing.z()
              << "]: no face of set '" << in.string("set") << "' of body '" << tb.body->name()
              << "' looks within " << in.real("facing_angle") << " degrees of it (the closest "
              << std::acos(std::clamp(closest, -1.0, 1.0)) * 180.0 / std::numbers::pi
              << " degrees off)";
        in.fail("facing", found.str(),
                "a direction within facing_angle of the outward normal of the faces to load");
      }
      bc.particles = std::move(kept);
    }
    auto contactArrays = [](ThermalBody& side) {
      const std::size_t n = side.body->size();
      side.normalNow.assign(n, Vec3::Zero());
      side.patch.assign(n, 0.0);
      side.resistance.assign(n, 0.0);
      // A surface particle touches across surface.faceNormal and counts surface.faces exposed
      // faces, both from its lattice neighbours (framework/surface.hpp), whatever the
      // lattice's orientation (a cylinder's fill follows its axis). The surface normal (a
      // kernel gradient) of a face particle next to a rim tilts by up to about 0.13 (1 mm,
      // h 1.2 s): along it a touching pair offset across the tilt measured 6 % of the spacing
      // apart, and a billet's foot on a shifted anvil lattice lost 13 % of its contact area.
      // Off a lattice both are the kernel's.
    };
    if (bc.kind == ThermalBoundaryCondition::Kind::Contact) contactArrays(tb);
    if (bc.kind == ThermalBoundaryCondition::Kind::BodyContact) {
      bc.otherParticles = surfaceOf(bodies_[bc.other], "other_set");
      for (ThermalBody* side : {&tb, &bodies_[bc.other]}) {
        const std::size_t n = side->body->size();
        contactArrays(*side);
        side->coupling.assign(n, 0.0);
      }
    }
  }
  for (ThermalBody& tb : bodies_) {
    tb.conduction.build(*tb.body, tb.prescribed, ConductionOperator::kDefaultStabilisation,
                        &tb.surface);
    tb.Q.assign(tb.body->size(), 0.0);
    tb.v.assign(tb.body->size(), 0.0);
    updateConduction(tb);
  }
  heats_.assign(bcs_.size(), ConditionHeat{});
  for (std::size_t c = 0; c < bcs_.size(); ++c) {
    ThermalBody& tb = bodies_[bcs_[c].body];
    if (bcs_[c].kind == ThermalBoundaryCondition::Kind::Temperature) {
      tb.reaction.assign(tb.body->size(), 0.0);
    } else if (bcs_[c].kind != ThermalBoundaryCondition::Kind::BodyContact) {
      heats_[c].coefficient.assign(bcs_[c].particles.size(), 0.0);
      heats_[c].target.assign(bcs_[c].particles.size(), 0.0);
    }
  }
  labelConditions();
  updateBoundaryTerms(scene);
}

void ThermalModule::labelConditions() {
  std::set<std::string> used;
  for (std::size_t c = 0; c < bcs_.size(); ++c) {
    const ThermalBoundaryCondition& bc = bcs_[c];
    const Input& in = bcInputs_[c];
    std::string base = bc.type + "_" + bodies_[bc.body].body->name() + "_" + in.string("set");
    if (bc.kind == ThermalBoundaryCondition::Kind::BodyContact)
      base += "_" + bodies_[bc.other].body->name() + "_" + in.string("other_set");
    // The first free of base, base_2, base_3, ... (a set may itself be named "top_2").
    std::string label = base;
    for (int k = 2; used.count(label); ++k) label = base + "_" + std::to_string(k);
    used.insert(label);
    heats_[c].label = label;
    heats_[c].heatColumn = "heat_" + label;
    heats_[c].rateColumn = "heat_rate_" + label;
  }
}

// The conduction operator for the current deformation (conduction_operator.hpp: the rows
// next to prescribed temperatures are made consistent there).
void ThermalModule::updateConduction(ThermalBody& tb) { tb.conduction.update(*tb.body, tb.F); }

void ThermalModule::updateBoundaryTerms(const Scene&) {
  for (ThermalBody& tb : bodies_) {
    const Body& body = *tb.body;
    const bool contact = !tb.patch.empty();
    // Current surface areas by Nanson's formula a = J |F^-T n_f| a_f face by face (an edge's
    // two faces stretch differently), and for a contact the current normals F^-T N /
    // |F^-T N|, patches V^(2/3) J |F^-T N| and resistances (J V / P) / (2 k)
    // (body_conductance.hpp).
    for (Index i : tb.surface.indices) {
      Mat3 FinvT = Mat3::Identity();
      Real J = 1.0;
      if (tb.F) {
        const Mat3& F = (*tb.F)[i];
        FinvT = F.inverse().transpose();
        J = F.determinant();
      }
      Real a = 0.0;
      for (std::size_t f = tb.surface.faceBegin[i]; f < tb.surface.faceBegin[i + 1]; ++f) {
        tb.faceArea[f] = tb.surface.faceArea[f];
        if (tb.F) tb.faceArea[f] *= J * (FinvT * tb.surface.faceOutward[f]).norm();
        a += tb.faceArea[f];
      }
      (*tb.surfaceArea)[i] = a;
      if (contact) {
        // Across the particle's contact face (faceNormal): its current normal and patch.
        Vec3 n = tb.surface.faceNormal[i];
        Real stretch = 1.0;
        if (tb.F) {
          const Vec3 m = FinvT * n;
          stretch = J * m.norm();
          n = m.normalized();
        }
        tb.normalNow[i] = n;
        tb.patch[i] = std::pow(body.V()[i], 2.0 / 3.0) * stretch;
        tb.resistance[i] = J * body.V()[i] / tb.patch[i] /
                           (2.0 * tb.material.conductivity((*tb.temperature)[i]));
      }
    }
    std::fill(tb.linearCoefficient.begin(), tb.linearCoefficient.end(), 0.0);
    std::fill(tb.linearTarget.begin(), tb.linearTarget.end(), 0.0);
    std::fill(tb.flux.begin(), tb.flux.end(), 0.0);
  }
  for (std::size_t c = 0; c < bcs_.size(); ++c) {
    const ThermalBoundaryCondition& bc = bcs_[c];
    ThermalBody& tb = bodies_[bc.body];
    if (bc.kind == ThermalBoundaryCondition::Kind::BodyContact) {
      ThermalBody& other = bodies_[bc.other];
      BodyConductance& pairs = contacts_[bc.pair];
      pairs.update(conductanceSide(tb, bc.particles), conductanceSide(other, bc.otherParticles));
      pairs.addDiagonal(tb.linearCoefficient.data(), other.linearCoefficient.data());
      continue;
    }
    // A held set has no surface term (its reaction comes from the conduction operator).
    if (bc.kind == ThermalBoundaryCondition::Kind::Temperature) continue;
    const auto& x = tb.body->x();
    for (std::size_t k = 0; k < bc.particles.size(); ++k) {
      const Index i = bc.particles[k];
      Real area = (*tb.surfaceArea)[i];
      if (!bc.facingBegin.empty()) {  // the faces that look the condition's way
        area = 0.0;
        for (std::size_t f = bc.facingBegin[k]; f < bc.facingBegin[k + 1]; ++f)
          area += tb.faceArea[bc.facingFaces[f]];
      }
      // The condition's rate at particle i, target - coefficient T (W).
      Real coefficient = 0.0, target = 0.0;
      switch (bc.kind) {
        case ThermalBoundaryCondition::Kind::Temperature:
        case ThermalBoundaryCondition::Kind::BodyContact: break;  // handled above
        case ThermalBoundaryCondition::Kind::Flux: target = bc.value * area; break;
        case ThermalBoundaryCondition::Kind::Source: target = bc.value * tb.body->V()[i]; break;
        case ThermalBoundaryCondition::Kind::Convection:
          coefficient = bc.h * area;
          target = coefficient * bc.ambient;
          break;
        case ThermalBoundaryCondition::Kind::Radiation: {
          // From the window's start: the tangent when cooling, the chord to the ambient when
          // heating (thermal_boundary.hpp).
          const Real Tw = (*tb.temperature)[i], Ta = bc.ambient;
          const Real es = bc.emissivity * ThermalBoundaryCondition::kStefanBoltzmann * area;
          if (Tw > Ta) {
            coefficient = 4.0 * es * Tw * Tw * Tw;
            target = es * (Ta * Ta * Ta * Ta + 3.0 * Tw * Tw * Tw * Tw);
          } else {
            coefficient = es * (Tw * Tw + Ta * Ta) * (Tw + Ta);  // the chord
            target = coefficient * Ta;
          }
          break;
        }
        case ThermalBoundaryCondition::Kind::Contact: {
          Vec3 normal;
          if (bc.tool->signedDistance(x[i], normal) <= bc.gap) {
            coefficient = patchConductance(tb, i, bc.h);
            target = coefficient * bc.tool->temperature();
          }
          break;
        }
      }
      heats_[c].coefficient[k] = coefficient;
      heats_[c].target[k] = target;
      // Flux and source are explicit (rhsExplicit), the others linear in T (rhsImplicit).
      const bool explicitPart = bc.kind == ThermalBoundaryCondition::Kind::Flux ||
                                bc.kind == ThermalBoundaryCondition::Kind::Source;
      if (explicitPart) {
        tb.flux[i] += target;
      } else {
        tb.linearCoefficient[i] += coefficient;
        tb.linearTarget[i] += target;
      }
    }
  }
}

void ThermalModule::gather(std::vector<Real>& T) const {
  T.resize(size_);
  for (const ThermalBody& tb : bodies_)
    std::copy(tb.temperature->begin(), tb.temperature->end(), T.begin() + tb.offset);
}

void ThermalModule::scatter(const std::vector<Real>& T) {
  for (ThermalBody& tb : bodies_)
    std::copy(T.begin() + tb.offset, T.begin() + tb.offset + tb.body->size(),
              tb.temperature->begin());
}

void ThermalModule::advance(Scene& scene, Real t, Real dt) {
  // The deformation (and with it the conduction operator and the surface areas) is frozen
  // over the window: it changes only between windows, when mechanics has moved.
  for (ThermalBody& tb : bodies_)
    if (tb.F) updateConduction(tb);
  updateBoundaryTerms(scene);
  if (windows_ > 0) integrator_->problemChanged();
  gather(state_);
  for (const ThermalBody& tb : bodies_)  // prescribed temperatures hold exactly
    for (std::size_t i = 0; i < tb.body->size(); ++i)
      if (tb.prescribed[i]) state_[tb.offset + i] = tb.prescribedValue[i];
  windowStart_ = state_;  // (the prescribed particles' jump to their value is not a window's)
  // The explicit limit costs about 45 right-hand sides (24 Lanczos products and the O(deg^2)
  // diagonal), more than an integrator's whole work on a short coupled window (37 for DIRK,
  // 5 for ERK on the hot forging's windows of 50 steps). Forward Euler needs it every window
  // (its substeps); for the others it only reports (the stiffness ratio, the range guard's
  // hint), so it is sampled on the first window and every kReportLimitEvery-th after.
  // (Estimated on every window, it took about 6.4 s of the coupled forging's 6.9 s of thermal
  // time with arkode-erk, the integration 0.5 s: bench/README.md, nineteenth pass.)
  limitCached_ = false;  // the operator and the boundary terms were just updated
  const bool sample = integrator_->usesExplicitLimit() || windows_ % kReportLimitEvery == 0;
  if (sample) lastStableStep_ = explicitStableStep(state_.data());
  lastWindow_ = dt;
  if (sample && lastStableStep_ > 0.0) maxRatio_ = std::max(maxRatio_, dt / lastStableStep_);
  updatePhysicalRange(dt);
  const auto start = std::chrono::steady_clock::now();
  try {
    integrator_->advance(*this, t, dt, state_);
  } catch (const InstabilityError& e) {
    // The integrator knows its window, not the run's step: the diagnosis names both.
    std::ostringstream os;
    os << "thermal: at step " << scene.step << " (t = " << scene.time << " s) " << e.what();
    throw InstabilityError(os.str());
  }
  integrationTime_ +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  scatter(state_);
  accountHeat(dt);
  // heat_source is the sum of what the exchanges added for this window: consumed, it starts the
  // next window at zero, so several sources (plastic, friction, user) can each add their part.
  for (ThermalBody& tb : bodies_) std::fill(tb.heatSource->begin(), tb.heatSource->end(), 0.0);
  ++windows_;
}

void ThermalModule::accountHeat(Real dt) {
  const std::vector<Real>& integral = integrator_->temperatureIntegral();
  if (integral.size() != state_.size())
    throw std::logic_error("thermal: integrator " + integrator_->name() + " returned " +
                           std::to_string(integral.size()) + " temperature integrals for " +
                           std::to_string(state_.size()) + " temperatures");
  for (ThermalBody& tb : bodies_) {
    const std::size_t n = tb.body->size();
    const Real* T0 = windowStart_.data() + tb.offset;
    const Real* T1 = state_.data() + tb.offset;
    const auto& m = tb.body->m();
    const auto& V = tb.body->V();
    const auto& source = *tb.heatSource;
    Real enthalpy = 0.0, heat = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      if (tb.prescribed[i]) continue;  // held: their rows are dT/dt = 0
      enthalpy += m[i] * tb.material.enthalpyChange(T0[i], T1[i]);
      heat += V[i] * source[i];
    }
    tb.enthalpyChange += enthalpy;
    tb.sourceHeat += heat * dt;
    if (tb.reaction.empty()) continue;
    // The reactions at the window's mean temperatures: exact for constant conductivity, the
    // operator being linear in T and frozen over the window.
    meanT_.resize(n);
    for (std::size_t i = 0; i < n; ++i) meanT_[i] = integral[tb.offset + i] / dt;
    conductivities(tb.material, meanT_.data(), static_cast<Index>(n), tb.k);
    tb.conduction.apply(meanT_.data(), tb.k.data(), tb.Q.data());
    tb.conduction.dirichletReactions(meanT_.data(), tb.k.data(), tb.Q.data(),
                                     tb.reaction.data());
  }
  for (std::size_t c = 0; c < bcs_.size(); ++c) {
    const ThermalBoundaryCondition& bc = bcs_[c];
    ConditionHeat& h = heats_[c];
    const ThermalBody& tb = bodies_[bc.body];
    const Real* S = integral.data() + tb.offset;  // int T dt over the window (K s)
    Real q = 0.0, other = 0.0;                     // J over the window
    if (bc.kind == ThermalBoundaryCondition::Kind::Temperature) {
      for (Index b : bc.particles)
        if (tb.heldBy[b] == static_cast<int>(c)) q += tb.reaction[b] * dt;
    } else if (bc.kind == ThermalBoundaryCondition::Kind::BodyContact) {
      // Into each side's free particles: a prescribed one's row ignores what it receives.
      const ThermalBody& ob = bodies_[bc.other];
      const Real* So = integral.data() + ob.offset;
      for (const BodyConductance::Pair& p : contacts_[bc.pair].pairs()) {
        const Real exchange = p.g * (So[p.j] - S[p.i]);
        if (!tb.prescribed[p.i]) q += exchange;
        if (!ob.prescribed[p.j]) other -= exchange;
      }
    } else {
      for (std::size_t k = 0; k < bc.particles.size(); ++k) {
        const Index i = bc.particles[k];
        if (!tb.prescribed[i]) q += h.target[k] * dt - h.coefficient[k] * S[i];
      }
    }
    h.heat += q;
    h.otherHeat += other;
    h.rate = q / dt;
    h.otherRate = other / dt;
  }
}

void ThermalModule::updatePhysicalRange(Real window) {
  if (!range_.set) {
    range_.set = true;
    initialHeat_ = heatContent();
    range_.dataLow = std::numeric_limits<Real>::infinity();
    range_.dataHigh = -range_.dataLow;
    auto include = [&](Real T) {
      range_.dataLow = std::min(range_.dataLow, T);
      range_.dataHigh = std::max(range_.dataHigh, T);
    };
    for (Real T : state_) include(T);  // initial and prescribed temperatures
    for (const ThermalBoundaryCondition& bc : bcs_) {
      if (bc.kind == ThermalBoundaryCondition::Kind::Convection ||
          bc.kind == ThermalBoundaryCondition::Kind::Radiation)
        include(bc.ambient);
      if (bc.kind == ThermalBoundaryCondition::Kind::Contact) include(bc.tool->temperature());
    }
  } else {
    // A temperature set from outside between windows (a test, a user exchange) is data; one
    // that the module itself left outside the band was stopped by checkState already.
    const Real tol = rangeTolerance();
    for (Real T : state_) {
      if (T < range_.low() - tol) range_.dataLow -= range_.low() - T;
      if (T > range_.high() + tol) range_.dataHigh += T - range_.high();
    }
  }
  // The heat the window puts in: the sources are constant over it (the exchanges set them).
  Real up = 0.0, down = 0.0;  // K/s
  for (const ThermalBody& tb : bodies_) {
    const Real cmin = tb.material.minSpecificHeat();
    const auto& V = tb.body->V();
    const auto& m = tb.body->m();
    const auto& source = *tb.heatSource;
    for (std::size_t i = 0; i < tb.body->size(); ++i) {
      const Real rate = (V[i] * source[i] + tb.flux[i]) / (m[i] * cmin);
      up = std::max(up, rate);
      down = std::max(down, -rate);
    }
  }
  range_.rise += window * up;
  range_.drop += window * down;
}

BodyConductance::Side ThermalModule::conductanceSide(const ThermalBody& tb,
                                                     const std::vector<Index>& particles) {
  BodyConductance::Side s;
  s.x = &tb.body->x();
  s.normal = &tb.normalNow;
  s.patch = &tb.patch;
  s.particles = &particles;
  s.faces = &tb.surface.faces;
  s.resistance = &tb.resistance;
  s.spacing = tb.body->spacing();
  s.size = tb.body->size();
  return s;
}

void ThermalModule::couple(const Real* T, bool masked) {
  if (contacts_.empty()) return;
  for (ThermalBody& tb : bodies_) std::fill(tb.coupling.begin(), tb.coupling.end(), 0.0);
  auto values = [&](const ThermalBody& tb) { return masked ? tb.v.data() : T + tb.offset; };
  for (const ThermalBoundaryCondition& bc : bcs_) {
    if (bc.kind != ThermalBoundaryCondition::Kind::BodyContact) continue;
    ThermalBody &a = bodies_[bc.body], &b = bodies_[bc.other];
    contacts_[bc.pair].addCoupling(values(a), values(b), a.coupling.data(), b.coupling.data());
  }
}

void ThermalModule::evaluate(const Real* T, Real* dTdt, int parts) {
  if (parts & kImplicit) couple(T, false);
  for (ThermalBody& tb : bodies_) {
    const Body& body = *tb.body;
    const Index n = static_cast<Index>(body.size());
    const Real* Tb = T + tb.offset;
    Real* out = dTdt + tb.offset;
    const auto& V = body.V();
    const auto& m = body.m();
    const auto& source = *tb.heatSource;
    const Real* coupling = tb.coupling.empty() ? nullptr : tb.coupling.data();
    if (parts & kImplicit) {
      conductivities(tb.material, Tb, n, tb.k);
      tb.conduction.apply(Tb, tb.k.data(), tb.Q.data());
    }
#pragma omp parallel for schedule(static)
    for (Index i = 0; i < n; ++i) {
      if (tb.prescribed[i]) {
        out[i] = 0.0;
        continue;
      }
      Real q = 0.0;  // W
      if (parts & kImplicit) {
        q += tb.Q[i] + tb.linearTarget[i] - tb.linearCoefficient[i] * Tb[i];
        if (coupling) q += coupling[i];
      }
      if (parts & kExplicit) q += V[i] * source[i] + tb.flux[i];
      out[i] = q / (m[i] * tb.material.specificHeat(Tb[i]));
    }
  }
}

void ThermalModule::rhs(Real, const Real* T, Real* dTdt) { evaluate(T, dTdt, kAll); }
void ThermalModule::rhsImplicit(Real, const Real* T, Real* dTdt) {
  evaluate(T, dTdt, kImplicit);
}
void ThermalModule::rhsExplicit(Real, const Real* T, Real* dTdt) {
  evaluate(T, dTdt, kExplicit);
}

// J v = C^-1 (-A v - h a v + G v) with the conductivities frozen at T, G the couplings of the
// body contacts. Columns of prescribed particles are dropped (their v is 0 in every Newton
// update): with A and the contacts' Laplacian symmetric this keeps J symmetric in the C inner
// product.
void ThermalModule::jacobianTimes(Real, const Real* T, const Real* v, Real* Jv) {
  for (ThermalBody& tb : bodies_) {
    const Index n = static_cast<Index>(tb.body->size());
    const Real* Tb = T + tb.offset;
    const Real* vb = v + tb.offset;
#pragma omp parallel for schedule(static)
    for (Index i = 0; i < n; ++i) {
      tb.k[i] = tb.material.conductivity(Tb[i]);
      tb.v[i] = tb.prescribed[i] ? 0.0 : vb[i];
    }
  }
  couple(v, true);  // from the masked vectors of every body
  for (ThermalBody& tb : bodies_) {
    const Body& body = *tb.body;
    const Index n = static_cast<Index>(body.size());
    const Real* Tb = T + tb.offset;
    Real* out = Jv + tb.offset;
    const auto& m = body.m();
    const Real* coupling = tb.coupling.empty() ? nullptr : tb.coupling.data();
    tb.conduction.apply(tb.v.data(), tb.k.data(), tb.Q.data());
#pragma omp parallel for schedule(static)
    for (Index i = 0; i < n; ++i)
      out[i] = tb.prescribed[i] ? 0.0
                                : (tb.Q[i] - tb.linearCoefficient[i] * tb.v[i] +
                                   (coupling ? coupling[i] : 0.0)) /
                                      (m[i] * tb.material.specificHeat(Tb[i]));
  }
}

void ThermalModule::jacobianDiagonal(Real, const Real* T, Real* diag) {
  diagonalOfJ(T, diag, 0.0);
}

// The conduction part within kPreconditionerDrift: on the coupled hot forging with arkode-dirk
// (windows of 50 steps) the exact diagonal every window cost as much as the integration itself.
void ThermalModule::preconditionerDiagonal(Real, const Real* T, Real* diag) {
  diagonalOfJ(T, diag, kPreconditionerDrift);
}

void ThermalModule::diagonalOfJ(const Real* T, Real* diag, Real drift) {
  for (ThermalBody& tb : bodies_) {
    const Body& body = *tb.body;
    const Index n = static_cast<Index>(body.size());
    const Real* Tb = T + tb.offset;
    const auto& m = body.m();
    conductivities(tb.material, Tb, n, tb.k);
    tb.conduction.diagonal(tb.k.data(), tb.Q.data(), drift);
#pragma omp parallel for schedule(static)
    for (Index i = 0; i < n; ++i)
      diag[tb.offset + i] = tb.prescribed[i] ? 0.0
                                             : -(tb.Q[i] + tb.linearCoefficient[i]) /
                                                   (m[i] * tb.material.specificHeat(Tb[i]));
  }
}

void ThermalModule::pairPattern(Eigen::SparseMatrix<Real>& A1) {
  const auto n = static_cast<Eigen::Index>(size_);
  if (A1.rows() != n || A1.cols() != n) {
    // The pattern: the diagonal and every graph pair. It is symmetric, so column c holds the
    // entries of row c: the graph's row c (sorted ascending) with c put in order. They are
    // appended column by column through Eigen's ordered-insertion API (startVec/insertBack),
    // so each pair's and each diagonal entry's place in the values is its insertion count
    // (setFromTriplets and a coeffRef search per entry took 10 ms on the 1296-particle slab,
    // most of a one-window DIRK run's set-up).
    Eigen::Index nonZeros = n;
    for (const ThermalBody& tb : bodies_)
      nonZeros += static_cast<Eigen::Index>(tb.body->graph().numPairs());
    A1.resize(n, n);
    A1.reserve(nonZeros);
    pairwiseDiagonal_.resize(size_);
    std::ptrdiff_t next = 0;
    for (ThermalBody& tb : bodies_) {
      const NeighbourGraph& graph = tb.body->graph();
      const auto o = static_cast<Eigen::Index>(tb.offset);
      tb.pairwiseEntry.resize(graph.numPairs());
      for (Index i = 0; i < static_cast<Index>(tb.body->size()); ++i) {
        A1.startVec(o + i);
        bool diagonalPlaced = false;
        auto placeDiagonal = [&] {
          pairwiseDiagonal_[o + i] = next++;
          A1.insertBack(o + i, o + i) = 0.0;
          diagonalPlaced = true;
        };
        for (Offset p = graph.begin(i); p < graph.end(i); ++p) {
          const Index j = graph.neighbours[p];
          if (!diagonalPlaced && j > i) placeDiagonal();
          tb.pairwiseEntry[p] = next++;
          A1.insertBack(o + j, o + i) = 0.0;
        }
        if (!diagonalPlaced) placeDiagonal();
      }
    }
    A1.finalize();
  }
  Real* a = A1.valuePtr();
  std::fill(a, a + A1.nonZeros(), 0.0);
}

void ThermalModule::pairwiseOperator(Real, const Real* T, Eigen::SparseMatrix<Real>& A1) {
  pairPattern(A1);
  Real* a = A1.valuePtr();
  for (ThermalBody& tb : bodies_) {
    const NeighbourGraph& graph = tb.body->graph();
    const Index nb = static_cast<Index>(tb.body->size());
    const Real* Tb = T + tb.offset;
    const std::ptrdiff_t* diagonal = pairwiseDiagonal_.data() + tb.offset;
    conductivities(tb.material, Tb, nb, tb.k);
    // Row i's pairs are written by row i only: the entries (j, i) of column i and (i, i).
#pragma omp parallel for schedule(static)
    for (Index i = 0; i < nb; ++i) {
      if (tb.prescribed[i]) continue;
      Real diag = tb.linearCoefficient[i];
      for (Offset p = graph.begin(i); p < graph.end(i); ++p) {
        const Index j = graph.neighbours[p];
        const Real g = tb.conduction.pairConductance(p, i, j, tb.k.data());
        diag += g;  // a prescribed neighbour still draws heat: the Dirichlet coupling
        if (!tb.prescribed[j]) a[tb.pairwiseEntry[p]] = -g;
      }
      a[diagonal[i]] = diag;
    }
  }
}

void ThermalModule::truncatedOperator(Real, const Real* T, Eigen::SparseMatrix<Real>& A2) {
  pairPattern(A2);
  Real* a = A2.valuePtr();
  for (ThermalBody& tb : bodies_) {
    const NeighbourGraph& graph = tb.body->graph();
    const Index nb = static_cast<Index>(tb.body->size());
    const std::ptrdiff_t* diagonal = pairwiseDiagonal_.data() + tb.offset;
    conductivities(tb.material, T + tb.offset, nb, tb.k);
    tb.galerkinPair.resize(graph.numPairs());
    tb.conduction.galerkinPairEntries(tb.k.data(), tb.galerkinPair.data());
    // A's row sums over the free particles: -Q of the free particles' indicator (in the
    // masked-vector scratch), plus the linear surface terms.
    for (Index i = 0; i < nb; ++i) tb.v[i] = tb.prescribed[i] ? 0.0 : 1.0;
    tb.conduction.apply(tb.v.data(), tb.k.data(), tb.Q.data());
#pragma omp parallel for schedule(static)
    for (Index i = 0; i < nb; ++i) {
      if (tb.prescribed[i]) continue;
      Real offDiagonal = 0.0;
      for (Offset p = graph.begin(i); p < graph.end(i); ++p) {
        const Index j = graph.neighbours[p];
        if (tb.prescribed[j]) continue;
        const Real e =
            tb.galerkinPair[p] - tb.conduction.stabilisationConductance(p, i, j, tb.k.data());
        a[tb.pairwiseEntry[p]] = e;
        offDiagonal += e;
      }
      a[diagonal[i]] = tb.linearCoefficient[i] - tb.Q[i] - offDiagonal;
    }
  }
}

void ThermalModule::capacity(const Real* T, Real* C) {
  for (const ThermalBody& tb : bodies_) {
    const auto& m = tb.body->m();
    for (std::size_t i = 0; i < tb.body->size(); ++i)
      C[tb.offset + i] = m[i] * tb.material.specificHeat(T[tb.offset + i]);
  }
}

// Forward Euler is stable for dt <= 2 / lambda_max with lambda_max the largest eigenvalue of
// -J = C^-1 (A + h a), which is symmetric in the C inner product. The second-order operator
// is not diagonally dominant (its stencil reaches the second ring with mixed signs), so the
// Gershgorin bound 2 max_i |J_ii| of the old pair operator no longer holds; lambda_max is
// estimated by 24 Lanczos steps on the symmetric form C^-1/2 (A + h a) C^-1/2 (a lower
// bound that converges fast for the extreme eigenvalue), raised by 10 % and never below
// max_i |J_ii| (Rayleigh quotient of a unit vector; see the floor below). Checked against the
// dense spectrum in test_thermal_units (ThermalStableStep). The result is the limit 2 / lambda,
// i.e. about 1.8 / lambda_max: forward Euler's 0.9 safety factor then keeps a margin.
Real ThermalModule::explicitStableStep(const Real* T) {
  const std::size_t n = size_;
  // Forward Euler and the auto integrator ask again for the state advance() just estimated.
  if (limitCached_ && std::equal(T, T + n, limitT_.begin())) return limitCache_;
  limitCache_ = estimateStableStep(T);
  ++limitEstimates_;
  limitT_.assign(T, T + n);
  limitCached_ = true;
  return limitCache_;
}

Real ThermalModule::estimateStableStep(const Real* T) {
  const std::size_t n = size_;
  LanczosWork& w = lanczos_;
  for (std::vector<Real>* v : {&w.C, &w.d, &w.q, &w.z, &w.Jz}) v->resize(n);
  w.qPrev.assign(n, 0.0);
  std::vector<Real>&C = w.C, &d = w.d, &q = w.q, &qPrev = w.qPrev, &z = w.z, &Jz = w.Jz;
  capacity(T, C.data());
  // For an integrator that asks every window (forward Euler), after the first window, the
  // floor's diagonal is the kept one (ThermalRhs::preconditionerDiagonal: kept while every k_i
  // and Khat_i stays within kPreconditionerDrift, 2 %, so the diagonal within about 4 %, more
  // for a strongly anisotropic Khat). The exact one is half the estimate's cost (its
  // second-ring terms), and the floor is a guard 25-30 % below 1.1 x the Lanczos value
  // (measured on the slab and the forging), so the limit is the same unless Lanczos falls
  // short by about 20 % or more (and then at most a few per cent larger than with the exact
  // floor; a checkpoint does not hold the kept diagonal, so a restart is then not bit-exact).
  // Elsewhere, and for the auto integrator's pick on the first window, the exact one: it also
  // renews the kept diagonal that DIRK's Jacobi preconditioner reads on the sampled windows.
  if (integrator_->usesExplicitLimit() && windows_ > 0)
    preconditionerDiagonal(0.0, T, d.data());
  else
    jacobianDiagonal(0.0, T, d.data());
  Real worstDiag = 0.0;
  for (Real v : d) worstDiag = std::max(worstDiag, -v);
  std::vector<char>& free = w.free;
  free.assign(n, 1);
  for (const ThermalBody& tb : bodies_)
    for (std::size_t i = 0; i < tb.body->size(); ++i)
      if (tb.prescribed[i]) free[tb.offset + i] = 0;
  // Start: an alternating-sign vector rich in the highest modes, deterministic.
  Real norm = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    q[i] = free[i] ? ((i % 2) ? 1.0 : -1.0) * (1.0 + 0.37 * std::sin(1.3 * i)) : 0.0;
    norm += q[i] * q[i];
  }
  if (norm == 0.0) return std::numeric_limits<Real>::infinity();
  norm = std::sqrt(norm);
  for (Real& v : q) v /= norm;
  constexpr int kIterations = 24;
  Real alpha[kIterations], beta[kIterations];
  int m = 0;
  Real betaPrev = 0.0;
  for (int it = 0; it < kIterations; ++it) {
    for (std::size_t i = 0; i < n; ++i) z[i] = q[i] / std::sqrt(C[i]);
    jacobianTimes(0.0, T, z.data(), Jz.data());  // w = -C^1/2 J C^-1/2 q
    Real a = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      Jz[i] = -Jz[i] * std::sqrt(C[i]);
      a += q[i] * Jz[i];
    }
    alpha[m++] = a;
    Real b = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      Jz[i] -= a * q[i] + betaPrev * qPrev[i];
      b += Jz[i] * Jz[i];
    }
    b = std::sqrt(b);
    if (!(b > 1e-12 * std::abs(a))) break;
    beta[m - 1] = b;
    for (std::size_t i = 0; i < n; ++i) {
      qPrev[i] = q[i];
      q[i] = Jz[i] / b;
    }
    betaPrev = b;
  }
  // The tridiagonal matrix on the stack (at most kIterations square): no allocation.
  using Small = Eigen::Matrix<Real, Eigen::Dynamic, Eigen::Dynamic, 0, kIterations, kIterations>;
  Small Tm = Small::Zero(m, m);
  for (int i = 0; i < m; ++i) {
    Tm(i, i) = alpha[i];
    if (i + 1 < m) Tm(i, i + 1) = Tm(i + 1, i) = beta[i];
  }
  const Real lanczos = Eigen::SelfAdjointEigenSolver<Small>(Tm).eigenvalues().maxCoeff();
  const Real lambda = std::max(1.1 * lanczos, worstDiag);
  return lambda > 0.0 ? 2.0 / lambda : std::numeric_limits<Real>::infinity();
}

Real ThermalModule::stableStep(const Scene&) const {
  std::vector<Real> T;
  gather(T);
  return const_cast<ThermalModule*>(this)->explicitStableStep(T.data());
}

// The paper's estimate dt_T ~ dr^2 / (2 d alpha), d = 3, for the summary.
Real ThermalModule::paperStableStep() const {
  Real dt = std::numeric_limits<Real>::infinity();
  for (const ThermalBody& tb : bodies_) {
    Real cmin = std::numeric_limits<Real>::infinity();
    for (Real T : *tb.temperature) cmin = std::min(cmin, tb.material.specificHeat(T));
    const Real alpha = tb.material.maxConductivity() / (tb.body->density() * cmin);
    const Real dr = tb.body->spacing();
    dt = std::min(dt, dr * dr / (6.0 * alpha));
  }
  return dt;
}

std::string ThermalModule::describe(std::size_t k) const {
  for (const ThermalBody& tb : bodies_)
    if (k >= tb.offset && k < tb.offset + tb.body->size()) {
      const std::size_t i = k - tb.offset;
      std::ostringstream os;
      os << "particle " << i << " of body '" << tb.body->name() << "' at X = ("
         << tb.body->X()[i].transpose() << ") m, quantity temperature";
      return os.str();
    }
  return "entry " + std::to_string(k);
}

// The range guard's tolerance (K): overshoot_tolerance of the range, or the integrator's
// accepted error at the range's temperatures if larger (PhysicalRange::tolerance).
Real ThermalModule::rangeTolerance() const {
  const Real scale = std::max(std::abs(range_.low()), std::abs(range_.high()));
  return range_.tolerance(overshootTolerance_, integrator_->acceptedError(scale));
}

void ThermalModule::checkState(const Scene& scene) const {
  const Real tol = rangeTolerance();
  for (const ThermalBody& tb : bodies_)
    for (std::size_t i = 0; i < tb.body->size(); ++i) {
      const Real T = (*tb.temperature)[i];
      const bool finite = std::isfinite(T) && T > 0.0;
      if (finite && (!range_.set || (T >= range_.low() - tol && T <= range_.high() + tol)))
        continue;
      std::ostringstream os;
      os << "thermal: at step " << scene.step << " (t = " << scene.time << " s) "
         << describe(tb.offset + i) << " = " << T << " K ";
      if (!finite) {
        os << "is not a positive finite temperature";
      } else {
        os << "is outside the physical range [" << range_.low() << ", " << range_.high()
           << "] K (initial and boundary temperatures [" << range_.dataLow << ", "
           << range_.dataHigh << "] K, widened by the heat put in: +" << range_.rise << " K, -"
           << range_.drop << " K; tolerance " << tol << " K: overshoot_tolerance "
           << overshootTolerance_ << " of the range, or the integrator's accepted error if "
           << "larger)";
      }
      os << ". Hint: ";
      const Real ratio = lastStableStep_ > 0.0 ? lastWindow_ / lastStableStep_ : 0.0;
      std::ostringstream r;
      r << std::fixed << std::setprecision(ratio < 10.0 ? 1 : 0) << ratio;
      os.precision(3);
      if (integrator_->unconditionallyStable())
        os << "the implicit integrator " << integrator_->name()
           << " is stable at any window; tighten rtol/atol, or check the boundary conditions "
              "and heat sources for unphysical values.";
      else
        os << "thermal window is " << r.str() << "x the explicit limit (window " << lastWindow_
           << " s, limit " << lastStableStep_ << " s"
           << (integrator_->usesExplicitLimit() ? "" : ", as last sampled") << ") with the "
           << "explicit integrator "
           << integrator_->name()
           << (ratio > 1.0 ? ": use arkode-dirk (or integrator: {type: auto})."
                           : ": check the boundary conditions and heat sources.");
      throw InstabilityError(os.str());
    }
}

Real ThermalModule::heatContent() const {
  Real e = 0.0;
  for (const ThermalBody& tb : bodies_)
    for (std::size_t i = 0; i < tb.body->size(); ++i) {
      const Real T = (*tb.temperature)[i];
      e += tb.body->m()[i] * tb.material.specificHeat(T) * T;
    }
  return e;
}

void ThermalModule::recordHistory(const Scene&, HistoryRow& row) const {
  for (const ThermalBody& tb : bodies_) {
    const auto& T = *tb.temperature;
    const auto [lo, hi] = std::minmax_element(T.begin(), T.end());
    row.set("T_min_" + tb.body->name(), "K", *lo);
    row.set("T_max_" + tb.body->name(), "K", *hi);
  }
  row.set("thermal_heat_content", "J", heatContent());
  for (const ConditionHeat& h : heats_) {
    row.set(h.heatColumn, "J", h.heat);
    row.set(h.rateColumn, "W", h.rate);
  }
  for (const ThermalBoundaryCondition& bc : bcs_) {
    if (bc.kind != ThermalBoundaryCondition::Kind::BodyContact) continue;
    const ThermalBody &a = bodies_[bc.body], &b = bodies_[bc.other];
    const BodyConductance& pairs = contacts_[bc.pair];
    const std::string names = a.body->name() + "_" + b.body->name();
    // At the pairs of the last window (the contact's state while the window ran).
    row.set("contact_area_" + names, "m^2", pairs.area());
    row.set("contact_heat_rate_" + names, "W",
            pairs.heatRate(a.temperature->data(), b.temperature->data()));
  }
}

void ThermalModule::saveState(ModuleArrays& state) const {
  StateWriter w(state);
  w.put("windows", windows_);
  w.put("last_stable_step", lastStableStep_);
  w.put("last_window", lastWindow_);
  w.put("range", std::vector<Real>{range_.set ? 1.0 : 0.0, range_.dataLow, range_.dataHigh,
                                   range_.rise, range_.drop, maxRatio_, initialHeat_});
  std::vector<Real> balance;  // per body its enthalpy and source heat, per condition its heats
  for (const ThermalBody& tb : bodies_) balance.insert(balance.end(), {tb.enthalpyChange,
                                                                       tb.sourceHeat});
  for (const ConditionHeat& h : heats_)
    balance.insert(balance.end(), {h.heat, h.otherHeat, h.rate, h.otherRate});
  w.put("heat_balance", balance);
  for (const ThermalBody& tb : bodies_) {
    const std::string name = tb.body->name();
    w.put("linear_coefficient." + name, tb.linearCoefficient);
    w.put("linear_target." + name, tb.linearTarget);
    w.put("flux." + name, tb.flux);
  }
  for (const ThermalBoundaryCondition& bc : bcs_)
    if (bc.kind == ThermalBoundaryCondition::Kind::BodyContact)
      contacts_[bc.pair].save(state[contactStateName(bc)]);
  ModuleArrays own;
  integrator_->saveState(own);
  for (auto& [name, values] : own) state["integrator." + name] = std::move(values);
}

void ThermalModule::restoreState(const ModuleArrays& state) {
  const StateReader r(state, "module 'thermal'");
  windows_ = r.integer("windows");
  limitCached_ = false;
  lastStableStep_ = r.real("last_stable_step");
  lastWindow_ = r.real("last_window");
  const std::vector<Real>& range = r.array("range", 7);
  range_ = {range[0] != 0.0, range[1], range[2], range[3], range[4]};
  maxRatio_ = range[5];
  initialHeat_ = range[6];
  integrator_->restoreState(withPrefix(state, "integrator."));
  const std::vector<Real>& balance =
      r.array("heat_balance", 2 * bodies_.size() + 4 * heats_.size());
  const Real* v = balance.data();
  for (ThermalBody& tb : bodies_) {
    tb.enthalpyChange = *v++;
    tb.sourceHeat = *v++;
  }
  for (ConditionHeat& h : heats_) {
    h.heat = *v++;
    h.otherHeat = *v++;
    h.rate = *v++;
    h.otherRate = *v++;
  }
  // The boundary terms and the body contacts' pairs of the window the checkpoint fell in, as
  // the uninterrupted run has them until its next advance() renews them: the history reports
  // the pairs, and with automatic windows (coupling.thermal_every_steps 0) stableStep reads
  // the terms at the next window's start. initialize() built them for the reference
  // configuration and the initial temperatures: a restart on a window boundary then chose
  // another window (found in review). The conduction operator follows F alone: renewed from
  // the restored F, it is on a window boundary the one advance() left at the end of the last
  // window; inside a window it differs from the uninterrupted run's, but nothing reads it
  // before the next advance() renews it (only a run that stops inside the window reports the
  // summary's stabilisation counts of the later F).
  for (ThermalBody& tb : bodies_) {
    const std::string name = tb.body->name();
    r.get("linear_coefficient." + name, tb.linearCoefficient);
    r.get("linear_target." + name, tb.linearTarget);
    r.get("flux." + name, tb.flux);
    if (tb.F) updateConduction(tb);
  }
  for (const ThermalBoundaryCondition& bc : bcs_)
    if (bc.kind == ThermalBoundaryCondition::Kind::BodyContact)
      contacts_[bc.pair].restore(r.array(contactStateName(bc)), bodies_[bc.body].body->size(),
                                 bodies_[bc.other].body->size(), "module 'thermal' array '" +
                                                                     contactStateName(bc) + "'");
}

std::string ThermalModule::contactStateName(const ThermalBoundaryCondition& bc) const {
  return "body_contact." + bodies_[bc.body].body->name() + "." + bodies_[bc.other].body->name();
}

void ThermalModule::writeSummary(nlohmann::json& summary) const {
  nlohmann::json& j = summary["thermal"];
  j["integrator"] = integrator_->summary();
  j["windows"] = windows_;
  // Wall time inside the integrator (this process; the cost integrators are compared by,
  // without the set-up, the stable-step estimate and the outputs they share).
  j["integration_time_s"] = integrationTime_;
  j["explicit_stable_step_s"] = lastStableStep_ > 0.0 ? lastStableStep_ : stableStep(Scene{});
  j["paper_stable_step_estimate_s"] = paperStableStep();
  j["heat_content_J"] = heatContent();
  // Against the heat put in (plastic, friction, sources): the thermal energy balance.
  j["heat_content_change_J"] = range_.set ? heatContent() - initialHeat_ : 0.0;
  j["window_s"] = lastWindow_;
  j["stiffness_ratio"] = maxRatio_;  // the largest window / explicit limit of the run
  // (sampled every kReportLimitEvery windows unless the integrator uses the limit)
  j["explicit_limit_estimates"] = limitEstimates_;
  j["physical_range_K"] = {range_.low(), range_.high()};
  for (const ThermalBody& tb : bodies_) {
    nlohmann::json& b = j["bodies"][tb.body->name()];
    b["surface_particles"] = tb.surface.indices.size();
    b["surface_area_m2"] = tb.surface.totalArea();  // reference configuration
    b["surface_from_lattice"] = tb.surface.lattice;  // else from the kernel gradient
    b["conduction_stabilisation"] = tb.conduction.stabilisation();
    b["dirichlet_corrected_rows"] = tb.conduction.correctedRows();
    b["dirichlet_uncorrected_rows"] = tb.conduction.weakRows();
  }
  writeHeatBalance(j["heat_balance"]);
  for (const ThermalBoundaryCondition& bc : bcs_) {
    if (bc.kind != ThermalBoundaryCondition::Kind::BodyContact) continue;
    const ThermalBody &a = bodies_[bc.body], &b = bodies_[bc.other];
    const BodyConductance& pairs = contacts_[bc.pair];
    j["body_contacts"].push_back(
        {{"bodies", {a.body->name(), b.body->name()}},
         {"pairs", pairs.pairs().size()},
         {"area_m2", pairs.area()},
         {"conductance_W_per_K", pairs.conductance()},
         {"heat_rate_W", pairs.heatRate(a.temperature->data(), b.temperature->data())}});
  }
}

void ThermalModule::writeHeatBalance(nlohmann::json& j) const {
  j["conditions"] = nlohmann::json::array();
  std::vector<Real> boundary(bodies_.size(), 0.0), scale(bodies_.size(), 0.0);
  for (std::size_t c = 0; c < bcs_.size(); ++c) {
    const ThermalBoundaryCondition& bc = bcs_[c];
    const ConditionHeat& h = heats_[c];
    nlohmann::json e = {{"label", h.label},
                        {"type", bc.type},
                        {"body", bodies_[bc.body].body->name()},
                        {"set", bcInputs_[c].string("set")},
                        {"heat_J", h.heat},
                        {"last_window_heat_rate_W", h.rate}};
    boundary[bc.body] += h.heat;
    scale[bc.body] += std::abs(h.heat);
    if (bc.kind == ThermalBoundaryCondition::Kind::BodyContact) {
      e["other_body"] = bodies_[bc.other].body->name();
      e["other_set"] = bcInputs_[c].string("other_set");
      e["other_heat_J"] = h.otherHeat;  // -heat_J unless one side holds particles
      e["other_last_window_heat_rate_W"] = h.otherRate;
      boundary[bc.other] += h.otherHeat;
      scale[bc.other] += std::abs(h.otherHeat);
    }
    j["conditions"].push_back(e);
  }
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    const ThermalBody& tb = bodies_[b];
    const Real residual = tb.enthalpyChange - tb.sourceHeat - boundary[b];
    const Real largest = std::max({std::abs(tb.enthalpyChange), std::abs(tb.sourceHeat),
                                   scale[b]});
    j["bodies"][tb.body->name()] = {
        {"enthalpy_change_J", tb.enthalpyChange},
        {"source_heat_J", tb.sourceHeat},
        {"boundary_heat_J", boundary[b]},
        {"residual_J", residual},
        {"relative_residual", largest > 0.0 ? std::abs(residual) / largest : 0.0}};
  }
}

}  // namespace tlsph
