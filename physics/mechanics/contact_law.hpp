#pragma once
// The penalty contact law shared by the tool contact (tool_contact.hpp) and the contact between
// bodies (body_contact.hpp), for a penetration pen > 0 along the unit normal n (pointing away
// from the other side) with the velocity vrel relative to the other side:
//   f = f_n n - f_t vt / |vt|,   f_n = k pen (+ 2 zeta sqrt(k m) |vn| while approaching),
//   f_t = min(mu f_n, ms |vt| / dt)  (mu < 0: sticking, f_t = ms |vt| / dt always),
// where vn = vrel . n, m is the mass the force acts on (a particle's against a rigid tool, the
// reduced mass of two particles), and vt the tangential part of the trial velocity vtrial: the
// relative velocity the step would end with under the internal forces alone (each particle's
// v + dt f / m with its prescribed velocity components imposed). ms is the stick mass: m at a
// tool; between bodies a particle with n pairs to the other body lends each pair m / n, so
// that together the pairs at most stop it (with its whole mass in each, n pairs stopped the
// sliding n times over: it reversed, and grew, for n >= 3), and a particle whose velocity is
// prescribed in full lends none (body_contact.hpp). Not shared: a particle at two tools, at a
// tool and a body, or at two other bodies; the two stop it twice over, which reverses the
// sliding without growth (three at once would grow; die corners touch two). So ms |vt| / dt
// is the friction force that makes the contact stick: stick while that is within mu f_n, else
// slide with mu f_n. (A trial from vrel alone, without the internal forces, capped the friction
// at the particles' momentum m |vrel| / dt: a die sliding at 0.05 m/s under a block held at its
// top gave a friction coefficient of 0.02 for 0.3.) `friction`
// receives the friction part of f, -f_t vt / |vt| (N; zero without sliding or friction).
// Its power is not f_t |vt|: the callers take it with the velocities at the force's time,
// -friction . vrel(t) (ToolFriction::power, BodyContact::computeFrictionPower), the rate of
// the work the kick-drift-kick update does with it (energy_accounting.hpp).
// Written once so that both contacts stay the same law; the operations are in a fixed order
// so that swapping the two sides of a pair (vrel and vtrial each the difference of the two
// particles' own values) negates f exactly (body_contact.hpp relies on it).
#include <algorithm>
#include <cmath>

#include "framework/types.hpp"

namespace tlsph {

inline Vec3 penaltyContactForce(Real k, Real damping, Real m, Real ms, Real pen,
                                const Vec3& normal, const Vec3& vrel, const Vec3& vtrial, Real mu,
                                Real dt, Vec3& friction) {
  const Real vn = vrel.dot(normal);
  Real fn = k * pen;
  if (damping > 0.0 && vn < 0.0) fn -= 2.0 * damping * std::sqrt(k * m) * vn;
  Vec3 f = fn * normal;
  friction.setZero();
  const Vec3 vt = vtrial - vtrial.dot(normal) * normal;
  const Real vtNorm = vt.norm();
  if (vtNorm > 0.0 && mu != 0.0) {
    const Real stop = ms * vtNorm / dt;
    const Real ft = mu < 0.0 ? stop : std::min(mu * fn, stop);
    friction = -(ft / vtNorm) * vt;
    f += friction;  // the same bits as f -= (ft / vtNorm) vt
  }
  return f;
}

}  // namespace tlsph
