#include "physics/mechanics/velocity_bc.hpp"

#include <algorithm>
#include <sstream>

#include "framework/registry.hpp"

namespace tlsph {

namespace {
[[maybe_unused]] const bool registeredHelp = [] {
  HelpIndex::instance().add({"mechanics-section", "velocity-bc", &VelocityConstraints::schema});
  return true;
}();
}  // namespace

Schema VelocityConstraints::schema() {
  Schema s("velocity-bc",
           "Prescribed velocity of a particle set: some components (vx, vy, vz), the whole "
           "vector (velocity), or fixed (all zero).");
  s.string("name",
           "name of the entry in history.csv (<name>_reaction_force_x/y/z); default "
           "<body>_<set>")
      .optional()
      .name();
  s.string("body", "name of the body");
  s.string("set", "particle set of the body (see the body's sets; 'all' is every particle)")
      .defaultValue("all");
  s.real("vx", "m/s", "prescribed x velocity").optional();
  s.real("vy", "m/s", "prescribed y velocity").optional();
  s.real("vz", "m/s", "prescribed z velocity").optional();
  s.vec3("velocity", "m/s", "prescribed velocity vector (all three components)").optional();
  s.boolean("fixed", "hold the set at rest (all components zero)").defaultValue("false");
  return s;
}

void VelocityConstraints::add(const Body& body, const Input& e) {
  std::uint8_t mask = 0;
  Vec3 value = Vec3::Zero();
  const char* keys[3] = {"vx", "vy", "vz"};
  int forms = 0;
  for (int c = 0; c < 3; ++c)
    if (e.has(keys[c])) {
      mask |= 1u << c;
      value[c] = e.real(keys[c]);
    }
  if (mask) ++forms;
  if (e.has("velocity")) {
    ++forms;
    mask = 7;
    value = e.vec3("velocity");
  }
  if (e.boolean("fixed")) {
    ++forms;
    mask = 7;
    value.setZero();
  }
  if (forms != 1)
    e.fail("", forms == 0 ? "no prescribed component" : "more than one of vx/vy/vz, velocity, fixed",
           "exactly one of: some of vx, vy, vz; velocity: [x, y, z]; fixed: true");
  const std::string name = e.has("name") ? e.string("name") : body.name() + "_" + e.string("set");
  const char* nameKey = e.has("name") ? "name" : "set";  // where the entry's name comes from
  if (std::find(names_.begin(), names_.end(), name) != names_.end())
    e.fail(nameKey, "'" + name + "' again",
           "a unique name per boundary condition of a body (give the entry a name)");
  const int id = static_cast<int>(names_.size());
  if (owner_.size() != mask_.size()) owner_.assign(mask_.size(), {-1, -1, -1});
  for (Index i : body.set(e.string("set"), e, "set")) {
    if (!mask_[i]) constrained_.push_back(i);
    mask_[i] |= mask;
    for (int c = 0; c < 3; ++c)
      if (mask & (1u << c)) {
        // Overlapping sets may prescribe the same component only with the same value: two
        // values would leave one entry silently ignored (and its reaction force zero).
        const int before = owner_[i][c];
        if (before >= 0 && value_[i][c] != value[c]) {
          std::ostringstream os;
          os << "'" << name << "' prescribing v" << "xyz"[c] << " = " << value[c]
             << " m/s at particle " << i << " of body '" << body.name() << "', where '"
             << names_[before] << "' prescribes " << value_[i][c] << " m/s";
          e.fail(nameKey, os.str(), "boundary conditions that agree where their sets overlap");
        }
        value_[i][c] = value[c];
        // The later entry takes the component's reaction force (the values agree).
        owner_[i][c] = id;
      }
  }
  names_.push_back(name);
  std::sort(constrained_.begin(), constrained_.end());
  count_ = constrained_.size();
}

void VelocityConstraints::apply(std::vector<Vec3>& v) const {
  for (Index i : constrained_) impose(i, v[i]);
}

Vec3 VelocityConstraints::reaction(std::size_t e, const std::vector<Vec3>& force) const {
  const int id = static_cast<int>(e);
  Vec3 r = Vec3::Zero();
  for (Index i : constrained_)
    for (int c = 0; c < 3; ++c)
      if (owner_[i][c] == id) r[c] -= force[i][c];
  return r;
}

}  // namespace tlsph
