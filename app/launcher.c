/* The `tlsph` command: sets glibc's huge-page malloc tunable and runs the program proper,
 * `tlsph-main` beside it, with the same arguments (framework/huge_pages.hpp says why the
 * tunable, which glibc reads only when a process starts). tlsph-main would otherwise set it
 * and re-execute itself, after the dynamic loader had already mapped and relocated its ~60
 * shared libraries (VTK, HDF5, SUNDIALS, ...) once for nothing: `tlsph --version` took 54-70
 * ms that way and takes 29-33 ms now, a Taylor run 0.05 s less (bench/README.md, sixteenth
 * pass). This file needs only the C library, so that its own start costs about a
 * millisecond. TLSPH_HUGE_PAGES=0 and a GLIBC_TUNABLES that names the tunable are respected
 * as tlsph-main respects them (framework/huge_pages_tunable.h, shared). */
#include <errno.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "framework/huge_pages_tunable.h"

static const char kMain[] = "tlsph-main";

/* path = the directory of this executable + "/tlsph-main": from /proc/self/exe, or, without
 * /proc, from argv[0] when it holds a directory. 0 on success. */
static int mainPath(const char* argv0, char* path, size_t size) {
  const ssize_t n = readlink("/proc/self/exe", path, size - 1);
  if (n > 0 && (size_t)n < size - 1) {
    path[n] = '\0';
  } else {
    if (!argv0 || !strchr(argv0, '/') || strlen(argv0) >= size) return -1;
    strcpy(path, argv0);
  }
  char* slash = strrchr(path, '/');
  if (!slash || (size_t)(slash + 1 - path) + sizeof kMain > size) return -1;
  memcpy(slash + 1, kMain, sizeof kMain);
  return 0;
}

int main(int argc, char** argv) {
  (void)argc;
  char path[PATH_MAX];
  if (mainPath(argv[0], path, sizeof path) != 0) {
    fprintf(stderr,
            "tlsph: cannot find the directory of this program (/proc/self/exe unreadable: %s) "
            "to run tlsph-main from it; run tlsph-main directly, or start tlsph by a path "
            "that names its directory (e.g. ./build/tlsph)\n",
            strerror(errno));
    return 127;
  }
  const char* current = getenv("GLIBC_TUNABLES");
  if (tlsphShouldRequestHugePages(current, getenv("TLSPH_HUGE_PAGES"))) {
    char* value = tlsphTunablesWithHugePages(current);
    if (value) setenv("GLIBC_TUNABLES", value, 1);
    free(value);
  }
  execv(path, argv);
  fprintf(stderr,
          "tlsph: cannot run '%s': %s. tlsph-main must be in the same directory as this tlsph "
          "launcher: build the tlsph target (it builds both), or copy tlsph-main (and "
          "libtlsph.so) beside it; tlsph-main can also be run directly.\n",
          path, strerror(errno));
  return 127;
}
