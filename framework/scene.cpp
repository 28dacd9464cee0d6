#include "framework/scene.hpp"

namespace tlsph {

std::size_t Scene::particleCount() const {
  std::size_t n = 0;
  for (const auto& b : bodies) n += b->size();
  return n;
}

Body& Scene::body(const std::string& name, const Input& where, const std::string& key) {
  for (auto& b : bodies)
    if (b->name() == name) return *b;
  std::string known;
  for (const auto& b : bodies) known += (known.empty() ? "" : ", ") + b->name();
  where.fail(key, "'" + name + "'", "the name of a body: one of " + known);
}

}  // namespace tlsph
