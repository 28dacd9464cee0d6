#include "physics/mechanics/mechanics_module.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>

#include "framework/errors.hpp"

namespace tlsph {

TLSPH_REGISTER(ModuleRegistry, MechanicsModule, "mechanics")

struct MechanicsModule::BodyState {
  Body* body = nullptr;
  MechanicalMaterial material;
  DeformationGradient kinematics;
  InternalForce internal;
  ToolContact contact;
  ToolFriction toolFriction;  // the tools' friction forces (empty when no tool has friction)
  std::vector<Vec3> trial;    // friction's trial velocities (contact_law.hpp; empty without)
  std::vector<std::uint8_t> prescribed;  // 1: velocity prescribed in full (with body friction)
  int contactSide = -1;  // its side of the body contact: its index in bodies_ (-1: none)
  VelocityConstraints constraints;

  // Fields of the body (declared by this module).
  std::vector<Vec3>* v;
  std::vector<Mat3>* F;
  std::vector<Mat3>* sigma;
  std::vector<Real>* ep;
  std::vector<Real>* dep;
  std::vector<Real>* epRate;
  std::vector<Real>* sigmaY;
  std::vector<Real>* T;
  std::vector<Real>* thermalRate;
  std::vector<Real>* J;
  std::vector<Real>* frictionPower;
  std::vector<Real>* bodyFrictionPower;

