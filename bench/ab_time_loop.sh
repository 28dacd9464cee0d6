#!/usr/bin/env bash
# Side-by-side wall time of two builds on the Taylor impact (or another case): runs A, B, A, B,
# ... and prints, per run, summary.json's time loop, the mechanics phases (forces, stress,
# kicks) with each thread's busy seconds, and the answer (H / D mm and steps), then whether
# every run gave the same answer and the medians of the time loop. The wall-time companion of
# ab_task_clock.sh: two threads, the whole run, where that one measures CPU time on one thread.
#   bench/ab_time_loop.sh REPS DIR_A DIR_B [THREADS] [--set key=value ...]
#   e.g. bench/ab_time_loop.sh 5 /tmp/base /tmp/head 2
#        bench/ab_time_loop.sh 2 /tmp/base /tmp/head 2 --set bodies[0].spacing=0.11e-3 \
#          --set time.end=2e-6
# Each DIR holds copies of a build's tlsph, tlsph-main and libtlsph.so (`cp build/tlsph
# build/tlsph-main build/libtlsph.so DIR`). CASE=path overrides the case file. Outputs are off.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
reps="$1" a="$2" b="$3" threads=2
shift 3
if [[ "${1:-}" =~ ^[0-9]+$ ]]; then threads="$1"; shift; fi  # else the overrides start here
case_file="${CASE:-$root/cases/taylor_impact/taylor_impact.yaml}"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for ((r = 0; r < reps; ++r)); do
  for dir in "$a" "$b"; do
    LD_LIBRARY_PATH="$dir" OMP_NUM_THREADS="$threads" "$dir/tlsph" run "$case_file" \
      -o "$work/out" --overwrite --set output.frames=false --set output.history_every_steps=0 \
      --set output.checkpoint=false -q "$@" > "$work/log" 2>&1 ||
      { echo "$dir: run failed"; cat "$work/log"; exit 1; }
    python3 - "$dir" "$work/out/summary.json" <<'EOF' | tee -a "$work/runs"
import json, sys
s = json.load(open(sys.argv[2]))
t = s["timing"]
m, busy = t["mechanics"], t["thread_busy"]
def phase(name, busy_name=None):
    v = f"{name.split('_')[0]} {m[name]:.3f}"
    if busy_name:
        v += " [" + " ".join(f"{x:.3f}" for x in busy[busy_name]["busy_s"]) + "]"
    return v
taylor = s.get("metrics", {}).get("taylor", {})
print(sys.argv[1], f"{t['time_loop_s']:.3f}",
      phase("internal_and_contact_forces", "internal_force_pairs"),
      phase("kinematics_and_stress", "kinematics_and_stress"), phase("kicks_drift_energy"),
      "H/D", taylor.get("H_mm"), taylor.get("D_mm"), "steps", s["steps"])
EOF
  done
done
answers=$(sed 's/.* H\/D /H\/D /' "$work/runs" | sort -u)
if [ "$(wc -l <<< "$answers")" = 1 ]; then
  echo "every run: $answers"
else
  echo "the answers differ:"
  echo "$answers"
fi
for dir in "$a" "$b"; do
  awk -v d="$dir" '$1 == d { print $2 }' "$work/runs" | sort -g |
    awk -v d="$dir" '{ v[NR] = $1 }
      END { m = NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2
            printf "median %s %.3f s (%d runs)\n", d, m, NR }'
done
