// Requirement (the hot-loop rule): the time loop allocates no heap memory. Measured by counting
// every malloc-family call of the process (this executable interposes malloc, calloc, realloc
// and the aligned forms, forwarding them to glibc) while the loop steps a case after a few
// warm-up steps, on two threads. The outputs (frames, history rows, checkpoints) are not
// stepped: they format text and call VTK and HDF5, and run every N steps by the user's
// choice. Under AddressSanitizer, whose runtime owns malloc, the test is skipped.
#include <gtest/gtest.h>

#include <omp.h>

#include <atomic>
#include <cerrno>
#include <cstdlib>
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
inline void count() {
  if (counting.load(std::memory_order_relaxed)) allocations.fetch_add(1, std::memory_order_relaxed);
}
}  // namespace

#if TLSPH_COUNT_ALLOCATIONS
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);

void* malloc(std::size_t n) {
  count();
  return __libc_malloc(n);
}
void* calloc(std::size_t k, std::size_t n) {
  count();
  return __libc_calloc(k, n);
}
void* realloc(void* p, std::size_t n) {
  count();
  return __libc_realloc(p, n);
}
void* memalign(std::size_t a, std::size_t n) {
  count();
  return __libc_memalign(a, n);
}
void* aligned_alloc(std::size_t a, std::size_t n) {
  count();
  return __libc_memalign(a, n);
}
int posix_memalign(void** p, std::size_t a, std::size_t n) {
  count();
  if (a % sizeof(void*) != 0 || (a & (a - 1)) != 0) return EINVAL;  // as glibc's
  void* q = __libc_memalign(a, n);
  if (!q) return ENOMEM;
  *p = q;
  return 0;
}
}
#endif

namespace tlsph {
namespace {

// Steps the scene of `file` with Simulation::step, the loop body of run() without its outputs:
// `warm` steps (the modules initialise and size their work arrays on the first), then counts
// the allocations of the next `counted`.
long allocationsOfSteps(const std::string& file, const std::vector<std::string>& overrides,
                        int warm, int counted) {
  Simulation sim(Input::loadFile(file, overrides));
  auto step = [&] { sim.step(sim.coupling().proposeStep(sim.scene()), false); };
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
  {  // the counter sees the process's allocations
    counting = true;
    allocations = 0;
    void* volatile probe = std::malloc(64);  // volatile: the call cannot be elided
    counting = false;
    std::free(probe);
    ASSERT_GT(allocations.load(), 0);
  }
  // Two threads, whatever ctest's OMP_NUM_THREADS=1 says: libgomp allocates and frees the team
  // of a one-thread parallel region on every entry, but keeps a team of two or more. So with
  // two threads every allocation counted is the code's own, including a parallel region that
  // falls back to one thread (an `if` clause), which the loops must not use.
  const int threads = omp_get_max_threads();
  omp_set_num_threads(2);
  EXPECT_EQ(allocationsOfSteps(file, overrides, warm, counted), 0) << file;
  omp_set_num_threads(threads);
}

const std::string kCases = std::string(TLSPH_SOURCE_DIR) + "/cases/";

// The Taylor impact, coarse (736 particles): mechanics, contact with the wall, adiabatic plastic
// heating; 200 steps after 50.
TEST(TimeLoopAllocations, TaylorImpactStepsAllocateNothing) {
  expectNoAllocationInTheLoop(kCases + "taylor_impact/taylor_impact.yaml",
                              {"bodies[0].spacing=1.1e-3"}, 50, 200);
}

// The symmetric Taylor impact, coarse (2 x 736 particles): the contact between the two rods
// (the search's candidate lists and sorts reuse their buffers), without and with friction
// (its power's second walk of the pairs); 200 steps after 50.
TEST(TimeLoopAllocations, ContactBetweenBodiesAllocatesNothing) {
  expectNoAllocationInTheLoop(kCases + "taylor_impact/symmetric_rods.yaml",
                              {"bodies[0].spacing=1.1e-3", "bodies[1].spacing=1.1e-3"}, 50, 200);
  expectNoAllocationInTheLoop(kCases + "taylor_impact/symmetric_rods.yaml",
                              {"bodies[0].spacing=1.1e-3", "bodies[1].spacing=1.1e-3",
                               "modules.mechanics.body_friction=0.3"},
                              50, 200);
}

// The coupled hot forging at its default resolution: mechanics with velocity boundary
// conditions and mass scaling, and every 50 steps a thermal window with the exchanges, with
// the case's integrator (auto, which picks ARKODE ERK there) and with ARKODE DIRK (Jacobi
// preconditioner: the default); 110 steps (2 windows) after 60.
TEST(TimeLoopAllocations, CoupledForgingWindowsAllocateNothing) {
  expectNoAllocationInTheLoop(kCases + "hot_forging/coupled.yaml", {}, 60, 110);
  expectNoAllocationInTheLoop(kCases + "hot_forging/coupled.yaml",
                              {"modules.thermal.integrator.type=arkode-dirk"}, 60, 110);
}

// The stiff slab (thermal only, one window per step) over windows of 10 explicit limits, with
// each integrator (DIRK and IMEX with the Jacobi preconditioner, their default); 3 windows
// after 2. The factorised preconditioners (pairwise-* and truncated-*: cholesky and
// incomplete-cholesky) are not in this list: Eigen's factorize() builds its permuted copy and
// work arrays on every refactorisation (a few allocations per window, none per step).
TEST(TimeLoopAllocations, ThermalWindowsAllocateNothing) {
  for (const char* type : {"arkode-erk", "arkode-dirk", "arkode-imex", "forward-euler"})
    expectNoAllocationInTheLoop(
        kCases + "stability/copper_slab.yaml",
        {std::string("modules.thermal.integrator.type=") + type, "coupling.window=7.27e-4"}, 2, 3);
}

}  // namespace
}  // namespace tlsph
