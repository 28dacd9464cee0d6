#!/usr/bin/env python3
"""Runs the stability suite (cases/stability/suite.yaml) and writes its report.

Every entry of the suite is a case file of cases/stability with `--set` overrides and the verdict
expected of it: `stable` (exit code 0, error against its reference and energy-balance error
within the stated bounds), `unstable` (exit code 4, summary.json status "unstable", a diagnosis
containing the stated phrases) or `rejected` (exit code 2 or 3 at set-up, the message containing
the stated phrases). The report says, case by case, what was found and whether the verdict held.

Usage (from the repository root):
  python3 tools/stability_suite.py                      # whole suite -> cases/stability/report.*
  python3 tools/stability_suite.py --fast --report-dir DIR   # the CI subset, report in DIR
Options: --tlsph BINARY (default build/tlsph), --out DIR (run folders, default
/tmp/tlsph_stability), --only NAME (repeatable). Exit code 0 when every verdict held, 1 if not.
Runs are sequential, one OpenMP thread each (OMP_NUM_THREADS=1), so wall times compare.
"""
import argparse
import csv
import json
import math
import os
import subprocess
import sys
import time

import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SUITE_DIR = os.path.join(ROOT, "cases", "stability")
EXIT_CODES = {"stable": (0,), "unstable": (4,), "rejected": (2, 3)}
COLUMNS = ["case", "integrator", "step_ratio", "stable", "energy_balance_error",
           "reference", "error_vs_reference", "error_bound", "wall_time_s", "steps", "exit_code",
           "expected", "held", "diagnosis"]


def lookup(summary, path):
    """summary['a']['b'] for path 'a.b'; None when absent."""
    node = summary
    for key in path.split("."):
        if not isinstance(node, dict) or key not in node:
            return None
        node = node[key]
    return node


def evaluate(expression, summary):
    """The error formula of an entry: a Python expression over v('dotted.path') and math."""
    def v(path):
        value = lookup(summary, path)
        if value is None:
            raise KeyError(path)
        return value
    names = {k: getattr(math, k) for k in dir(math) if not k.startswith("_")}
    names.update(v=v, abs=abs, max=max, min=min)
    try:
        return float(eval(expression, {"__builtins__": {}}, names))
    except ZeroDivisionError:
        return math.inf
    except (KeyError, TypeError):  # a value the run did not write
        return None


def integrator_of(summary):
    thermal = summary.get("thermal")
    if not thermal:
        return "mechanics only" if summary.get("mechanics") else "-"
    i = thermal.get("integrator", {})
    name = i.get("type", "?")
    if name == "auto":
        name = "auto -> " + str(i.get("picked"))
    if name == "forward-euler" and "substep" in i:
        name += " (substep %g s)" % i["substep"]
    return name


def run_entry(entry, tlsph, out_root):
    case = os.path.join(SUITE_DIR, entry["case"])
    out = os.path.join(out_root, entry["name"])
    cmd = [tlsph, "run", case, "-o", out, "--overwrite", "-q"]
    for s in entry.get("set", []):
        cmd += ["--set", s]
    env = dict(os.environ, OMP_NUM_THREADS="1")
    start = time.monotonic()
    proc = subprocess.run(cmd, capture_output=True, text=True, env=env)
    wall = time.monotonic() - start
    summary = {}
    path = os.path.join(out, "summary.json")
    if os.path.exists(path):
        with open(path) as f:
            summary = json.load(f)
    return proc.returncode, proc.stderr.strip(), wall, summary


