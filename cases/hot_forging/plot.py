#!/usr/bin/env python3
"""Draw the hot-upsetting curves of one or more tlsph runs beside the FEM reference.

Usage (Debian's /usr/bin/python3 with matplotlib, from the repository root):
  cases/hot_forging/plot.py iso|coupled OUT_PNG RUN_DIR[=LABEL] [RUN_DIR[=LABEL] ...]
RUN_DIR holds forging_curves.csv (written by the hot-upsetting metric). Panels: die force
against displacement, mean true stress F h / V0 against true strain ln(H0/h), centre plastic
strain and centre temperature rise (coupled) or centre von Mises stress (iso) against time."""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
FEM = os.path.join(HERE, "..", "..", "..", "shared", "reference", "forging_fem")
PREFIX = {"iso": "iso_stick", "coupled": "ctd_stick_adiab_heat"}


def read(path):
    with open(path) as f:
        rows = [line for line in f if not line.startswith("#")]
    out = {}
    for row in csv.DictReader(rows):
        for k, v in row.items():
            out.setdefault(k.strip(), []).append(float(v))
    return out


def main():
    variant, out_png, runs = sys.argv[1], sys.argv[2], sys.argv[3:]
    fd = read(os.path.join(FEM, PREFIX[variant] + "_force_disp.csv"))
    ce = read(os.path.join(FEM, PREFIX[variant] + "_centre.csv"))
    fig, ax = plt.subplots(2, 2, figsize=(10, 7.5))
    fem = dict(color="k", lw=2.0, label="FEM (CalculiX, reference)")
    ax[0, 0].plot(fd["reduction_mm"], [f / 1e3 for f in fd["F_N"]], **fem)
    ax[0, 1].plot(fd["true_strain"], fd["sigma_avg_MPa"], **fem)
    ax[1, 0].plot(ce["t_s"], ce["PEEQ_centre"], **fem)
    if variant == "coupled":
        T0 = ce["T_centre_K"][0]
        ax[1, 1].plot(ce["t_s"], [t - T0 for t in ce["T_centre_K"]], **fem)
    else:
        ax[1, 1].plot(ce["t_s"], ce["svm_centre_MPa"], **fem)
    for run in runs:
        path, _, label = run.partition("=")
        c = read(os.path.join(path, "forging_curves.csv"))
        label = label or os.path.basename(os.path.normpath(path))
        ax[0, 0].plot([1e3 * d for d in c["displacement [m]"]],
                      [f / 1e3 for f in c["die_force [N]"]], label=label)
        ax[0, 1].plot(c["true_strain [1]"], [s / 1e6 for s in c["mean_true_stress [Pa]"]],
                      label=label)
        ax[1, 0].plot(c["time [s]"], c["centre_plastic_strain [1]"], label=label)
        if variant == "coupled":
            T0 = c["centre_temperature [K]"][0]
            ax[1, 1].plot(c["time [s]"], [t - T0 for t in c["centre_temperature [K]"]],
                          label=label)
        else:
            ax[1, 1].plot(c["time [s]"], [s / 1e6 for s in c["centre_von_mises [Pa]"]],
                          label=label)
    labels = [("height reduction [mm]", "die force [kN]"),
              ("true strain ln(H0/h) [1]", "mean true stress F h / V0 [MPa]"),
              ("time [s]", "centre equivalent plastic strain [1]"),
              ("time [s]", "centre temperature rise [K]" if variant == "coupled"
               else "centre von Mises stress [MPa]")]
    for a, (xl, yl) in zip(ax.flat, labels):
        a.set_xlabel(xl)
        a.set_ylabel(yl)
        a.grid(True, alpha=0.3)
    ax[0, 1].legend(fontsize=8)
    fig.suptitle("Hot upsetting, AA7075, 673 K, sticking ends: %s" % variant)
    fig.tight_layout()
    fig.savefig(out_png, dpi=110)


if __name__ == "__main__":
    main()