  // Private per-particle state.
  std::vector<Mat3> P, B;                 // first Piola-Kirchhoff stress, V P L^{-1}
  std::vector<Real> mass;                 // inertial mass (mass scaling applied)
  Real uniformMass = 0.0;                 // commonValue(mass)
  std::vector<Real> c, rho;               // sound speed, current density
  std::vector<Real> hourglassModulus;     // M_i of hourglass_control.hpp
  std::vector<Real> thermalJ, energyDensity, pressureOffset;
  std::vector<YieldCache> yieldCache;     // stress_update.hpp (not state: a memo)
  mutable std::vector<Real> stepBound;    // the stable step's pass-1 bounds, for its pass 2
  // What advance() found on its way through the particles (byproductsFresh_ in the header),
  // for the stable step and the state check that follow it: sqrt(smallestStretchBound(F^{n+1})) per
  // particle from the stress phase; the particle of pass 1's smallest bound from the last
  // kick; the smallest index whose x, v, sigma is not finite or J <= 0 (n if none).
  std::vector<Real> stretchRoot;
  Index lowestAt = 0;
  Index firstBad = std::numeric_limits<Index>::max();
  ParticleForces forces;                  // f^{n+1} (stress + hourglass + viscosity)
  std::vector<Vec3> contactForce;         // contact part
  std::vector<Vec3> total;                // all forces
  std::vector<Real> toolSum;              // 3 per tool, this body's contact force sums
  Real forceNorm = 0.0;                   // sum |f|^2 / m over the free components, at f^n
  Real deepestInTool = 0.0;               // smallest centre-to-tool signed distance (m)
};

namespace {

std::vector<std::string> splitNames(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  for (char ch : s + ",") {
    if (ch == ',' || ch == ' ') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else {
      cur += ch;
    }
  }
  return out;
}

using std::sqrt;  // soundSpeed's Real form; Lanes4's sqrt is found through its type

// soundSpeed is shared by the scalar and the four-lane forms (S = Real or Lanes4): each lane
// computes what the scalar does, bit for bit (IEEE division and square root; no operation
// to contract). max(x, 0) keeping a NaN x as std::max(x, 0.0) does: vector max returns its
// second operand for a NaN.
inline Real nonNegative(Real x) { return std::max(x, 0.0); }
#if TLSPH_SIMD
inline Lanes4 nonNegative(Lanes4 x) { return max(Lanes4(0.0), x); }
#endif
// Sound speed sqrt(M / rho J) of a particle with wave modulus M, density rho and J (m/s):
// the speed in the reference configuration, which the stable step and viscosity use.
template <class S>
S soundSpeed(S waveModulus, S rho, S J) {
  return sqrt(nonNegative(waveModulus) / rho * nonNegative(J));
}
// The stable step's cheap lower bound h sqrt(bound(lambda)) / (c + |v|) (stableStep), from
// the square root of smallestStretchBound.
inline Real stepBoundOf(Real h, Real c, Real speed, Real stretchRoot) {
  return h / (c + speed) * stretchRoot;
}
// Merges a thread's smallest value and its index into the team's (inside a critical
// section): the smallest, the lower index on a tie, as a serial scan finds it.
inline void mergeLowest(Real mine, Index myAt, Real& lowest, Index& at) {
  if (mine < lowest || (mine == lowest && myAt < at)) lowest = mine, at = myAt;
}
Schema initialVelocitySchema() {
  Schema s("initial-velocity", "Initial velocity of a particle set of a body.");
  s.string("body", "name of the body");
  s.string("set", "particle set of the body").defaultValue("all");
  s.vec3("velocity", "m/s", "initial velocity");
  return s;
}

[[maybe_unused]] const bool registeredHelp = [] {
  HelpIndex::instance().add({"mechanics-section", "initial-velocity", &initialVelocitySchema});
  return true;
}();

}  // namespace

Schema MechanicsModule::schema() {
  Schema s("mechanics",
           "Corrected total-Lagrangian SPH solid mechanics: hypoelastic-plastic stress (Jaumann "
           "rate, J2 radial return), hourglass control, artificial viscosity, explicit "
           "kick-drift-kick time integration, penalty contact with rigid tools and between "
           "bodies.");
  s.string("bodies", "bodies this module moves: 'all', or names separated by commas")
      .defaultValue("all");
  s.real("cfl", "1", "Courant number C of the stable step dt = C min(h_i / (c_i + |v_i|))")
      .defaultValue(0.3).positive().atMost(1.0);
  s.real("hourglass_coefficient", "1",
         "Ganzenmuller hourglass control coefficient alpha (0 switches it off)")
      .defaultValue(10.0).nonNegative();
  s.string("hourglass_modulus",
           "modulus scaling the hourglass penalty: 'youngs' (E, Ganzenmuller 2015) or 'tangent' "
           "(E where elastic, the elastic-plastic tangent where yielding; see "
           "hourglass_control.hpp)")
      .defaultValue("tangent").oneOf({"youngs", "tangent"});
  s.real("viscosity_alpha", "1",
         "linear Monaghan artificial viscosity coefficient (see artificial_viscosity.hpp)")
      .defaultValue(0.1).nonNegative();
  s.real("viscosity_beta", "1", "quadratic Monaghan artificial viscosity coefficient")
      .defaultValue(0.0).nonNegative();
  s.real("mass_scaling", "1",
         "factor on the inertial masses (quasi-static runs; the step grows with its square "
         "root). Watch kinetic_internal_ratio in history.csv")
      .defaultValue(1.0).atLeast(1.0);
  s.real("contact_penalty", "1",
         "contact stiffness k = contact_penalty * E * spacing of the body").defaultValue(1.0)
      .positive();
  s.real("contact_gap", "1", "contact radius of a particle, in particle spacings")
      .defaultValue(0.5).nonNegative();
  s.real("contact_damping", "1", "normal contact damping, as a fraction of critical")
      .defaultValue(0.0).nonNegative().atMost(1.0);
  s.boolean("body_contact",
            "penalty contact between the particles of different bodies of this module, with the "
            "contact_* keys' law (body_contact.hpp; on by default with two or more bodies, which "
            "must then start apart and have spacings within a factor 2; a body's contact with "
            "itself is not detected)")
      .defaultValue(true);
  s.real("body_friction", "1", "Coulomb friction coefficient of the contact between bodies")
      .defaultValue(0.0).nonNegative();
  s.real("energy_error_bound", "1",
         "energy balance error (fraction of the largest energy input) beyond which the run "
         "stops as unstable, checked after the first 50 steps; 0 switches the guard off")
      .defaultValue(0.05).nonNegative();
  s.sectionList("boundary_conditions",
                "prescribed velocities of particle sets (body, set, vx/vy/vz, velocity or fixed)")
      .defaultValue("[]").documentedBy("velocity-bc");
  s.sectionList("initial_velocity", "initial velocities of particle sets (body, set, velocity)")
      .defaultValue("[]").documentedBy("initial-velocity");
  return s;
}

MechanicsModule::~MechanicsModule() = default;

MechanicsModule::MechanicsModule(const Input& in, Scene& scene)
    : cfl_(in.real("cfl")),
      hourglassAlpha_(in.real("hourglass_coefficient")),
      hourglassTangent_(in.string("hourglass_modulus") == "tangent"),
      viscosityAlpha_(in.real("viscosity_alpha")),
      viscosityBeta_(in.real("viscosity_beta")),
      massScaling_(in.real("mass_scaling")) {
  contact_.penalty = in.real("contact_penalty");
  contact_.gap = in.real("contact_gap");
  contact_.damping = in.real("contact_damping");
  energyGuard_.bound = in.real("energy_error_bound");

  std::vector<Body*> selected;
  const std::string names = in.string("bodies");
  if (names == "all") {
    for (auto& b : scene.bodies) selected.push_back(b.get());
  } else {
    for (const auto& n : splitNames(names)) {
      Body* body = &scene.body(n, in, "bodies");
      // Twice, it would declare the body's fields twice (a set-up error naming no key).
      if (std::find(selected.begin(), selected.end(), body) != selected.end())
        in.fail("bodies", "'" + n + "' twice", "each body once");
      selected.push_back(body);
    }
  }

  // Validate the lists before declaring anything, so that an input error leaves the bodies as
  // they were.
  auto selectedBody = [&](const Input& e) -> Body& {
    Body& body = scene.body(e.string("body"), e, "body");
    if (std::find(selected.begin(), selected.end(), &body) == selected.end())
      e.fail("body", "'" + body.name() + "'", "a body the mechanics module acts on (see 'bodies')");
    body.set(e.string("set"), e, "set");  // exists and is not empty
    return body;
  };
  std::vector<std::pair<Body*, Input>> initialVelocities, constraints;
  for (const Input& raw : in.sectionList("initial_velocity")) {
    Input e = raw.validated(initialVelocitySchema());
    initialVelocities.emplace_back(&selectedBody(e), e);
  }
  for (const Input& raw : in.sectionList("boundary_conditions")) {
    Input e = raw.validated(VelocityConstraints::schema());
    Body* body = &selectedBody(e);
    VelocityConstraints(body->size()).add(*body, e);  // checks the form of the entry
    constraints.emplace_back(body, e);
  }
  for (Body* body : selected) MechanicalMaterial::fromBody(*body);  // material errors first

  const std::string owner = "mechanics";
  for (Body* body : selected) {
    auto b = std::make_unique<BodyState>();
    b->body = body;
    b->material = MechanicalMaterial::fromBody(*body);
    if (body->graph().numParticles() != body->size()) body->buildReference();
    const std::size_t n = body->size();
    FieldStore& f = body->fields;
    // The body section's initial_velocity; the module's initial_velocity list refines it per set.
    b->v = &f.declare<Vec3>(field::kVelocity, owner, "m/s", body->initialVelocity);
    b->F = &f.declare<Mat3>(field::kDeformationGradient, owner, "1", Mat3::Identity());
    b->sigma = &f.declare<Mat3>(field::kCauchyStress, owner, "Pa", Mat3::Zero());
    b->ep = &f.declare<Real>(field::kPlasticStrain, owner, "1", 0.0);
    b->dep = &f.declare<Real>(field::kPlasticStrainIncrement, owner, "1", 0.0, false);
    b->epRate = &f.declare<Real>(field::kPlasticStrainRate, owner, "1/s", 0.0);
    b->sigmaY = &f.declare<Real>(field::kFlowStress, owner, "Pa", 0.0);
    b->T = &f.declare<Real>(field::kMaterialTemperature, owner, "K", body->initialTemperature(),
                            false);
    b->thermalRate = &f.declare<Real>(field::kThermalStrainRate, owner, "1/s", 0.0, false);
    b->J = &f.declare<Real>(field::kJacobian, owner, "1", 1.0);
    b->frictionPower = &f.declare<Real>(field::kFrictionPower, owner, "W", 0.0);
    b->bodyFrictionPower = &f.declare<Real>(field::kBodyFrictionPower, owner, "W", 0.0, false);

    const ElasticConstants& el = b->material.elastic;
    b->kinematics = DeformationGradient(*body);
    b->internal = InternalForce(*body, HourglassControl(*body, hourglassAlpha_),
                                ArtificialViscosity(*body, viscosityAlpha_, viscosityBeta_));
    b->contact = ToolContact(contact_, el.youngsModulus, body->spacing());
    if (std::any_of(scene.tools.begin(), scene.tools.end(),
                    [](const auto& t) { return t->friction() != 0.0; }))
      b->toolFriction.resize(n);
    b->constraints = VelocityConstraints(n);

    b->P.assign(n, Mat3::Zero());
    b->B.assign(n, Mat3::Zero());
    b->mass.resize(n);
    for (std::size_t i = 0; i < n; ++i) b->mass[i] = massScaling_ * body->m()[i];
    b->uniformMass = commonValue(b->mass);
    b->c.assign(n, 0.0);
    b->rho.assign(n, body->density() * massScaling_);
    b->hourglassModulus.assign(n, el.youngsModulus);
    b->thermalJ.assign(n, 1.0);
    b->energyDensity.assign(n, 0.0);
    b->pressureOffset.assign(n, 0.0);
    b->yieldCache.assign(n, YieldCache{});
    b->stepBound.assign(n, 0.0);
    b->stretchRoot.assign(n, 0.0);
    b->forces.resize(n);
    b->contactForce.assign(n, Vec3::Zero());
    b->total.assign(n, Vec3::Zero());
    b->toolSum.assign(3 * scene.tools.size(), 0.0);
    bodies_.push_back(std::move(b));
  }

  auto stateOf = [&](Body* body) -> BodyState& {
    for (auto& b : bodies_)
      if (b->body == body) return *b;
    throw SetupError("internal: mechanics body state missing");
  };
  // Entries whose sets overlap must agree there: the last one silently won, so the order of
  // the list decided the impact energy. (They refine the body's own initial_velocity.)
  std::map<const Body*, std::vector<int>> givenBy;
  for (std::size_t k = 0; k < initialVelocities.size(); ++k) {
    const auto& [body, e] = initialVelocities[k];
    BodyState& b = stateOf(body);
    const Vec3 v0 = e.vec3("velocity");
    std::vector<int>& by = givenBy.try_emplace(body, body->size(), -1).first->second;
    for (Index i : body->set(e.string("set"), e, "set")) {
      if (by[i] >= 0 && (*b.v)[i] != v0) {
        const Input& other = initialVelocities[static_cast<std::size_t>(by[i])].second;
        std::ostringstream os;
        os << "[" << v0.transpose() << "] m/s at particle " << i << " of body '"
           << body->name() << "' (X = (" << body->X()[i].transpose() << ") m), where "
           << other.path() << " (set '" << other.string("set") << "') gives ["
           << (*b.v)[i].transpose() << "] m/s";
        e.fail("velocity", os.str(), "initial velocities that agree where their sets overlap");
      }
      (*b.v)[i] = v0;
      by[i] = static_cast<int>(k);
    }
  }
  for (const auto& [body, e] : constraints) stateOf(body).constraints.add(*body, e);
  bodyFriction_ = in.real("body_friction");
  for (auto& b : bodies_) {  // the friction's trial velocities and wholly prescribed particles
    const Index n = static_cast<Index>(b->body->size());
    if (!b->toolFriction.empty() || bodyFriction_ != 0.0) b->trial.assign(n, Vec3::Zero());
    if (bodyFriction_ == 0.0 || b->constraints.empty()) continue;
    b->prescribed.assign(n, 0);
    for (Index i = 0; i < n; ++i) b->prescribed[i] = b->constraints.mask(i) == 0b111;
  }
  for (const auto& body : scene.bodies)
    if (std::find(selected.begin(), selected.end(), body.get()) == selected.end())
      outsideContact_.push_back(body->name());
  if (in.boolean("body_contact") && bodies_.size() >= 2) {
    startBodyContact(in);
  } else if (bodyFriction_ != 0.0) {
    std::ostringstream os;
    os << bodyFriction_;
    in.fail("body_friction", os.str(),
            "0 without contact between bodies (it needs two or more bodies and body_contact)");
  }
  toolSumPrev_.assign(scene.tools.size(), Vec3::Zero());
  toolSumNow_.assign(scene.tools.size(), Vec3::Zero());
}

void MechanicsModule::initialize(Scene& scene) {
  for (auto& bp : bodies_) {
    BodyState& b = *bp;
    // Without a thermal module the material temperature (adiabatic heating, thermal softening)
    // is the body's only temperature: the frames show it. With one it copies `temperature`
    // (the thermal module's field, named here so that mechanics needs none of its headers).
    b.body->fields.setOutput(field::kMaterialTemperature, !b.body->fields.has("temperature"));
    const Body& body = *b.body;
    const Index n = static_cast<Index>(body.size());
    const StressUpdate update(b.material);
    b.constraints.apply(*b.v);
#pragma omp parallel for schedule(static)
    for (Index i = 0; i < n; ++i) {
      Mat3 F;
      b.kinematics.deformation(body.graph(), i, body.x(), F);
      (*b.F)[i] = F;
      MaterialPoint mp{(*b.sigma)[i], (*b.ep)[i], 1.0, 0.0, 0.0};
      const Real J = F.determinant();
      // A prescribed initial stress keeps its pressure: the EOS gives the change from it.
      mp.pressureOffset = -(*b.sigma)[i].trace() / 3.0 - b.material.eos->pressure(J, 0.0);
      b.pressureOffset[i] = mp.pressureOffset;
      const StressUpdateResult r = update.evaluate(mp, F, (*b.T)[i]);
      b.P[i] = r.P;
      b.B[i] = body.V()[i] * r.P * body.gradient().Linv[i];
      (*b.J)[i] = r.J;
      (*b.sigmaY)[i] = r.flowStress;
      b.rho[i] = massScaling_ * body.density() / r.J;
      b.c[i] = soundSpeed(r.waveModulus, b.rho[i], r.J);
    }
  }
  initialized_ = true;
  byproductsFresh_ = false;
  const Real dt0 = stableStep(scene);
  energy_ = EnergyAccount{};
  for (auto& bp : bodies_) internalForces(*bp, dt0, nullptr);
  if (bodyContact_) {
    bodyContact_->compute(dt0);
    closestRatioMin_ = bodyContact_->closest().ratio;
  }
  for (auto& bp : bodies_) {
    computeForces(*bp, scene, dt0);
    Real ke = 0.0;
    const std::vector<Vec3>& v = *bp->v;
    const ToolFriction& tf = bp->toolFriction;
    std::vector<Real>& power = *bp->frictionPower;
#pragma omp parallel for reduction(+ : ke)
    for (std::size_t i = 0; i < v.size(); ++i) {
      ke += 0.5 * bp->mass[i] * v[i].squaredNorm();
      if (!tf.empty()) power[i] = tf.power(i, v[i]);
    }
    energy_.kinetic += ke;
  }
  bodyFrictionPower(dt0);
  for (std::size_t t = 0; t < scene.tools.size(); ++t) {
    Vec3 s = Vec3::Zero();
    for (auto& bp : bodies_) s += Vec3(bp->toolSum[3 * t], bp->toolSum[3 * t + 1], bp->toolSum[3 * t + 2]);
    toolSumPrev_[t] = s;
    scene.tools[t]->force = -s;
  }
  energy_.initialKinetic = energy_.kinetic;
  energy_.updateMaxInput();
}

void MechanicsModule::internalForces(BodyState& b, Real dt, ThreadBusy* busy) {
  const Body& body = *b.body;
  b.internal.compute(body,
                     ForceState{body.x(), *b.v, *b.F, b.B, b.mass, b.c, b.rho,
                                b.hourglassModulus, b.uniformMass},
                     b.forces, busy);
  if (b.trial.empty()) return;
  // The velocity the step would end with under the internal forces, with the prescribed
  // components imposed, for the friction (contact_law.hpp).
  const std::vector<Vec3>& v = *b.v;
  const Index n = static_cast<Index>(v.size());
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    Vec3 t = v[i] + (dt / b.mass[i]) * b.forces.total[i];
    if (!b.constraints.empty()) b.constraints.impose(i, t);
    b.trial[i] = t;
  }
}

