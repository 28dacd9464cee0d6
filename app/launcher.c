/* The `tlsph` command: sets glibc's huge-page malloc tunable and runs the program proper,
 * `tlsph-main` beside it, with the same arguments (framework/huge_pages.hpp says why the
 * tunable, which glibc reads only when a process starts). tlsph-main would otherwise set it
 * and re-execute itself, after the dynamic loader had already mapped and relocated its ~60
 * shared libraries (VTK, HDF5, SUNDIALS, ...) once for nothing: 60-70 ms of every run
 * (bench/README.md, sixteenth pass). This file needs only the C library, so that its own
 * start costs about a millisecond. TLSPH_HUGE_PAGES=0 leaves the tunable alone, as
 * tlsph-main does. */
#include <errno.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static const char kTunable[] = "glibc.malloc.hugetlb";

static void requestHugePages(void) {
  const char* choice = getenv("TLSPH_HUGE_PAGES");
  if (choice && strcmp(choice, "0") == 0) return;
  const char* current = getenv("GLIBC_TUNABLES");
  if (current && strstr(current, kTunable)) return; /* the user's choice */
  char value[4096];
  const int len = current && *current
                      ? snprintf(value, sizeof value, "%s:%s=1", current, kTunable)
                      : snprintf(value, sizeof value, "%s=1", kTunable);
  if (len > 0 && (size_t)len < sizeof value) setenv("GLIBC_TUNABLES", value, 1);
}

int main(int argc, char** argv) {
  (void)argc;
  char path[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", path, sizeof path - 1);
  if (n <= 0) {
    fprintf(stderr, "tlsph: cannot read /proc/self/exe (%s) to find tlsph-main\n",
            strerror(errno));
    return 127;
  }
  path[n] = '\0';
  char* slash = strrchr(path, '/');
  const char* name = "tlsph-main";
  if (!slash || (size_t)(slash + 1 - path) + strlen(name) >= sizeof path) {
    fprintf(stderr, "tlsph: unexpected executable path '%s'\n", path);
    return 127;
  }
  strcpy(slash + 1, name);
  requestHugePages();
  execv(path, argv);
  fprintf(stderr, "tlsph: cannot run '%s': %s (build the tlsph target, which builds both)\n",
          path, strerror(errno));
  return 127;
}
