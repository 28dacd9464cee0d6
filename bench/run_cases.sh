#!/usr/bin/env bash
# Whole-run benchmark: runs cases with /usr/bin/time -v and prints a markdown table of case,
# particles, threads, steps, wall time (median of the repetitions), particle-steps per second
# and peak memory (max RSS, and per particle). Outputs (frames, history, checkpoint) are off
# unless OUTPUT=on; the same run with frames every 100 steps gives the output cost.
#   bench/run_cases.sh [REPS] [THREADS...]            e.g. bench/run_cases.sh 3 1 2
# Cases: CASES="case.yaml[;--set k=v ...]" entries separated by '|', default the Taylor impact.
# Runs alternate between thread counts within each repetition, so that a load change on a
# shared machine hits all of them alike. The last column is the last run's time loop by
# section (summary.json timing: the largest sections and the mechanics module's phases).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
tlsph="${TLSPH:-$root/build/tlsph}"
reps="${1:-3}"
shift || true
threads=("${@:-1 2}")
read -r -a threads <<< "${threads[*]}"
IFS='|' read -r -a cases <<< "${CASES:-$root/cases/taylor_impact/taylor_impact.yaml}"
off=(--set output.frames=false --set output.history_every_steps=0 --set output.checkpoint=false)
[ "${OUTPUT:-off}" = on ] && off=(--set output.frames_every_steps=100)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

echo "| case | particles | threads | steps | wall time (s), median of $reps | particle-steps/s | peak RSS (MB) | bytes/particle | where the time loop went (last run) |"
echo "|---|---|---|---|---|---|---|---|---|"
for entry in "${cases[@]}"; do
  IFS=';' read -r case extra <<< "$entry"
  read -r -a extra <<< "${extra:-}"
  declare -A walls=() rss=() split=()
  for ((r = 0; r < reps; ++r)); do
    for t in "${threads[@]}"; do
      out="$work/run_$t"
      OMP_NUM_THREADS=$t /usr/bin/time -v -o "$work/time_$t" "$tlsph" run "$case" -o "$out" \
        --overwrite "${off[@]}" "${extra[@]}" > "$work/log_$t" 2>&1 ||
        { echo "run failed: $case threads $t (see below)" >&2; cat "$work/log_$t" >&2; exit 1; }
      w=$(python3 -c "import json;print(json.load(open('$out/summary.json'))['wall_time_s'])")
      walls[$t]="${walls[$t]:-} $w"
      rss[$t]=$(awk '/Maximum resident/ {print $6}' "$work/time_$t")
      particles=$(python3 -c "import json;print(json.load(open('$out/summary.json'))['particles'])")
      steps=$(python3 -c "import json;print(json.load(open('$out/summary.json'))['steps'])")
      split[$t]=$(python3 - "$out/summary.json" <<'PY'
import json, sys
t = json.load(open(sys.argv[1]))["timing"]
loop = t["time_loop_s"]
parts = {k: v["seconds"] for k, v in t["sections"].items()}
if "mechanics" in t and "mechanics" in parts:  # the module's own phases replace its total
    del parts["mechanics"]
    names = {"kinematics_and_stress": "stress", "internal_and_contact_forces": "forces",
             "kicks_drift_energy": "kicks"}
    for k, v in t["mechanics"].items():
        parts["mechanics " + names.get(k, k)] = v
top = sorted(parts.items(), key=lambda kv: -kv[1])[:5]
print(", ".join(f"{k} {100 * v / loop:.0f} %" for k, v in top))
PY
)
    done
  done
  for t in "${threads[@]}"; do
    med=$(python3 -c "import statistics,sys;print(statistics.median(map(float,sys.argv[1:])))" ${walls[$t]})
    python3 - "$case" "$particles" "$t" "$steps" "$med" "${rss[$t]}" "${walls[$t]}" "${split[$t]}" <<'PY'
import sys, os
case, n, t, steps, med, rss, walls, split = sys.argv[1:9]
n, steps, med, rss = int(n), int(steps), float(med), float(rss) * 1024
runs = ", ".join(f"{float(w):.2f}" for w in walls.split())
print(f"| {os.path.basename(case)} | {n} | {t} | {steps} | {med:.2f} ({runs}) | "
      f"{n * steps / med:.3g} | {rss / 2**20:.0f} | {rss / n:.0f} | {split} |")
PY
  done
  unset walls rss split
done
