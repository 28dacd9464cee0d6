#include "framework/huge_pages.hpp"

#include <unistd.h>

#include <cstdlib>

#include "framework/huge_pages_tunable.h"

namespace tlsph {

void reexecWithHugePageMalloc(char** argv) {
  const char* current = std::getenv("GLIBC_TUNABLES");
  if (!tlsphShouldRequestHugePages(current, std::getenv("TLSPH_HUGE_PAGES"))) return;
  char* value = tlsphTunablesWithHugePages(current);
  if (!value) return;
  const bool set = setenv("GLIBC_TUNABLES", value, 1) == 0;
  std::free(value);
  if (set) execv("/proc/self/exe", argv);
  // The exec failed (no /proc, say): carry on as we are. GLIBC_TUNABLES now names the tunable
  // although this process does not use it; child processes would, which is harmless.
}

}  // namespace tlsph