def judge(entry, code, stderr, wall, summary):
    expect = dict(entry["expect"])
    for key in ("max_error", "max_energy_error"):  # PyYAML reads 1e-6 (no dot) as a string
        if key in expect:
            expect[key] = float(expect[key])
    verdict = expect["verdict"]
    diagnosis = summary.get("diagnosis") or (stderr if code != 0 else "")
    energy = lookup(summary, "mechanics.energy_balance_error")
    error = evaluate(expect["error"], summary) if "error" in expect and code == 0 else None
    held = code in EXIT_CODES[verdict]
    problems = []
    if not held:
        problems.append("exit code %d, expected %s" % (code, EXIT_CODES[verdict]))
    if verdict == "stable" and code == 0:
        if "error" in expect and (error is None or not error <= expect["max_error"]):
            problems.append("error %s > %g" % (error, expect["max_error"]))
        if "max_energy_error" in expect and (energy is None or energy > expect["max_energy_error"]):
            problems.append("energy balance error %s > %g" % (energy, expect["max_energy_error"]))
    if verdict != "stable":
        for phrase in expect.get("diagnosis", []):
            if phrase not in diagnosis:
                problems.append("diagnosis lacks '%s'" % phrase)
    status = {0: "yes", 4: "no (stopped)"}.get(code, "rejected" if code in (2, 3) else "crashed")
    ratio = lookup(summary, "thermal.stiffness_ratio")
    return {
        "case": entry["name"],
        "integrator": integrator_of(summary) if summary else "-",
        "step_ratio": "%.0f" % ratio if ratio else "-",
        "stable": status,
        "energy_balance_error": "%.2e" % energy if energy is not None else "-",
        "reference": expect.get("reference", "-"),
        "error_vs_reference": "%.2e" % error if error is not None else "-",
        "error_bound": "%g" % expect["max_error"] if "max_error" in expect else "-",
        "wall_time_s": "%.1f" % summary.get("wall_time_s", wall),
        "steps": str(summary.get("steps", "-")),
        "exit_code": str(code),
        "expected": verdict,
        "held": "yes" if not problems else "NO: " + "; ".join(problems),
        "diagnosis": " ".join(diagnosis.replace(ROOT + "/", "").split()),
    }


def short(diagnosis, length=200):
    """The start of a long diagnosis (where, what) and its hint, which is what a reader acts on."""
    hint = diagnosis.find("Hint:")
    if len(diagnosis) <= length or hint < 0 and len(diagnosis) <= 2 * length:
        return diagnosis
    head = diagnosis[:length].rsplit(" ", 1)[0] + " ..."
    return head + (" " + diagnosis[hint:] if hint > length else "")


def write_reports(rows, report_dir, command, suite_text):
    os.makedirs(report_dir, exist_ok=True)
    with open(os.path.join(report_dir, "report.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=COLUMNS)
        w.writeheader()
        w.writerows(rows)
    held = sum(r["held"] == "yes" for r in rows)
    lines = [
        "# Stability suite report",
        "",
        "Generated by `%s` from `cases/stability/suite.yaml` (the expected verdicts and the "
        "reference of each case are stated there and in the case files). One core, "
        "OMP_NUM_THREADS=1. SI units; errors are fractions (0.01 = 1 %%)." % command,
        "",
        "%d of %d verdicts held." % (held, len(rows)),
        "",
        "| case | integrator | step ratio | stable | energy-balance error | reference | "
        "error vs reference (bound) | wall time [s] | expected | held | diagnosis |",
        "|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        diag = short(r["diagnosis"])
        lines.append("| %s | %s | %s | %s | %s | %s | %s (%s) | %s | %s | %s | %s |" % (
            r["case"], r["integrator"], r["step_ratio"], r["stable"], r["energy_balance_error"],
            r["reference"], r["error_vs_reference"], r["error_bound"], r["wall_time_s"],
            r["expected"], r["held"], diag.replace("|", "/") or "-"))
    notes = suite_text.get("notes")
    if notes:
        lines += ["", "## Notes", "", notes.strip()]
    with open(os.path.join(report_dir, "report.md"), "w") as f:
        f.write("\n".join(lines) + "\n")


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--suite", default=os.path.join(SUITE_DIR, "suite.yaml"))
    p.add_argument("--tlsph", default=os.path.join(ROOT, "build", "tlsph"))
    p.add_argument("--out", default="/tmp/tlsph_stability")
    p.add_argument("--report-dir", default=SUITE_DIR)
    p.add_argument("--fast", action="store_true", help="only the entries marked fast (CI)")
    p.add_argument("--only", action="append", default=[], help="run only this entry")
    args = p.parse_args()
    with open(args.suite) as f:
        suite = yaml.safe_load(f)
    entries = [e for e in suite["cases"]
               if (not args.fast or e.get("fast")) and (not args.only or e["name"] in args.only)]
    rows = []
    for e in entries:
        code, stderr, wall, summary = run_entry(e, args.tlsph, args.out)
        row = judge(e, code, stderr, wall, summary)
        rows.append(row)
        print("%-34s exit %s  %-12s %6ss  held: %s" % (row["case"], row["exit_code"],
              row["stable"], row["wall_time_s"], row["held"]), flush=True)
    command = "python3 tools/stability_suite.py" + (" --fast" if args.fast else "")
    write_reports(rows, args.report_dir, command, suite)
    print("report: %s/report.md, report.csv" % args.report_dir)
    return 0 if all(r["held"] == "yes" for r in rows) else 1


if __name__ == "__main__":
    sys.exit(main())
