#!/usr/bin/env bash
# Side-by-side CPU time of two builds of libtlsph.so on the Taylor impact: runs A, B, A, B, ...
# with the same tlsph binary and LD_LIBRARY_PATH pointing at each library's directory, and
# prints each run's task-clock (ms, from perf stat) and the medians. CPU time over a short
# run (default the first 30 us of the impact) is the most robust comparison on a shared VM:
# wall time of two threads drifts with the neighbours' load, task-clock of one far less.
#   bench/ab_task_clock.sh REPS LIBDIR_A LIBDIR_B [END_S] [THREADS]
#   e.g. bench/ab_task_clock.sh 6 /tmp/lib_base /tmp/lib_new 30e-6 1
# Outputs are off; the answers are not compared here (see the fifth pass of bench/README.md).
# A directory that holds its own `tlsph` too runs that one (needed when the library's classes
# changed layout, which the binary inlines: copy them aside, `cp build/tlsph build/tlsph-main
# build/libtlsph.so DIR`; the launcher `tlsph` runs the `tlsph-main` beside it).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
tlsph="${TLSPH:-$root/build/tlsph}"
reps="$1" a="$2" b="$3" end="${4:-30e-6}" threads="${5:-1}"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
declare -A runs=()
for ((r = 0; r < reps; ++r)); do
  for lib in "$a" "$b"; do
    exe="$tlsph"
    [[ -x "$lib/tlsph" ]] && exe="$lib/tlsph"
    LD_LIBRARY_PATH="$lib" OMP_NUM_THREADS="$threads" perf stat -e task-clock -x, -o "$work/stat" \
      "$exe" run "$root/cases/taylor_impact/taylor_impact.yaml" -o "$work/out" --overwrite \
      --set output.frames=false --set output.history_every_steps=0 \
      --set output.checkpoint=false --set time.end="$end" > "$work/log" 2>&1
    ms=$(grep task-clock "$work/stat" | cut -d, -f1)
    echo "$lib $ms"
    runs[$lib]="${runs[$lib]:-} $ms"
  done
done
for lib in "$a" "$b"; do
  echo "median $lib $(tr ' ' '\n' <<< "${runs[$lib]}" | grep . | sort -g |
    awk '{v[NR] = $1} END {print (NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2)}') ms"
done