void MechanicsModule::contactForces(BodyState& b, const Scene& scene, Real dt) {
  b.contact.compute(scene.tools, b.body->x(), *b.v, b.mass, b.trial, dt, b.contactForce,
                    b.toolSum.data(), b.toolFriction, &b.deepestInTool);
  if (bodyContact_) bodyContact_->addTo(b.contactSide, b.contactForce);
}

Real MechanicsModule::bodyFrictionPower(Real dt) {
  if (!bodyContact_ || bodyFriction_ == 0.0) return 0.0;
  const Real total = bodyContact_->computeFrictionPower(dt);
  for (auto& bp : bodies_) bodyContact_->frictionPowerTo(bp->contactSide, *bp->bodyFrictionPower);
  return total;
}

namespace {
// total_i = internal + contact force of particle i, and its term of the force norm
// sum f^2 / m over the free components (the integration defect's measure).
Real totalForce(std::vector<Vec3>& total, const ParticleForces& forces,
                const std::vector<Vec3>& contact, const std::vector<Real>& mass,
                const VelocityConstraints& constraints, std::size_t i) {
  const Vec3 f = forces.total[i] + contact[i];
  total[i] = f;
  const std::uint8_t mask = constraints.empty() ? 0 : constraints.mask(static_cast<Index>(i));
  Real norm = 0.0;
  for (int c = 0; c < 3; ++c)
    if (!(mask & (1u << c))) norm += f[c] * f[c] / mass[i];
  return norm;
}
}  // namespace

