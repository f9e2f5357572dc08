#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-2.1-or-later
"""The disc's two thresholds against the prestretch: V_c, V_w and m_w against lambda_p, from
the thresholds.csv of one or more runs of 'Prestretch thresholds' (e.g. with and without
gravity), one line style a run.

    python3 postprocess/prestretch_thresholds.py OUTPUT_DIRECTORY [OUTPUT_DIRECTORY ...]
        [--labels "rho_g = 3.6e-4" "rho_g = 0"] [--output thresholds.png]
"""
import argparse
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(directory):
    """The rows of DIRECTORY/thresholds.csv as dicts of floats (text fields kept)."""
    path = os.path.join(directory, "thresholds.csv")
    rows = []
    with open(path) as f:
        for r in csv.DictReader(f):
            rows.append({k: (v if k in ("primary", "status") else float(v)) for k, v in r.items()})
    return rows


def draw(runs, labels, output):
    """V_c and V_w (top) and m_w (bottom) against lambda_p, a style a run; 0 = not found."""
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(6.4, 6.4), sharex=True,
                                      gridspec_kw={"height_ratios": [2, 1]})
    for k, (rows, label) in enumerate(zip(runs, labels)):
        colour = f"C{k}"
        # A steepest rise at the very end of a branch is where the branch ended, not a threshold.
        ended = [r for r in rows if r["V_c"] > 0 and "still steepening" in r["status"]]
        found = [r for r in rows if r["V_c"] > 0 and r not in ended]
        top.plot([r["lambda_p"] for r in found], [r["V_c"] for r in found], "o-", color=colour,
                 label=f"V_c, {label}")
        if ended:
            top.plot([r["lambda_p"] for r in ended], [r["V_c"] for r in ended], "x", color=colour,
                     label=f"branch ended, no threshold, {label}")
        wrinkled = [r for r in rows if r["V_w"] > 0]
        top.plot([r["lambda_p"] for r in wrinkled], [r["V_w"] for r in wrinkled], "s--",
                 color=colour, mfc="none", label=f"V_w, {label}")
        bottom.plot([r["lambda_p"] for r in wrinkled], [r["m_w"] for r in wrinkled], "s--",
                    color=colour, mfc="none", label=label)
    top.set_ylabel("voltage (kV)")
    top.legend(fontsize="small")
    top.grid(alpha=0.3)
    bottom.set_xlabel("prestretch $\\lambda_p$")
    bottom.set_ylabel("$m_w$")
    bottom.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(output, dpi=120)
    print(f"wrote {output}")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("directories", nargs="+")
    parser.add_argument("--labels", nargs="+")
    parser.add_argument("--output", default="thresholds.png")
    args = parser.parse_args()
    labels = args.labels or [os.path.basename(os.path.normpath(d)) for d in args.directories]
    if len(labels) != len(args.directories):
        sys.exit("--labels needs one label per directory")
    draw([read(d) for d in args.directories], labels, args.output)


if __name__ == "__main__":
    main()
