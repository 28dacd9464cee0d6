/* The one decision about glibc's huge-page malloc tunable, shared by the `tlsph` launcher
 * (app/launcher.c, C) and tlsph-main's fallback re-execution (framework/huge_pages.cpp), so
 * that the two cannot drift apart: a drift would cost a silent second start of the program.
 * framework/huge_pages.hpp says why the tunable. */
#ifndef TLSPH_HUGE_PAGES_TUNABLE_H
#define TLSPH_HUGE_PAGES_TUNABLE_H

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define TLSPH_HUGE_PAGE_TUNABLE "glibc.malloc.hugetlb"

/* Whether to add the tunable: not when TLSPH_HUGE_PAGES (choice) is "0", nor when
 * GLIBC_TUNABLES (current) already names it (the user's choice, or the re-executed process). */
static inline int tlsphShouldRequestHugePages(const char* current, const char* choice) {
  if (choice && strcmp(choice, "0") == 0) return 0;
  return !(current && strstr(current, TLSPH_HUGE_PAGE_TUNABLE));
}

/* GLIBC_TUNABLES with the tunable set to 1 appended to the current value (":" between), in
 * malloc'ed memory the caller frees; NULL when out of memory. */
static inline char* tlsphTunablesWithHugePages(const char* current) {
  const size_t size = (current ? strlen(current) : 0) + sizeof(TLSPH_HUGE_PAGE_TUNABLE) + 3;
  char* value = (char*)malloc(size);
  if (!value) return NULL;
  if (current && *current)
    snprintf(value, size, "%s:%s=1", current, TLSPH_HUGE_PAGE_TUNABLE);
  else
    snprintf(value, size, "%s=1", TLSPH_HUGE_PAGE_TUNABLE);
  return value;
}

#endif
