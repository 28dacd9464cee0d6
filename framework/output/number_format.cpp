#include "framework/output/number_format.hpp"

#include <cstdio>

namespace tlsph {

std::string exactNumber(Real x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

}  // namespace tlsph
