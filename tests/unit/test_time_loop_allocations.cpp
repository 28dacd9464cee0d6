// Requirement (the hot-loop rule): the time loop allocates no heap memory. Measured by counting
// every malloc-family call of the process (this executable interposes malloc, calloc, realloc
// and the aligned forms, forwarding them to glibc) while the loop steps a case after a few
// warm-up steps. The outputs (frames, history rows, checkpoints) are not stepped: they format
// text and call VTK and HDF5, and run every N steps by the user's choice. Under
// AddressSanitizer, whose runtime owns malloc, the test is skipped.
#include <gtest/gtest.h>

#include <link.h>

#include <atomic>
#include <cstdint>
#include <cstring>
#include <cstddef>
#include <string>
#include <vector>

#include "framework/input.hpp"
#include "framework/simulation.hpp"
#include "coupling/coupling_manager.hpp"

#if defined(__SANITIZE_ADDRESS__)
#define TLSPH_COUNT_ALLOCATIONS 0
#else
#define TLSPH_COUNT_ALLOCATIONS 1
#endif

namespace {
std::atomic<bool> counting{false};
std::atomic<long> allocations{0};
// libgomp's code, whose own allocations are not counted: a parallel region of one thread (the
// tests run with OMP_NUM_THREADS=1) allocates and frees its team on every entry, by libgomp's
// design; with two or more threads it keeps the team, and this test then counts zero without
// the exclusion (checked with OMP_NUM_THREADS=2).
std::uintptr_t gompBegin = 0, gompEnd = 0;
inline void count(const void* caller) {
  if (!counting.load(std::memory_order_relaxed)) return;
  const auto at = reinterpret_cast<std::uintptr_t>(caller);
  if (at >= gompBegin && at < gompEnd) return;
  allocations.fetch_add(1, std::memory_order_relaxed);
}
void findLibgomp() {
  dl_iterate_phdr(
      [](dl_phdr_info* info, std::size_t, void*) {
        if (!info->dlpi_name || !std::strstr(info->dlpi_name, "libgomp")) return 0;
        for (int k = 0; k < info->dlpi_phnum; ++k) {
          const ElfW(Phdr)& ph = info->dlpi_phdr[k];
          if (ph.p_type != PT_LOAD || !(ph.p_flags & PF_X)) continue;
          gompBegin = info->dlpi_addr + ph.p_vaddr;
          gompEnd = gompBegin + ph.p_memsz;
        }
        return 1;
      },
      nullptr);
}
}  // namespace

#if TLSPH_COUNT_ALLOCATIONS
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);

void* malloc(std::size_t n) {
  count(__builtin_return_address(0));
  return __libc_malloc(n);
}
void* calloc(std::size_t k, std::size_t n) {
  count(__builtin_return_address(0));
  return __libc_calloc(k, n);
}
void* realloc(void* p, std::size_t n) {
  count(__builtin_return_address(0));
  return __libc_realloc(p, n);
}
void* memalign(std::size_t a, std::size_t n) {
  count(__builtin_return_address(0));
  return __libc_memalign(a, n);
}
void* aligned_alloc(std::size_t a, std::size_t n) {
  count(__builtin_return_address(0));
  return __libc_memalign(a, n);
}
int posix_memalign(void** p, std::size_t a, std::size_t n) {
  count(__builtin_return_address(0));
  *p = __libc_memalign(a, n);
  return *p ? 0 : 12;  // ENOMEM
}
}
#endif

namespace tlsph {
namespace {

// Steps the scene of `file` as Simulation::run's loop does, without its outputs: `warm` steps
// (the modules initialise and size their work arrays on the first), then counts the
// allocations of the next `counted`.
long allocationsOfSteps(const std::string& file, const std::vector<std::string>& overrides,
                        int warm, int counted) {
  Simulation sim(Input::loadFile(file, overrides));
  Scene& scene = sim.scene();
  CouplingManager& coupling = sim.coupling();
  auto step = [&] {
    const Real dt = coupling.proposeStep(scene);
    coupling.advance(scene, dt, false);
    scene.time += dt;
    ++scene.step;
    coupling.checkState(scene);
  };
  for (int k = 0; k < warm; ++k) step();
  allocations = 0;
  counting = true;
  for (int k = 0; k < counted; ++k) step();
  counting = false;
  return allocations.load();
}

void expectNoAllocationInTheLoop(const std::string& file, const std::vector<std::string>& overrides,
                                 int warm, int counted) {
#if !TLSPH_COUNT_ALLOCATIONS
  GTEST_SKIP() << "AddressSanitizer owns malloc";
#endif
  findLibgomp();
  ASSERT_LT(gompBegin, gompEnd) << "libgomp's code not found";
  {  // the counter sees allocations made through the library
    counting = true;
    allocations = 0;
    std::vector<Real> probe(100);
    counting = false;
    ASSERT_GT(allocations.load(), 0);
  }
  EXPECT_EQ(allocationsOfSteps(file, overrides, warm, counted), 0) << file;
}

const std::string kCases = std::string(TLSPH_SOURCE_DIR) + "/cases/";

// The Taylor impact, coarse (736 particles): mechanics, contact with the wall, adiabatic plastic
// heating; 200 steps after 50.
TEST(TimeLoopAllocations, TaylorImpactStepsAllocateNothing) {
  expectNoAllocationInTheLoop(kCases + "taylor_impact/taylor_impact.yaml",
                              {"bodies[0].spacing=1.1e-3"}, 50, 200);
}

// The coupled hot forging at its default resolution: mechanics with velocity boundary
// conditions and mass scaling, and every 50 steps a thermal window (ARKODE DIRK, Jacobi
// preconditioner: the default) with the exchanges; 110 steps (2 windows) after 60.
TEST(TimeLoopAllocations, CoupledForgingWindowsAllocateNothing) {
  expectNoAllocationInTheLoop(kCases + "hot_forging/coupled.yaml", {}, 60, 110);
}

// The stiff slab (thermal only, one window per step) over windows of 10 explicit limits, with
// each integrator (DIRK and IMEX with the Jacobi preconditioner, their default); 5 windows
// after 2. The factorised preconditioners (pairwise-cholesky, pairwise-incomplete-cholesky) are
// not in this list: Eigen's factorize() builds its permuted copy and work arrays on every
// refactorisation (a few allocations per window, none per step).
TEST(TimeLoopAllocations, ThermalWindowsAllocateNothing) {
  for (const char* type : {"arkode-erk", "arkode-dirk", "arkode-imex", "forward-euler"})
    expectNoAllocationInTheLoop(
        kCases + "stability/copper_slab.yaml",
        {std::string("modules.thermal.integrator.type=") + type, "coupling.window=7.27e-4"}, 2, 5);
}

}  // namespace
}  // namespace tlsph
