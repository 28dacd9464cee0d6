#include "framework/tool.hpp"

namespace tlsph {

Schema Tool::baseSchema(const std::string& name, const std::string& doc) {
  Schema s(name, doc);
  s.string("name", "name of the tool, used in history.csv columns").name();
  s.vec3("velocity", "m/s", "prescribed constant velocity of the tool").defaultValue("[0, 0, 0]");
  s.real("temperature", "K", "tool temperature, for contact conductance").defaultValue(293.15)
      .positive();
  s.real("friction", "1",
         "Coulomb friction coefficient at the contact; -1 means sticking (no sliding)")
      .defaultValue(0.0).atLeast(-1.0);
  return s;
}

Tool::Tool(const Input& in)
    : name_(in.string("name")),
      velocity_(in.vec3("velocity")),
      temperature_(in.real("temperature")),
      friction_(in.real("friction")) {
  if (friction_ < 0.0 && friction_ != -1.0)
    in.fail("friction", std::to_string(friction_), "a coefficient >= 0, or -1 for sticking");
}

void Tool::signedDistances(const Vec3* p, std::size_t n, Real* d) const {
  Vec3 normal;
  for (std::size_t k = 0; k < n; ++k) d[k] = signedDistance(p[k], normal);
}

}  // namespace tlsph
