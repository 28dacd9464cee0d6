#pragma once
// The framework's own sections of a case file: the top level, materials, bodies, particle sets,
// time control. Sections that belong to a module (modules.mechanics, modules.thermal, ...),
// an exchange, a tool or a geometry are declared by that object.
#include "framework/input.hpp"

namespace tlsph {

Schema caseSchema();
Schema bodySchema();
Schema particleSetSchema();
Schema timeSchema();
Schema modulesSchema();  // one optional section per registered module

}  // namespace tlsph
