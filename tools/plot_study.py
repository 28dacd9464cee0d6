#!/usr/bin/env python3
"""Plot error against wall time (log-log) for a tlsph study: one line per family, plus the
published reference points. Usage: plot_study.py study.csv points.csv out.png METRIC LABEL"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    study_csv, points_csv, out_png, metric, label = sys.argv[1:6]
    families = {}
    with open(study_csv) as f:
        for row in csv.DictReader(f):
            if row.get(metric):
                families.setdefault(row["family"], []).append(
                    (float(row["wall_time_s"]), float(row[metric]), row["setting"]))
    fig, ax = plt.subplots(figsize=(6.4, 4.6))
    for name, pts in families.items():
        pts.sort()
        ax.plot([p[0] for p in pts], [max(p[1], 1e-12) for p in pts], "o-", label=name)
        for t, e, s in pts:
            ax.annotate(s, (t, max(e, 1e-12)), textcoords="offset points", xytext=(4, 4), fontsize=7)
    with open(points_csv) as f:
        for row in csv.DictReader(f):
            ax.plot(float(row["wall_time_s"]), float(row["error"]), "s", label=row["label"])
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("wall time [s]")
    ax.set_ylabel(label)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out_png, dpi=120)


if __name__ == "__main__":
    main()
