#!/usr/bin/env bash
# The threaded code under ThreadSanitizer (ctest label `tsan`): a second tree built with clang
# and LLVM's OpenMP runtime, whose Archer tool tells TSan about OpenMP's barriers, reductions
# and locks (GCC's libgomp is not instrumented: TSan over it reports every barrier as a race).
#   tests/tsan/run.sh units TSAN_TREE ARCHER ROOT TEST...   the tree's unit tests TEST...
#   tests/tsan/run.sh cases TSAN_TREE ARCHER ROOT           short runs of the shipped cases
# both on two threads (CMakeLists.txt builds the tree, registers both as ctest tests, label
# `tsan`, and names the unit tests). ARCHER is libarcher.so, ROOT the source tree. Fails on
# any TSan report, as on a failing test or run.
set -euo pipefail
usage() {
  echo "usage: $0 units TSAN_TREE ARCHER ROOT TEST... | cases TSAN_TREE ARCHER ROOT" >&2
  exit 2
}
[ $# -ge 4 ] || usage
mode="$1" tree="$2" archer="$3" root="$4"
shift 4
[ "$mode" != units ] || [ $# -gt 0 ] || usage
# Passive waiting: a spinning barrier would only slow the instrumented threads.
export OMP_TOOL_LIBRARIES="$archer" OMP_NUM_THREADS=2 OMP_WAIT_POLICY=passive
# Reports inside the uninstrumented libraries (libomp's own, HDF5, VTK) are false positives;
# exitcode 66 on any other report, after all of them are printed.
export TSAN_OPTIONS="ignore_noninstrumented_modules=1 halt_on_error=0 exitcode=66"
export ARCHER_OPTIONS="verbose=1"  # it says when it loads: checked below
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failed=0
check() {  # name, command...: runs it, fails on a non-zero exit or a report
  local name="$1"
  shift
  if [ ! -x "$1" ]; then
    echo "$name: $1 is missing (the tree is built by the default target: cmake --build build)"
    failed=1
    return
  fi
  local rc=0
  "$@" > "$work/log" 2>&1 || rc=$?
  local reports
  reports=$(grep -c "WARNING: ThreadSanitizer" "$work/log" || true)
  # Without Archer, TSan would not know OpenMP's synchronisation (and report it as races).
  if ! grep -q "Archer detected OpenMP application with TSan" "$work/log"; then
    echo "$name: exit $rc, Archer did not load ($archer); the output's end:"
    tail -n 40 "$work/log"
    failed=1
    return
  fi
  echo "$name: exit $rc, $reports ThreadSanitizer reports"
  if [ "$rc" != 0 ] || [ "$reports" != 0 ]; then
    head -n 3000 "$work/log"  # the reports, with their stacks
    failed=1
  fi
}
case "$mode" in
  units)
    for t in "$@"; do check "$t" "$tree/tests/$t"; done
    ;;
  cases)
    run() {  # name, case file and its --set overrides
      local name="$1"
      shift
      check "$name" "$tree/tlsph" run "$@" -o "$work/$name" --overwrite -q
    }
    run taylor "$root/cases/taylor_impact/taylor_impact.yaml" --set time.end=4e-6
    run taylor-hourglass "$root/cases/taylor_impact/taylor_impact.yaml" --set time.end=2e-6 \
      --set modules.mechanics.hourglass_coefficient=10
    run symmetric-rods "$root/cases/taylor_impact/symmetric_rods.yaml" --set time.end=6e-6 \
      --set "bodies[0].spacing=1.0e-3" --set "bodies[1].spacing=1.0e-3"
    run forging-coupled "$root/cases/hot_forging/coupled.yaml" --set time.end=0.3
    run block-between-bars "$root/cases/hot_forging/block_between_bars.yaml" --set time.end=0.2
    for integrator in arkode-dirk arkode-imex arkode-erk forward-euler; do
      run "slab-$integrator" "$root/cases/stability/copper_slab.yaml" \
        --set modules.thermal.integrator.type=$integrator --set time.end=7.27e-3 \
        --set coupling.window=7.27e-3
    done
    for preconditioner in pairwise-cholesky truncated-cholesky; do
      run "slab-$preconditioner" "$root/cases/stability/copper_slab.yaml" \
        --set modules.thermal.integrator.preconditioner=$preconditioner \
        --set time.end=7.27e-3 --set coupling.window=7.27e-3
    done
    ;;
  *) usage ;;
esac
exit $failed
