#!/usr/bin/env bash
# Side-by-side integration time of two builds on the stiff copper slab (cases/stability: one
# window of 1000 explicit limits, one thread): arkode-erk (default tolerances) and arkode-dirk
# of order 3 with each preconditioner, A, B, A, B, ... within every repetition, so that a load
# change on this shared machine hits both alike. Prints per integrator and build the median
# (and every run) of summary.json thermal.integration_time_s, the Krylov iterations, steps and
# the error against the Fourier series (conduction_slab.error_of_range), then the median ratio
# of arkode-erk to each implicit setting within a repetition (issue 8: at least 10x at equal
# accuracy).
#   bench/ab_thermal.sh REPS DIR_A DIR_B [RTOL]     e.g. bench/ab_thermal.sh 5 /tmp/base /tmp/head
# Each DIR holds copies of a build's tlsph, tlsph-main and libtlsph.so (`cp build/tlsph
# build/tlsph-main build/libtlsph.so DIR`); a DIR may be the build directory itself. RTOL is
# arkode-dirk's (default 1e-2, the setting at the spatial error floor). PRECONDITIONERS
# (default "jacobi pairwise-cholesky truncated-cholesky") lists the implicit settings; one a
# build does not know is skipped for that build.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
reps="$1" a="$2" b="$3" rtol="${4:-1e-2}"
read -r -a preconditioners <<< "${PRECONDITIONERS:-jacobi pairwise-cholesky truncated-cholesky}"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$root/cases/stability"
for ((r = 0; r < reps; ++r)); do
  for setting in arkode-erk "${preconditioners[@]}"; do
    if [ "$setting" = arkode-erk ]; then
      args=(--set modules.thermal.integrator.type=arkode-erk)
    else
      args=(--set modules.thermal.integrator.type=arkode-dirk
            --set modules.thermal.integrator.order=3
            --set "modules.thermal.integrator.rtol=$rtol"
            --set "modules.thermal.integrator.preconditioner=$setting")
    fi
    for dir in "$a" "$b"; do
      LD_LIBRARY_PATH="$dir" OMP_NUM_THREADS=1 "$dir/tlsph" run copper_slab.yaml \
        -o "$work/out" --overwrite -q "${args[@]}" > "$work/log" 2>&1 || continue
      python3 - "$dir" "$setting" "$r" "$work/out/summary.json" >> "$work/runs" <<'EOF'
import json, sys
s = json.load(open(sys.argv[4]))
t, m = s["thermal"], s["metrics"]["conduction_slab"]
i = t["integrator"]
print(sys.argv[1], sys.argv[2], sys.argv[3], t["integration_time_s"], i["linear_iterations"],
      i["steps"], "%.5e" % m["error_of_range"])
EOF
    done
  done
done
python3 - "$work/runs" "$a" "$b" <<'EOF'
import statistics, sys
runs = [line.split() for line in open(sys.argv[1])]
print("| build | setting | integration time (s): median (runs) | Krylov iterations | steps "
      "| error of range |")
print("|---|---|---|---|---|---|")
for d in sys.argv[2:]:
    for setting in dict.fromkeys(r[1] for r in runs):
        rows = [r for r in runs if r[0] == d and r[1] == setting]
        if not rows:
            continue
        times = [float(r[3]) for r in rows]
        print("| %s | %s | %.4f (%s) | %s | %s | %s |" % (d, setting, statistics.median(times),
              " ".join("%.4f" % x for x in times), rows[-1][4], rows[-1][5], rows[-1][6]))
print()
for d in sys.argv[2:]:
    erk = {r[2]: float(r[3]) for r in runs if r[0] == d and r[1] == "arkode-erk"}
    for setting in dict.fromkeys(r[1] for r in runs if r[1] != "arkode-erk"):
        ratios = [erk[r[2]] / float(r[3]) for r in runs
                  if r[0] == d and r[1] == setting and r[2] in erk]
        if ratios:
            print("%s: arkode-erk / %s = %.2fx (median of %d repetitions)"
                  % (d, setting, statistics.median(ratios), len(ratios)))
EOF
