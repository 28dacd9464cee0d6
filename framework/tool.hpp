#pragma once
// Rigid tools (dies, walls, punches): a shape moving with a prescribed velocity, at its own
// temperature. Contact with bodies is computed by the mechanics module (forces) and the thermal
// module (contact conductance); the tool only answers geometric questions and accumulates the
// reaction force that is written to history.csv.
#include <cstddef>
#include <string>

#include "framework/input.hpp"
#include "framework/registry.hpp"

namespace tlsph {

class Tool {
 public:
  static constexpr const char* category = "tool";
  explicit Tool(const Input& in);
  virtual ~Tool() = default;

  const std::string& name() const { return name_; }
  // Signed distance from p to the tool surface: negative inside the tool. `normal` receives the
  // outward unit normal of the tool surface at the closest point.
  virtual Real signedDistance(const Vec3& p, Vec3& normal) const = 0;
  // signedDistance of the n points p[0..n) into d, without the normals: the contact's
  // screening of a block of particles, one call per block instead of one per particle (most
  // particles are nowhere near a tool). It may differ from signedDistance by a few ulps of
  // the coordinates involved (|p| and the tool's own); ToolContact allows 1e-6 spacings. The
  // default calls signedDistance; a shape overrides it where a loop of its own vectorises.
  virtual void signedDistances(const Vec3* p, std::size_t n, Real* d) const;

  const Vec3& velocity() const { return velocity_; }    // m/s
  const Vec3& displacement() const { return displacement_; }  // m, since t = 0
  Real temperature() const { return temperature_; }     // K
  Real friction() const { return friction_; }           // Coulomb coefficient; < 0 = sticking
  void move(Real dt) { displacement_ += velocity_ * dt; }
  void setDisplacement(const Vec3& d) { displacement_ = d; }  // restart from a checkpoint

  // Reaction force on the tool, summed over the contact forces of the current step (N).
  Vec3 force = Vec3::Zero();
  // Work done by the tool on the bodies since t = 0 (J).
  Real work = 0.0;

  // The keys every tool has (name, velocity, temperature, friction); shapes add their own.
  static Schema baseSchema(const std::string& name, const std::string& doc);

 private:
  std::string name_;
  Vec3 velocity_;
  Vec3 displacement_ = Vec3::Zero();
  Real temperature_;
  Real friction_;
};

using ToolRegistry = Registry<Tool>;

}  // namespace tlsph
