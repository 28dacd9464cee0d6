#pragma once
// Text form of doubles in text outputs (history.csv, series.pvd): 17 significant digits, so that
// reading the text back gives the same double bit for bit.
#include <string>

#include "framework/types.hpp"

namespace tlsph {

std::string exactNumber(Real x);

}  // namespace tlsph
