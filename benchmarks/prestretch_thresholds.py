#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-2.1-or-later
"""The disc's two thresholds against the prestretch (issue 33, SPEC 10): runs
prm/paper/disc-thresholds.prm (gravity rho_g = 3.6e-4) and
prm/paper/disc-thresholds-gravity0.prm (rho_g = 0) as shipped, reads each run's
summary.json and writes

  benchmarks/results/prestretch_thresholds.md    per stretch and gravity: V_c (and how it was
                                                 found), tau_c, V_w, m_w, the branches' notes;
                                                 the power laws V_c = A lambda^b and
                                                 tau_c = A lambda^b fitted with their residuals;
                                                 the wall times
  benchmarks/results/prestretch_thresholds.png   V_c, V_w and m_w against lambda_p
  benchmarks/results/prestretch_thresholds-GRAVITY.log and .csv   each run's log and table

    python3 benchmarks/prestretch_thresholds.py [--ranks 2]
"""
import argparse
import math
import os
import shutil
import subprocess
import sys

import buckle_runs

RESULTS = buckle_runs.RESULTS
CASES = [("gravity", "disc-thresholds.prm", "rho_g = 3.6e-4"),
         ("gravity0", "disc-thresholds-gravity0.prm", "rho_g = 0")]


def power_law(x, y):
    """Least squares of ln y = ln A + b ln x: (A, b, rms of the relative residuals)."""
    lx, ly = [math.log(v) for v in x], [math.log(v) for v in y]
    n = len(lx)
    mx, my = sum(lx) / n, sum(ly) / n
    sxx = sum((a - mx) ** 2 for a in lx)
    b = sum((a - mx) * (c - my) for a, c in zip(lx, ly)) / sxx if sxx > 0 else 0.0
    A = math.exp(my - b * mx)
    residuals = [yy / (A * xx ** b) - 1 for xx, yy in zip(x, y)]
    return A, b, math.sqrt(sum(r * r for r in residuals) / n), residuals


def fit_lines(rows, key, unit):
    """The power-law fit of @p key against lambda_p as report lines."""
    # A row whose steepest rise lies at the end of its branch located no threshold.
    found = [r for r in rows if r[key] > 0 and "still steepening" not in r["status"]]
    if len(found) < 3:
        return [f"- {key}: fewer than three stretches with a value; no fit"]
    A, b, rms, residuals = power_law([r["lambda_p"] for r in found], [r[key] for r in found])
    return [f"- `{key} = {A:.4g} {unit} lambda_p^{b:.3f}`: rms relative residual {rms:.3f} "
            "(per stretch: " + ", ".join(f"{r['lambda_p']:g}: {e:+.3f}"
                                         for r, e in zip(found, residuals)) + ")"]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--ranks", type=int, default=2)
    args = parser.parse_args()
    executable = buckle_runs.private_copy()
    lines = [f"# The disc's thresholds against the prestretch",
             "",
             f"{buckle_runs.stamp()}, {args.ranks} MPI ranks; command "
             f"`{buckle_runs.command_line()}`: the shipped prm/paper/disc-thresholds*.prm as a "
             "user types them (only the output directory changed). Voltages in kV by the "
             "paper's law (tau_n = 0.18 at 3 kV, D_ref of the unstretched disc with gravity). "
             "V_c: without gravity the flat state's m = 0 bifurcation; with gravity the "
             "voltage maximum along the sagging branch (the snap) or the steepest rise of "
             "|w(0)|. V_w, m_w: the first m > 0 Fourier mode (m <= 40) to go unstable on the "
             "buckled branch; 0: none up to the end of the branch (10 kV on the flat sheet).",
             ""]
    runs, labels = [], []
    for name, prm, label in CASES:
        output = f"output/benchmark-thresholds-{name}"
        text = (f"include {os.path.join(buckle_runs.ROOT, 'prm', 'paper', prm)}\n"
                f"set Output directory = {output}\n")
        log = os.path.join(RESULTS, f"prestretch_thresholds-{name}.log")
        status, _, elapsed = buckle_runs.run(text, args.ranks, executable, log,
                                             output_directory=output)
        s = buckle_runs.read_summary(output)
        if status != 0 or not buckle_runs.completed(s):
            sys.exit(f"{prm}: the run failed (status {status}); see {log}")
        rows = s["prestretch_thresholds"]
        shutil.copy(os.path.join(buckle_runs.ROOT, output, "thresholds.csv"),
                    os.path.join(RESULTS, f"prestretch_thresholds-{name}.csv"))
        runs.append(os.path.join(buckle_runs.ROOT, output))
        labels.append(label)
        lines += [f"## {label} ({prm}, {elapsed:.0f} s)", "",
                  "| lambda_p | V_c [kV] | primary | tau_c | w(0) at V_c | V_w [kV] | m_w | "
                  "tau_w | notes | wall [s] |",
                  "|---|---|---|---|---|---|---|---|---|---|"]
        for r in rows:
            lines.append(f"| {r['lambda_p']:g} | {r['V_c']:.4f} | {r['primary']} | "
                         f"{r['tau_c']:.5g} | {r['w_c']:.4g} | {r['V_w']:.4f} | "
                         f"{r['m_w']:.0f} | {r['tau_w']:.5g} | {r['status']} | "
                         f"{r['wall_time']:.1f} |")
        lines += ["", "Fits:"] + fit_lines(rows, "V_c", "kV") + fit_lines(rows, "tau_c", "") + [""]
    figure = os.path.join(RESULTS, "prestretch_thresholds.png")
    subprocess.run([sys.executable, os.path.join(buckle_runs.ROOT, "postprocess",
                                                 "prestretch_thresholds.py")] + runs
                   + ["--labels"] + labels + ["--output", figure], check=True)
    lines += [f"![thresholds](prestretch_thresholds.png)", ""]
    buckle_runs.write_report(os.path.join(RESULTS, "prestretch_thresholds.md"), "\n".join(lines))


if __name__ == "__main__":
    main()
