#pragma once
// Transparent huge pages for the particle and pair arrays.
//
// Why: the pair loops read x_j, v_j, B_j of neighbours at indices spread over the whole body.
// With 4 KB pages a body of 10^6 particles misses the TLB on most of those reads: the
// deformation-gradient pass took 6.6 ns per pair at 0.86M particles against 2.2 at 8.6k
// (bench_pair_loops). On 2 MB pages it takes 2.8 ns, and the whole run's cost per
// particle-step at 0.86M fell from 0.57 to 0.48 us (bench/README.md).
//
// Debian's kernels give huge pages only to memory that asks for them (THP mode "madvise"),
// and glibc's malloc asks when its tunable glibc.malloc.hugetlb is 1. Tunables are read when
// a process starts: the `tlsph` launcher (app/launcher.c) sets it before it executes
// tlsph-main; tlsph-main started directly (and bench_pair_loops) sets it and re-executes
// itself once, before anything else happens.
namespace tlsph {

// Re-executes this program (/proc/self/exe, same arguments) with glibc.malloc.hugetlb=1 added
// to GLIBC_TUNABLES, unless the variable already names that tunable (the user's choice, or
// this is the re-executed process) or TLSPH_HUGE_PAGES=0. Returns only if nothing was done or
// the exec failed; the program then runs on ordinary pages, correctly, just slower.
void reexecWithHugePageMalloc(char** argv);

}  // namespace tlsph
