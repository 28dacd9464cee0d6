#pragma once
// Orders exchanges so that an exchange that writes a field runs before every exchange that
// reads it (a topological sort of the declared reads/writes). The order of the case file is kept
// where the fields do not impose one. A cycle is a SetupError naming the exchanges in it.
#include <memory>
#include <vector>

#include "coupling/exchange.hpp"

namespace tlsph {

void orderByDataFlow(std::vector<std::unique_ptr<Exchange>>& exchanges);

}  // namespace tlsph
