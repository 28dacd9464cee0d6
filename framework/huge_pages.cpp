#include "framework/huge_pages.hpp"

#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <string>

namespace tlsph {

void reexecWithHugePageMalloc(char** argv) {
  constexpr const char* kTunable = "glibc.malloc.hugetlb";
  const char* current = std::getenv("GLIBC_TUNABLES");
  if (current && std::strstr(current, kTunable)) return;
  const char* choice = std::getenv("TLSPH_HUGE_PAGES");
  if (choice && std::strcmp(choice, "0") == 0) return;
  std::string value = std::string(kTunable) + "=1";
  if (current && *current) value = std::string(current) + ":" + value;
  if (setenv("GLIBC_TUNABLES", value.c_str(), 1) != 0) return;
  execv("/proc/self/exe", argv);
  // The exec failed (no /proc, say): carry on as we are. GLIBC_TUNABLES now names the tunable
  // although this process does not use it; child processes would, which is harmless.
}

}  // namespace tlsph