void MechanicsModule::computeForces(BodyState& b, const Scene& scene, Real dt) {
  contactForces(b, scene, dt);
  Real norm = 0.0;
#pragma omp parallel for schedule(static) reduction(+ : norm)
  for (std::size_t i = 0; i < b.total.size(); ++i)
    norm += totalForce(b.total, b.forces, b.contactForce, b.mass, b.constraints, i);
  b.forceNorm = norm;
}

// The relative slack of the stable step's two-pass minimum (see stableStep).
constexpr Real kBoundMargin = 1e-6;

Real MechanicsModule::startSoundSpeed(const BodyState& b) const {
  return std::sqrt(b.material.elastic.dilatationalModulus() / (massScaling_ * b.body->density()));
}

Real MechanicsModule::stableStep(const Scene& scene) const {
  // A compressed neighbourhood is a shorter one. The linearised bound scales h with the
  // smallest principal stretch lambda; in the Taylor impact (lambda ~ 0.2 at the face) that is
  // ~2x conservative: without any stretch factor cfl 0.6 inverts particles, with sqrt(lambda)
  // cfl 0.6 runs stable and gives the same final shape to 0.1 %. The default cfl 0.3 keeps a
  // factor 2 margin on that.
  //   dt_i = h sqrt(lambda_i) / (c_i + |v_i|)
  // lambda_i needs an eigenvalue solve (8 % of a Taylor run when done for every particle), so
  // the exact minimum is found in two passes: a cheap lower bound of lambda_i
  // (smallestStretchBound) for every particle, then the exact lambda only where the bound
  // could undercut the best exact step found so far. The bound must be tight where the body is
  // barely deformed: with 2 |J| / |F|^2 alone (2/3 of the stretch at F = I) every particle
  // ahead of the impact's wave front needed the exact solve while the front's step was the
  // minimum. Gershgorin's part is exact to round-off for a diagonal C, while the closed-form
  // eigen solve is only good to ~1e-9 when two stretches nearly coincide, so a computed bound
  // can exceed the computed exact value by that much: the candidates are those within
  // kBoundMargin of the best step, or such a particle's exact step could be missed.
  Real dt = std::numeric_limits<Real>::infinity();
  for (const auto& bp : bodies_) {
    const BodyState& b = *bp;
    const std::vector<Vec3>& v = *b.v;
    const std::vector<Mat3>& F = *b.F;
    const Real h = b.body->h();
    const Index n = static_cast<Index>(v.size());
    if (n == 0) continue;
    const Real c0 = startSoundSpeed(b);
    auto scale = [&](Index i) { return h / ((initialized_ ? b.c[i] : c0) + v[i].norm()); };
    auto bound = [&](Index i) {
      return stepBoundOf(h, initialized_ ? b.c[i] : c0, v[i].norm(),
                         std::sqrt(smallestStretchBound(F[i])));
    };
    auto exact = [&](Index i) { return scale(i) * std::sqrt(smallestStretch(F[i])); };
    // Pass 1: every particle's bound, kept for pass 2, and the particle with the smallest,
    // whose exact step is the first candidate. After a step advance()'s last kick has done it
    // (byproductsFresh_); here it runs for the first step and after a restart only.
    Real* lbs = b.stepBound.data();
    Index arg = 0;
    if (byproductsFresh_) {
      arg = b.lowestAt;
    } else {
      Real lowest = std::numeric_limits<Real>::infinity();
#pragma omp parallel
      {
        Real myLowest = std::numeric_limits<Real>::infinity();
        Index myArg = 0;
#pragma omp for schedule(static) nowait
        for (Index i = 0; i < n; ++i) {
          lbs[i] = bound(i);
          if (lbs[i] < myLowest) myLowest = lbs[i], myArg = i;
        }
#pragma omp critical
        mergeLowest(myLowest, myArg, lowest, arg);
      }
    }
    const Real first = exact(arg);
    // Pass 2: every particle whose bound is below it.
    Real local = first;
#pragma omp parallel for schedule(static) reduction(min : local)
    for (Index i = 0; i < n; ++i)
      if (lbs[i] * (1.0 - kBoundMargin) < first) local = std::min(local, exact(i));
    dt = std::min(dt, cfl_ * local);
  }
  return std::min(dt, toolStepLimit(scene).dt);
}

// A moving tool may not cross more than cfl smoothing lengths of a body in a step, or its
// contact sees particles only once they are deep inside it (a die at 1e5 m/s moved 6 mm in
// one step). Zero cost for the usual slow dies and the fixed walls.
MechanicsModule::ToolLimit MechanicsModule::toolStepLimit(const Scene& scene) const {
  ToolLimit limit;
  for (const auto& tool : scene.tools) {
    const Real speed = tool->velocity().norm();
    if (speed > 0.0)
      for (const auto& bp : bodies_)
        if (cfl_ * bp->body->h() / speed < limit.dt)
          limit = {cfl_ * bp->body->h() / speed, tool.get(), bp.get()};
  }
  return limit;
}

