#pragma once
// Shared set-up of the mechanics tests: bodies built programmatically (shape, spacing, material
// as YAML text), a scene around them, the mechanics module from a YAML section, and a time loop.
#include <gtest/gtest.h>

#include <functional>
#include <memory>
#include <string>

#include "framework/body.hpp"
#include "framework/geometry.hpp"
#include "framework/scene.hpp"
#include "framework/tool.hpp"
#include "physics/mechanics/mechanics_module.hpp"
#include "unit/test_jitter.hpp"

namespace tlsph::testing {

inline Input yaml(const std::string& text, const std::string& name = "<test>") {
  return Input::loadString(text, name);
}

// A steel-like linear elastic material (E 200 GPa, nu 0.3, rho 7850 kg/m^3).
inline std::string elasticSteel(double nu = 0.3) {
  return "name: steel\ndensity: 7850\nelastic: {youngs_modulus: 200.0e9, poisson_ratio: " +
         std::to_string(nu) + "}\n";
}

// Armco iron of reference/materials.md with the Johnson-Cook law.
inline std::string armcoIron() {
  return "name: armco\ndensity: 7870\n"
         "elastic: {youngs_modulus: 207.0e9, poisson_ratio: 0.29}\n"
         "flow_stress: {type: johnson-cook, A: 175.0e6, B: 380.0e6, n: 0.32, C: 0.06,\n"
         "  reference_strain_rate: 1.0, m: 0.55, reference_temperature: 293.0,\n"
         "  melt_temperature: 1811.0}\n";
}

// jitter > 0 moves every lattice point by up to jitter x spacing in each direction
// (test_jitter.hpp): an irregular cloud, with the plain form of the stored gradients;
// volumeSpread > 0 (with jitter > 0) also makes its volumes unequal (by up to that fraction).
inline std::unique_ptr<Body> makeBody(const std::string& name, const std::string& geometry,
                                      Real spacing, const std::string& material,
                                      Real smoothingRatio = 1.2, Real T0 = 293.0,
                                      Real jitter = 0.0, Real volumeSpread = 0.0) {
  auto shape = GeometryRegistry::instance().create(yaml(geometry, name + ".geometry"));
  ParticleCloud cloud = shape->fill(spacing);
  if (jitter > 0.0) testing::jitter(cloud, jitter * spacing, 11, volumeSpread);
  Input mat = yaml(material, name + ".material").validated(Body::materialSchema());
  auto body = std::make_unique<Body>(name, std::move(cloud), spacing, smoothingRatio,
                                     KernelType::WendlandC2, mat, T0);
  body->buildReference();
  return body;
}

inline std::unique_ptr<MechanicsModule> makeMechanics(Scene& scene, const std::string& section) {
  Input in = yaml(section, "mechanics.yaml").validated(MechanicsModule::schema());
  return std::make_unique<MechanicsModule>(in, scene);
}

// Runs the module from scene.time to tEnd at its stable step; calls `each` after every step.
inline void run(MechanicsModule& m, Scene& scene, Real tEnd,
                const std::function<void()>& each = {}) {
  while (scene.time < tEnd * (1 - 1e-12)) {
    const Real dt = std::min(m.stableStep(scene), tEnd - scene.time);
    m.advance(scene, scene.time, dt);
    scene.time += dt;
    ++scene.step;
    m.checkState(scene);
    if (each) each();
  }
}

inline Vec3& velocity(Body& b, Index i) { return b.fields.require<Vec3>("velocity", "test")[i]; }

// Linear and angular momentum (about the origin) of a body or of all bodies of a scene, with
// their scales sum m |v| and sum m |x| |v| for relative tolerances.
struct Momenta {
  Vec3 linear = Vec3::Zero(), angular = Vec3::Zero();
  Real linearScale = 0.0, angularScale = 0.0;
};
inline void addMomenta(const Body& b, Momenta& m) {
  const auto& v = b.fields.require<Vec3>("velocity", "test");
  for (std::size_t i = 0; i < b.size(); ++i) {
    m.linear += b.m()[i] * v[i];
    m.angular += b.m()[i] * b.x()[i].cross(v[i]);
    m.linearScale += b.m()[i] * v[i].norm();
    m.angularScale += b.m()[i] * b.x()[i].norm() * v[i].norm();
  }
}
inline Momenta momenta(const Body& b) {
  Momenta m;
  addMomenta(b, m);
  return m;
}
inline Momenta momenta(const Scene& scene) {
  Momenta m;
  for (const auto& b : scene.bodies) addMomenta(*b, m);
  return m;
}

}  // namespace tlsph::testing
