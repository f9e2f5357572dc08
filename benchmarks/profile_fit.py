#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-2.1-or-later
"""Fitting measured profiles on the paper's disc, with synthetic measurements
(SPEC 7, subsection 'Fit').

First makes the "measurements": the paper's 3 kV fit disc (prm/paper/disc-voltages.prm
without its voltage series) solved at the paper's values at 0 kV (rho_g 3.6e-4, no field)
and at 3 kV (tau_n 0.18, tau_t 8.1e-3); each profile's mid-surface deflection at the
midline's nodes, at their deformed positions, mirrored to a whole diameter, with Gaussian
noise of --noise (default 1 %) of its largest deflection (a fixed seed, independent on the
two halves), written as benchmarks/results/profile_fit-0kV.csv and -3kV.csv (position,
deflection in D0). Then times one run of prm/paper/disc-fit.prm, which fits rho_g to the
0 kV file and tau_n, tau_t to the 3 kV file from starting guesses 25-30 % off, and writes

  benchmarks/results/profile_fit.md    true and fitted values, standard errors, errors,
                                       model solves, Gauss-Newton iterations, wall time
  benchmarks/results/profile_fit.png   postprocess/fit.py's fit against the data
  benchmarks/results/profile_fit.log   the fit run's log

    python3 benchmarks/profile_fit.py [--ranks 2] [--noise 0.01] [--reuse]

--reuse keeps the data files and tabulates the last fit run's output.
"""
import argparse
import csv
import os
import random
import subprocess
import sys

import buckle_runs

ROOT = buckle_runs.ROOT
DISC = os.path.join(ROOT, "prm", "paper", "disc-voltages.prm")
FIT = os.path.join(ROOT, "prm", "paper", "disc-fit.prm")
TRUTH = {"rho_g": 3.6e-4, "tau_n": 0.18, "tau_t": 8.1e-3}
DATA = {"0kV": os.path.join(buckle_runs.RESULTS, "profile_fit-0kV.csv"),
        "3kV": os.path.join(buckle_runs.RESULTS, "profile_fit-3kV.csv")}


def make_data(name, loads, args, executable, rng):
    """Solve the disc at @p loads, write its noisy profile to DATA[name]; the run's wall time."""
    output = f"output/benchmark-fit-data-{name}"
    text = (f"include {DISC}\nset Output directory = {output}\n"
            f"subsection Voltage\n  set Voltages =\nend\nsubsection Loads\n{loads}end\n")
    log = os.path.join(buckle_runs.RESULTS, f"profile_fit-data-{name}.log")
    status, _, elapsed = buckle_runs.run(text, args.ranks, executable, log,
                                         output_directory=output)
    if status != 0:
        sys.exit(f"the data run {name} failed (status {status}); see {log}")
    with open(os.path.join(ROOT, output, "profile-0000.csv")) as f:
        rows = [(float(r["x"]), float(r["z"]) - 0.5) for r in csv.DictReader(f)]
    sigma = args.noise * max(abs(w) for _, w in rows)
    points = [(-x, w) for x, w in reversed(rows) if x > 0] + rows
    with open(DATA[name], "w") as f:
        f.write(f"# synthetic: buckle at the paper's values ({name}), noise {args.noise:g} of "
                f"the largest deflection ({buckle_runs.stamp()})\nposition,deflection\n")
        for x, w in points:
            f.write(f"{x:.8g},{w + rng.gauss(0, sigma):.8g}\n")
    return elapsed


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--ranks", type=int, default=2)
    parser.add_argument("--noise", type=float, default=0.01)
    parser.add_argument("--executable", default=buckle_runs.EXECUTABLE)
    parser.add_argument("--reuse", action="store_true")
    args = parser.parse_args()

    output = "output/benchmark-fit"
    log = os.path.join(buckle_runs.RESULTS, "profile_fit.log")
    if args.reuse:
        s = buckle_runs.read_summary(output)
        status, elapsed = 0, (s or {}).get("wall_time", 0)
    else:
        executable = buckle_runs.private_copy(args.executable)
        rng = random.Random(20261219)
        make_data("0kV", "  set Normal traction = 0\n  set Tangential traction = 0\n", args,
                  executable, rng)
        make_data("3kV", "", args, executable, rng)
        text = (f"include {FIT}\nset Output directory = {output}\nsubsection Fit\n"
                f"  set Gravity profile = {DATA['0kV']}\n"
                f"  set Reference profile = {DATA['3kV']}\nend\n")
        status, _, elapsed = buckle_runs.run(text, args.ranks, executable, log,
                                             output_directory=output)
        s = buckle_runs.read_summary(output)
    if status != 0 or not buckle_runs.completed(s):
        sys.exit(f"the fit failed (status {status}); see {log}")
    fit = s["fit"]
    lines = [
        f"Fitting synthetic profiles on the paper's disc ({buckle_runs.stamp()}), command "
        f"`{buckle_runs.command_line()}`: the data are buckle's own profiles at the paper's "
        f"values with {100 * args.noise:g} % Gaussian noise (of each profile's largest "
        f"deflection), {s['dofs']} DoFs on the final mesh; the fit starts 25-30 % away from "
        f"every value. Wall time of the fit run {elapsed:.0f} s on {args.ranks} ranks (its load "
        "path, the fit on the coarse mesh and then on the final one, and the fitted 3 kV "
        "solution).",
        "",
        "| stage | value | true | fitted | standard error | error | rms residual | "
        "model solves | Gauss-Newton its |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for stage in fit["stages"]:
        for name, e in stage["estimates"].items():
            true = TRUTH.get(name)
            error = "" if true is None else f"{100 * (e['value'] / true - 1):+.2f} %"
            lines.append(
                f"| {stage['name']} ({stage['points']} points) | {name} | "
                f"{'' if true is None else f'{true:g}'} | {e['value']:.5g} | "
                f"{e['standard_error']:.2g} | {error} | {stage['rms_residual']:.3g} | "
                f"{stage['evaluations']} | {stage['iterations']} |")
    lines += ["", f"Fitted kappa {fit['kappa']:.4g} (true 0.6) at the fringe width "
              f"{fit['fringe_width']:.4g}; the correlation of the tau_n and tau_t estimates "
              f"{fit['stages'][1].get('correlation', float('nan')):.3f}."]
    buckle_runs.write_report(os.path.join(buckle_runs.RESULTS, "profile_fit.md"),
                             "\n".join(lines) + "\n")
    subprocess.run([sys.executable, os.path.join(ROOT, "postprocess", "fit.py"),
                    os.path.join(ROOT, output), "--output",
                    os.path.join(buckle_runs.RESULTS, "profile_fit.png")], check=True)


if __name__ == "__main__":
    main()