void MechanicsModule::advance(Scene& scene, Real t, Real dt) {
  if (!initialized_) initialize(scene);
  byproductsFresh_ = false;  // until this step has made them all (an exception may stop it)
  const SectionTimer::Scope timedAdvance(phases_, advanceSlot_);
  const Real half = 0.5 * dt;
  const Real invDt = 1.0 / dt;
  // The per-particle passes around the stress and force phases run as one loop each (a
  // libgomp region costs ~3 us here, a pass over the particles' arrays more): kick, the
  // forces' work, drift and the position check before; total force, work, kick, kinetic
  // energy, the velocity check and the stable step's bounds after (byproductsFresh_).
  // Half of the trapezoidal work of the forces over the step, with v^{n+1/2}: of f^n before
  // the stress phase, of f^{n+1} after it. Particle i's terms (W).
  auto addPowers = [](const BodyState& b, std::size_t i, const Vec3& vi, Real& hg, Real& av,
                      Real& con, Real& rp) {
    if (b.internal.hourglass().active()) hg += vi.dot(b.forces.hourglass[i]);  // else zero
    av += vi.dot(b.forces.viscous[i]);
    con += vi.dot(b.contactForce[i]);
    if (!b.constraints.empty())
      rp += b.constraints.reactionPower(static_cast<Index>(i), vi, b.total[i]);
  };
  auto account = [&](Real hg, Real av, Real con, Real rp) {
    energy_.hourglass -= half * hg;
    energy_.viscous -= half * av;
    energy_.contact -= half * con;
    energy_.bcWork += half * rp;
  };
  // v_i += dt/2 f_i / m_i, then the prescribed components.
  auto kicked = [half](const BodyState& b, std::size_t i) {
    Vec3 vi = (*b.v)[i] + (half / b.mass[i]) * b.total[i];
    if (!b.constraints.empty()) b.constraints.impose(static_cast<Index>(i), vi);
    return vi;
  };

  // 1-2. kick, work of f^n, drift.
  for (auto& bp : bodies_) {
    BodyState& b = *bp;
    std::vector<Vec3>& x = b.body->x();
    std::vector<Vec3>& v = *b.v;
    const std::size_t n = x.size();
    Real hg = 0.0, av = 0.0, con = 0.0, rp = 0.0;
    Index bad = static_cast<Index>(n);
#pragma omp parallel for schedule(static) reduction(+ : hg, av, con, rp) reduction(min : bad)
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3 vi = kicked(b, i);
      v[i] = vi;
      addPowers(b, i, vi, hg, av, con, rp);
      x[i] += dt * vi;
      if (!x[i].allFinite()) bad = std::min(bad, static_cast<Index>(i));
    }
    b.firstBad = bad;
    account(hg, av, con, rp);
  }
  // The tools are already at t + dt: the coupling manager moves them before the step.

  // 3. kinematics and stress.
  for (auto& bp : bodies_) {
    const SectionTimer::Scope timedStress(phases_, stressSlot_);
    BodyState& b = *bp;
    const Body& body = *b.body;
    const Index n = static_cast<Index>(body.size());
    const StressUpdate update(b.material);
    const std::vector<Real>& V = body.V();
    Real internal = 0.0, plastic = 0.0;
    Index bad = b.firstBad;
    auto point = [&](Index i) {
      return MaterialPoint{(*b.sigma)[i], (*b.ep)[i], b.thermalJ[i], b.energyDensity[i],
                           b.pressureOffset[i], &b.yieldCache[i], (*b.epRate)[i]};
    };
    // The new state of particle i from its update (r) over the step from F^n to F1.
    auto store = [&](Index i, const MaterialPoint& mp, const StressUpdateResult& r,
                     const Mat3& F1, const Mat3& Fdot, Real& internalSum, Real& plasticSum,
                     Index& bad) {
      if (!(mp.sigma.allFinite() && r.J > 0.0)) bad = std::min(bad, i);
      // Material-side work: (P^n + P^{n+1})/2 : Fdot per reference volume.
      const Real de = 0.5 * dt * (b.P[i] + r.P).cwiseProduct(Fdot).sum();
      b.energyDensity[i] = mp.energyDensity + de;
      internalSum += V[i] * de;
      plasticSum += V[i] * r.plasticWork;
      (*b.F)[i] = F1;
      (*b.sigma)[i] = mp.sigma;
      (*b.ep)[i] = mp.plasticStrain;
      b.thermalJ[i] = mp.thermalJacobian;
      (*b.dep)[i] = r.plasticIncrement;
      (*b.epRate)[i] = r.plasticIncrement * invDt;
      (*b.sigmaY)[i] = r.flowStress;
      (*b.J)[i] = r.J;
      b.P[i] = r.P;
      b.B[i] = V[i] * r.P * body.gradient().Linv[i];
      // Non-increasing: the penalty is of total form (delta is measured from the reference), so a
      // modulus that rose again on elastic unloading would release energy it never stored.
      if (hourglassTangent_)
        b.hourglassModulus[i] = std::min(b.hourglassModulus[i], r.tangentModulus);
    };
    // Density and sound speed (four particles at once below).
    const Real rho0 = massScaling_ * body.density();
    auto sound = [&](Index i, const StressUpdateResult& r) {
      b.rho[i] = rho0 / r.J;
      b.c[i] = soundSpeed(r.waveModulus, b.rho[i], r.J);
    };
    // F^{n+1} from the drifted positions; Fdot with v^{n+1/2} equals the chord
    // (F^{n+1} - F^n) / dt to round-off, since F is linear in x (deformation_gradient.hpp).
    auto single = [&](Index i, Real& internalSum, Real& plasticSum, Index& bad) {
      Mat3 F1;
      b.kinematics.deformation(body.graph(), i, body.x(), F1);
      MaterialPoint mp = point(i);
      const Mat3 Fdot = (F1 - (*b.F)[i]) * invDt;
      const StressUpdateResult r =
          update.advance(mp, (*b.F)[i], F1, Fdot, dt, (*b.T)[i], (*b.thermalRate)[i]);
      store(i, mp, r, F1, Fdot, internalSum, plasticSum, bad);
      sound(i, r);
      b.stretchRoot[i] = std::sqrt(smallestStretchBound(F1));
    };
#if TLSPH_SIMD
    // Four particles per update (StressUpdate::advance4); a last partial block one by one.
    // The two forms agree up to FMA contraction in the trial state and the vector flow-stress
    // law's last bits in the return (within the return's tolerance: stress_update.hpp).
    const Index blocks = (n + 3) / 4;
#pragma omp parallel reduction(+ : internal, plastic) reduction(min : bad)
    {
      const ThreadBusy::Scope busy(stressBusy_);
#pragma omp for schedule(static) nowait
      for (Index blk = 0; blk < blocks; ++blk) {
        const Index i0 = 4 * blk;
        if (i0 + 4 > n) {
          for (Index i = i0; i < n; ++i) single(i, internal, plastic, bad);
          continue;
        }
        Mat3 F1[4], Fdot[4];
        MaterialPoint mp[4] = {point(i0), point(i0 + 1), point(i0 + 2), point(i0 + 3)};
        MaterialPoint* mpp[4];
        const Mat3 *F0p[4], *F1p[4], *Fdotp[4];
        Real T[4], rate[4];
        for (int k = 0; k < 4; ++k) {
          b.kinematics.deformation(body.graph(), i0 + k, body.x(), F1[k]);
          Fdot[k] = (F1[k] - (*b.F)[i0 + k]) * invDt;
          mpp[k] = &mp[k];
          F0p[k] = &(*b.F)[i0 + k];
          F1p[k] = &F1[k];
          Fdotp[k] = &Fdot[k];
          T[k] = (*b.T)[i0 + k];
          rate[k] = (*b.thermalRate)[i0 + k];
        }
        StressUpdateResult r[4];
        update.advance4(mpp, F0p, F1p, Fdotp, dt, T, rate, r);
        for (int k = 0; k < 4; ++k)
          store(i0 + k, mp[k], r[k], F1[k], Fdot[k], internal, plastic, bad);
        store4(&b.stretchRoot[i0], sqrt(smallestStretchBound(gather(F1p))));
        // sound() of the four.
        const Lanes4 J(_mm256_set_pd(r[3].J, r[2].J, r[1].J, r[0].J));
        const Lanes4 wave(_mm256_set_pd(r[3].waveModulus, r[2].waveModulus, r[1].waveModulus,
                                        r[0].waveModulus));
        const Lanes4 rho = Lanes4(rho0) / J;
        store4(&b.rho[i0], rho);
        store4(&b.c[i0], soundSpeed(wave, rho, J));
      }
    }  // each thread's busy time ends before the region's closing barrier
#else
#pragma omp parallel reduction(+ : internal, plastic) reduction(min : bad)
    {
      const ThreadBusy::Scope busy(stressBusy_);
#pragma omp for schedule(static) nowait
      for (Index i = 0; i < n; ++i) single(i, internal, plastic, bad);
    }
#endif
    b.firstBad = bad;
    energy_.internal += internal;
    energy_.plastic += plastic;
  }

  // 4-5. forces at t + dt, work, kick.
  for (auto& tool : scene.tools) tool->force.setZero();
  std::vector<Vec3>& toolNow = toolSumNow_;
  for (auto& s : toolNow) s.setZero();
  Real ke = 0.0, friction = 0.0;
  {
    // Every body's internal forces and trial velocities, then the contact between bodies (from
    // v^{n+1/2} and the trial velocities), before the loop kicks the first body.
    const SectionTimer::Scope timedForces(phases_, forceSlot_);
    for (auto& bp : bodies_) internalForces(*bp, dt, &forceBusy_);
    if (bodyContact_) {
      bodyContact_->compute(dt);
      closestRatioMin_ = std::min(closestRatioMin_, bodyContact_->closest().ratio);
    }
  }
  for (auto& bp : bodies_) {
    BodyState& b = *bp;
    {
      const SectionTimer::Scope timedForces(phases_, forceSlot_);
      contactForces(b, scene, dt);
    }
    std::vector<Vec3>& v = *b.v;
    const std::size_t n = v.size();
    Real norm = 0.0, hg = 0.0, av = 0.0, con = 0.0, rp = 0.0, k = 0.0, fr = 0.0;
    Index bad = b.firstBad;
    const ToolFriction& tf = b.toolFriction;
    std::vector<Real>& frictionPower = *b.frictionPower;
    // With v^{n+1}: the stable step's pass 1 (stableStep's bounds) and its smallest bound.
    const Real h = b.body->h();
    Real* lbs = b.stepBound.data();
    Real lowest = std::numeric_limits<Real>::infinity();
    Index lowestAt = 0;
#pragma omp parallel reduction(+ : norm, hg, av, con, rp, k, fr) reduction(min : bad)
    {
      Real myLowest = std::numeric_limits<Real>::infinity();
      Index myAt = 0;
#pragma omp for schedule(static) nowait
      for (std::size_t i = 0; i < n; ++i) {
        norm += totalForce(b.total, b.forces, b.contactForce, b.mass, b.constraints, i);
        addPowers(b, i, v[i], hg, av, con, rp);
        const Vec3 vi = kicked(b, i);
        v[i] = vi;
        k += 0.5 * b.mass[i] * vi.squaredNorm();
        if (!tf.empty()) {  // f^{n+1} with v^{n+1}
          frictionPower[i] = tf.power(i, vi);
          fr += frictionPower[i];
        }
        if (!vi.allFinite()) bad = std::min(bad, static_cast<Index>(i));
        const Real lb = stepBoundOf(h, b.c[i], vi.norm(), b.stretchRoot[i]);
        lbs[i] = lb;
        if (lb < myLowest) myLowest = lb, myAt = static_cast<Index>(i);
      }
#pragma omp critical
      mergeLowest(myLowest, myAt, lowest, lowestAt);
    }
    b.firstBad = bad;
    b.lowestAt = lowestAt;
    energy_.integrationDefect += dt * dt / 8.0 * (norm - b.forceNorm);
    b.forceNorm = norm;
    account(hg, av, con, rp);
    for (std::size_t t = 0; t < scene.tools.size(); ++t)
      toolNow[t] += Vec3(b.toolSum[3 * t], b.toolSum[3 * t + 1], b.toolSum[3 * t + 2]);
    ke += k;
    friction += fr;
  }
  friction += bodyFrictionPower(dt);
  energy_.friction += dt * friction;
  for (std::size_t t = 0; t < scene.tools.size(); ++t) {
    Tool& tool = *scene.tools[t];
    const Real w = half * (toolSumPrev_[t] + toolNow[t]).dot(tool.velocity());
    tool.work += w;
    energy_.toolWork += w;
    energy_.contact += w;  // what the tools put in goes through the contact forces
    tool.force = -toolNow[t];
    toolSumPrev_[t] = toolNow[t];
  }

  // 6. kinetic energy (summed in the kick's loop).
  energy_.kinetic = ke;
  energy_.updateMaxInput();
  if (firstInputStep_ < 0 && energy_.maxInput > 0.0) firstInputStep_ = steps_;
  lastDt_ = dt;
  ++steps_;
  byproductsFresh_ = true;
  (void)t;
}

