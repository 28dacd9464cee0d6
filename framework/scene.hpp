#pragma once
// Everything a run acts on: bodies and rigid tools, built from the case file before any module.
#include <memory>
#include <string>
#include <vector>

#include "framework/body.hpp"
#include "framework/tool.hpp"

namespace tlsph {

struct Scene {
  std::vector<std::unique_ptr<Body>> bodies;
  std::vector<std::unique_ptr<Tool>> tools;
  Real time = 0.0;   // s
  long step = 0;

  std::size_t particleCount() const;
  // The body called `name`, or an InputError at `where`/`key`.
  Body& body(const std::string& name, const Input& where, const std::string& key);
};

}  // namespace tlsph
