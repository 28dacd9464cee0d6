#include "framework/registry.hpp"

namespace tlsph {

HelpIndex& HelpIndex::instance() {
  static HelpIndex index;
  return index;
}

const HelpEntry* HelpIndex::find(const std::string& name) const {
  for (const auto& e : entries_)
    if (e.name == name) return &e;
  return nullptr;
}

bool HelpIndex::resolves(const std::string& name) const {
  for (const auto& e : entries_)
    if (e.name == name || e.category == name || e.schema().name() == name) return true;
  return false;
}

}  // namespace tlsph