void MechanicsModule::checkState(const Scene& scene) const {
  auto stiffnessHint = [this] {  // built only when a check fails
    std::ostringstream hint;
    hint << "the explicit step is probably too large (reduce cfl, now " << cfl_
         << "), or the hourglass/contact penalty too stiff (hourglass_coefficient "
         << hourglassAlpha_ << ", contact_penalty " << contact_.penalty << ")";
    return hint.str();
  };
  for (const auto& bp : bodies_) {
    const BodyState& b = *bp;
    const Body& body = *b.body;
    const Index n = static_cast<Index>(body.size());
    Index bad = n;
    if (byproductsFresh_) {
      bad = b.firstBad;  // advance() checked each value where it made it
    } else {
#pragma omp parallel for schedule(static) reduction(min : bad)
      for (Index i = 0; i < n; ++i) {
        const bool ok = body.x()[i].allFinite() && (*b.v)[i].allFinite() &&
                        (*b.sigma)[i].allFinite() && (*b.J)[i] > 0.0;
        if (!ok) bad = std::min(bad, i);
      }
    }
    if (bad >= n) continue;
    const Index i = bad;
    std::ostringstream os;
    os << "step " << scene.step << " (t = " << scene.time << " s): body '" << body.name()
       << "', particle " << i << " at X = (" << body.X()[i].transpose() << ") m: ";
    if (!body.x()[i].allFinite())
      os << "position is not finite";
    else if (!(*b.v)[i].allFinite())
      os << "velocity is not finite";
    else if (!(*b.sigma)[i].allFinite())
      os << "Cauchy stress is not finite";
    else
      os << "the particle is inverted (jacobian J = " << (*b.J)[i] << " <= 0)";
    os << ". Hint: " << stiffnessHint()
       << "; a very distorted region may need a finer resolution or more artificial "
          "viscosity.";
    throw InstabilityError(os.str());
  }
  // A centre a spacing inside a tool: the contact did not stop the body within a step (under
  // a contact pressure p the penetration is p / (penalty E) spacings, below 1 % for metals).
  for (const auto& bp : bodies_) {
    const Body& body = *bp->body;
    if (!(bp->deepestInTool < -body.spacing())) continue;
    for (const auto& tool : scene.tools)
      for (Index i = 0; i < static_cast<Index>(body.size()); ++i) {
        Vec3 normal;
        const Real d = tool->signedDistance(body.x()[i], normal);
        if (!(d < -body.spacing())) continue;
        std::ostringstream os;
        os << "step " << scene.step << " (t = " << scene.time << " s): body '" << body.name()
           << "', particle " << i << " at X = (" << body.X()[i].transpose()
           << ") m: quantity penetration, its centre is " << -d << " m inside tool '"
           << tool->name() << "' (more than the spacing " << body.spacing()
           << " m: the contact did not stop it; speed " << (*bp->v)[i].norm()
           << " m/s). Hint: raise contact_penalty (now " << contact_.penalty
           << ") or reduce cfl (now " << cfl_ << "), so that the contact spring stops a "
           << "particle before its centre crosses the surface";
        throw InstabilityError(os.str());
      }
  }
  if (bodyContact_ && bodyContact_->closest().ratio < BodyContact::kOverlapRatio) {
    std::ostringstream os;
    os << "step " << scene.step << " (t = " << scene.time << " s): quantity penetration, "
       << describeClosestPair() << " (under " << BodyContact::kOverlapRatio
       << "): the contact between the bodies did not hold them apart."
       << " Hint: raise contact_penalty (now " << contact_.penalty << ") or reduce cfl (now "
       << cfl_ << ")";
    throw InstabilityError(os.str());
  }
  if (firstInputStep_ < 0 || !energyGuard_.violated(energy_, steps_ - firstInputStep_)) return;
  // Energy created from nothing shows first where the particles move fastest: name that one.
  const BodyState* fastest = nullptr;
  Index at = 0;
  Real vmax = -1.0;
  for (const auto& bp : bodies_)
    for (Index i = 0; i < static_cast<Index>(bp->body->size()); ++i)
      if ((*bp->v)[i].norm() > vmax) vmax = (*bp->v)[i].norm(), fastest = bp.get(), at = i;
  std::ostringstream os;
  os << "step " << scene.step << " (t = " << scene.time << " s): "
     << energyGuard_.describe(energy_);
  if (fastest)
    os << "; fastest particle: body '" << fastest->body->name() << "', particle " << at
       << " at X = (" << fastest->body->X()[at].transpose() << ") m, quantity speed " << vmax
       << " m/s";
  os << ". Hint: energy grows without a source: " << stiffnessHint()
     << ". Raise energy_error_bound only if the imbalance is understood.";
  throw InstabilityError(os.str());
}

