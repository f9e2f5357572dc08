#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-2.1-or-later
"""Plot a fit of measured profiles (subsection 'Fit'): one panel per fitted
profile (the 0 V one for rho_g, the reference voltage's for tau_n and tau_t),
the measured points at their stretched positions and the fitted model's
deflection there, with the residual below; titled with the fitted values and
their standard errors from the run summary.

    python3 postprocess/fit.py output/disc-fit [--output fit.png]

Reads fit_profiles.csv (stage, position, stretched_position, measured, model)
and summary.json from the run's output directory.
"""
import argparse
import csv
import json
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_stages(directory):
    """The rows of fit_profiles.csv by stage, in the order written."""
    stages = {}
    with open(os.path.join(directory, "fit_profiles.csv")) as f:
        for row in csv.DictReader(f):
            stages.setdefault(row["stage"], []).append(row)
    return stages


def title(stage):
    """The stage's fitted values with their standard errors."""
    values = ", ".join(f"{name} = {e['value']:.4g} ± {e['standard_error']:.2g}"
                       for name, e in stage["estimates"].items())
    return f"{stage['name']} profile: {values}"


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("directory", help="the run's output directory")
    parser.add_argument("--output", help="the PNG (default: DIRECTORY/fit.png)")
    args = parser.parse_args()

    with open(os.path.join(args.directory, "summary.json")) as f:
        fit = json.load(f)["fit"]
    stages = read_stages(args.directory)
    fig, axes = plt.subplots(2, len(fit["stages"]), figsize=(5.5 * len(fit["stages"]), 5),
                             squeeze=False, sharex=True,
                             gridspec_kw={"height_ratios": [3, 1]})
    for k, stage in enumerate(fit["stages"]):
        rows = sorted(stages[stage["name"]], key=lambda r: float(r["stretched_position"]))
        x = [float(r["stretched_position"]) for r in rows]
        measured = [float(r["measured"]) for r in rows]
        model = [float(r["model"]) for r in rows]
        top, bottom = axes[0][k], axes[1][k]
        top.plot(x, measured, "r+", label="measured")
        top.plot(x, model, "b.-", lw=0.8, ms=3, label="fitted model")
        top.set_title(title(stage), fontsize="small")
        top.set_ylabel("deflection / D0")
        top.legend(fontsize="small")
        bottom.plot(x, [m - d for m, d in zip(model, measured)], "k.", ms=3)
        bottom.axhline(0, color="0.7", lw=0.5)
        bottom.set_xlabel(f"position / D0 (stretch factor {fit['stretch_factor']:.4g})")
        bottom.set_ylabel("model - measured")
    fig.tight_layout()
    output = args.output or os.path.join(args.directory, "fit.png")
    fig.savefig(output, dpi=150)
    print("wrote", output)


if __name__ == "__main__":
    main()