void MechanicsModule::startBodyContact(const Input& in) {
  const char* onByDefault = "true (the default with two or more bodies)";
  for (std::size_t a = 0; a < bodies_.size(); ++a)
    for (std::size_t b = a + 1; b < bodies_.size(); ++b) {
      const Body &A = *bodies_[a]->body, &B = *bodies_[b]->body;
      const Real ratio = std::max(A.spacing(), B.spacing()) / std::min(A.spacing(), B.spacing());
      if (!(ratio > BodyContact::kSpacingRatio)) continue;
      std::ostringstream os;
      os << onByDefault << ", with body '" << A.name() << "' at spacing " << A.spacing()
         << " m and '" << B.name() << "' at " << B.spacing() << " m (" << ratio << "x)";
      in.fail("body_contact", os.str(),
              "spacings within a factor 2 of each other (particles of the finer body would pass "
              "through the gaps of the coarser one's surface), or body_contact: false");
    }
  bodyContact_ = std::make_unique<BodyContact>(contact_.damping, bodyFriction_);
  for (auto& b : bodies_) {
    b->contactSide = bodyContact_->add({b->body->name(), &b->body->x(), b->v, &b->mass, &b->trial,
                                        b->contact.radius(), b->contact.stiffness(),
                                        b->prescribed.empty() ? nullptr : &b->prescribed});
    b->body->fields.setOutput(field::kBodyFrictionPower, bodyFriction_ != 0.0);
  }
  // Bodies that overlap at the start would be thrown apart by the first step's contact.
  bodyContact_->compute(1.0);
  const BodyContact::Closest& c = bodyContact_->closest();
  if (!(c.ratio < BodyContact::kStartRatio)) return;
  std::ostringstream os;
  os << onByDefault << ", with bodies that start inside their contact distance ("
     << describeClosestPair() << " = contact_gap " << contact_.gap << " x (spacing "
     << bodies_[static_cast<std::size_t>(c.a)]->body->spacing() << " m + "
     << bodies_[static_cast<std::size_t>(c.b)]->body->spacing() << " m))";
  std::ostringstream expected;
  expected << "bodies at least their contact distance apart at the start: move them "
           << (1.0 - c.ratio) * c.reach << " m further apart";
  if (c.ratio > 0.5)  // layers a little closer than the spacing, not bodies inside each other
    expected << ", or set contact_gap to at most " << contact_.gap * c.ratio;
  expected << ", or body_contact: false to let them pass through each other";
  in.fail("body_contact", os.str(), expected.str());
}

std::string MechanicsModule::describeClosestPair() const {
  const BodyContact::Closest& c = bodyContact_->closest();
  if (c.a < 0) return "no touching pair";
  // The sides were added in the order of bodies_ (startBodyContact).
  const Body &a = *bodies_[static_cast<std::size_t>(c.a)]->body;
  const Body &b = *bodies_[static_cast<std::size_t>(c.b)]->body;
  std::ostringstream os;
  os << "bodies '" << a.name() << "' and '" << b.name() << "': particle " << c.i << " at X = ("
     << a.X()[c.i].transpose() << ") m and particle " << c.j << " at X = ("
     << b.X()[c.j].transpose() << ") m";
  if (initialized_)
    os << ", now at (" << a.x()[c.i].transpose() << ") and (" << b.x()[c.j].transpose() << ") m";
  os << ", centres " << c.ratio * c.reach << " m apart, " << c.ratio
     << " of their contact distance " << c.reach << " m";
  return os.str();
}

std::string MechanicsModule::describeStableStep(const Scene& scene) const {
  // The exact per-particle step of stableStep's formula, for every particle: the error path.
  const BodyState* best = nullptr;
  Index arg = 0;
  Real dtMin = std::numeric_limits<Real>::infinity(), c = 0.0, lambda = 0.0;
  for (const auto& bp : bodies_) {
    const BodyState& b = *bp;
    const Real c0 = startSoundSpeed(b);
    for (Index i = 0; i < static_cast<Index>(b.v->size()); ++i) {
      const Real ci = initialized_ ? b.c[i] : c0, li = smallestStretch((*b.F)[i]);
      const Real dt = stepBoundOf(b.body->h(), ci, (*b.v)[i].norm(), std::sqrt(std::max(li, 0.0)));
      if (!(dt >= dtMin)) best = &b, arg = i, dtMin = dt, c = ci, lambda = li;
    }
  }
  std::ostringstream os;
  const ToolLimit tool = toolStepLimit(scene);
  if (tool.tool && !(cfl_ * dtMin <= tool.dt)) {
    os << "the mechanics step " << tool.dt << " s is set by tool '" << tool.tool->name()
       << "' moving at " << tool.tool->velocity().norm() << " m/s: it may cross at most cfl "
       << cfl_ << " smoothing lengths (h " << tool.body->body->h() << " m of body '"
       << tool.body->body->name() << "') in a step";
    return os.str();
  }
  if (!best) return "";
  os << "the mechanics step " << cfl_ * dtMin << " s is set by body '" << best->body->name()
     << "' particle " << arg << " at X = (" << best->body->X()[arg].transpose()
     << ") m: sound speed " << c << " m/s, speed " << (*best->v)[arg].norm()
     << " m/s, smallest stretch " << lambda << ", h " << best->body->h() << " m";
  return os.str();
}

void MechanicsModule::recordHistory(const Scene& scene, HistoryRow& row) const {
  energy_.record(row);
  row.set("mechanics_time_step", "s", lastDt_);
  // The tools' forces are written with their displacements and work by OutputManager.
  // The force between each two bodies, on the first from the second (LS-DYNA's RCFORC).
  if (bodyContact_)
    for (int a = 0; a < bodyContact_->sides(); ++a)
      for (int b = a + 1; b < bodyContact_->sides(); ++b) {
        const std::string p = "contact_" + bodyContact_->side(a).name + "_" +
                              bodyContact_->side(b).name + "_force_";
        const Vec3 f = bodyContact_->pairForce(a, b);
        row.set(p + "x", "N", f.x());
        row.set(p + "y", "N", f.y());
        row.set(p + "z", "N", f.z());
      }
  // Reaction of each velocity boundary condition (velocity_bc.hpp), from the forces of the step.
  for (const auto& bp : bodies_) {
    const VelocityConstraints& bc = bp->constraints;
    for (std::size_t e = 0; e < bc.entries(); ++e) {
      const std::string& name = bc.entryName(e);
      if (row.find(name + "_reaction_force_x"))
        throw SetupError("two boundary conditions named '" + name +
                         "': give each entry of boundary_conditions a unique name");
      const Vec3 r = bc.reaction(e, bp->total);
      row.set(name + "_reaction_force_x", "N", r.x());
      row.set(name + "_reaction_force_y", "N", r.y());
      row.set(name + "_reaction_force_z", "N", r.z());
    }
  }
}

namespace {
// The energy account as one array, in a fixed order. (A new member must be added here.)
static_assert(sizeof(EnergyAccount) == 12 * sizeof(Real), "EnergyAccount changed: update energyTerms");
std::vector<Real*> energyTerms(EnergyAccount& e) {
  return {&e.kinetic,  &e.initialKinetic, &e.internal, &e.plastic,  &e.hourglass,
          &e.viscous,  &e.contact,        &e.toolWork, &e.bcWork,   &e.maxInput,
          &e.integrationDefect, &e.friction};
}
// The private per-particle arrays of a body's state, by checkpoint name: one list for
// saveState and restoreState (b is a BodyState, const or not). A new array must be added here.
void visitStateArrays(auto& b, auto&& visit) {
  visit("P", b.P);
  visit("B", b.B);
  visit("sound_speed", b.c);
  visit("density", b.rho);
  visit("hourglass_modulus", b.hourglassModulus);
  visit("thermal_jacobian", b.thermalJ);
  visit("energy_density", b.energyDensity);
  visit("pressure_offset", b.pressureOffset);
  visit("force_total", b.forces.total);
  visit("force_hourglass", b.forces.hourglass);
  visit("force_viscous", b.forces.viscous);
  visit("force_contact", b.contactForce);
  visit("force_all", b.total);
  visit("tool_sum", b.toolSum);
}
}  // namespace

void MechanicsModule::saveState(ModuleArrays& state) const {
  StateWriter w(state);
  for (const auto& bp : bodies_) {
    const BodyState& b = *bp;
    const std::string p = b.body->name() + ".";
    visitStateArrays(b, [&](const char* key, const auto& a) { w.put(p + key, a); });
    w.put(p + "force_norm", b.forceNorm);
  }
  EnergyAccount e = energy_;
  std::vector<Real> terms;
  for (Real* t : energyTerms(e)) terms.push_back(*t);
  w.put("energy", terms);
  w.put("tool_sum_previous", toolSumPrev_);
  w.put("steps", steps_);
  w.put("first_input_step", firstInputStep_);
  w.put("last_time_step", lastDt_);
  w.put("initialized", initialized_);
  if (bodyContact_) w.put("body_contact_closest_ratio_min", closestRatioMin_);
}

void MechanicsModule::restoreState(const ModuleArrays& state) {
  const StateReader r(state, "module 'mechanics'");
  for (auto& bp : bodies_) {
    BodyState& b = *bp;
    const std::string p = b.body->name() + ".";
    visitStateArrays(b, [&](const char* key, auto& a) { r.get(p + key, a); });
    b.forceNorm = r.real(p + "force_norm");
  }
  std::vector<Real*> terms = energyTerms(energy_);
  const std::vector<Real>& saved = r.array("energy", terms.size());
  for (std::size_t i = 0; i < terms.size(); ++i) *terms[i] = saved[i];
  r.get("tool_sum_previous", toolSumPrev_);
  steps_ = r.integer("steps");
  firstInputStep_ = r.integer("first_input_step");
  lastDt_ = r.real("last_time_step");
  initialized_ = r.boolean("initialized");
  if (bodyContact_) closestRatioMin_ = r.real("body_contact_closest_ratio_min");
  byproductsFresh_ = false;  // the restored state has none of advance's byproducts
}

void MechanicsModule::printPlan(std::ostream& os) const {
  if (bodyContact_) {
    os << "  contact between bodies:";
    for (int k = 0; k < bodyContact_->sides(); ++k)
      os << (k ? ", " : " ") << bodyContact_->side(k).name;
    os << " (contact_gap " << contact_.gap << " spacings, body_friction " << bodyFriction_
       << "; self-contact not detected)\n";
  }
  for (const std::string& name : outsideContact_)
    os << "  body '" << name << "' is not moved by mechanics: no contact with it\n";
}

void MechanicsModule::writeSummary(nlohmann::json& summary) const {
  nlohmann::json& s = summary["mechanics"];
  s["steps"] = steps_;
  s["last_time_step_s"] = lastDt_;
  s["energy"] = energy_.summary();
  s["energy_balance_error"] = energy_.balanceError();
  // Its section of summary.json `timing` by phase (s). Under `timing`, not here: wall times
  // are no part of the state (a restarted run reproduces this section bit for bit).
  const double stress = phases_.seconds(stressSlot_), forces = phases_.seconds(forceSlot_);
  summary["timing"]["mechanics"] = {
      {"kinematics_and_stress", stress},
      {"internal_and_contact_forces", forces},
      {"kicks_drift_energy", phases_.seconds(advanceSlot_) - stress - forces}};
  // The closest approach of two bodies' particles, as a fraction of their contact distance
  // (1 - the largest penetration; null if no pair ever touched).
  if (bodyContact_)
    s["body_contact"] = {
        {"touching_pairs_last_step", bodyContact_->touching()},
        {"closest_distance_ratio_min", std::isfinite(closestRatioMin_)
                                           ? nlohmann::json(closestRatioMin_)
                                           : nlohmann::json(nullptr)}};
  summary["timing"]["thread_busy"]["kinematics_and_stress"] = stressBusy_.summary();
  summary["timing"]["thread_busy"]["internal_force_pairs"] = forceBusy_.summary();
  for (const auto& bp : bodies_) {
    const BodyState& b = *bp;
    Real epMax = 0.0, Jmin = std::numeric_limits<Real>::infinity();
    for (std::size_t i = 0; i < b.body->size(); ++i) {
      epMax = std::max(epMax, (*b.ep)[i]);
      Jmin = std::min(Jmin, (*b.J)[i]);
    }
    s["bodies"][b.body->name()] = {{"max_plastic_strain", epMax}, {"min_jacobian", Jmin}};
    for (std::size_t e = 0; e < b.constraints.entries(); ++e) {
      const Vec3 r = b.constraints.reaction(e, b.total);
      s["reaction_forces_N"][b.constraints.entryName(e)] = {r.x(), r.y(), r.z()};
    }
  }
}

}  // namespace tlsph
