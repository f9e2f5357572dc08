#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-2.1-or-later
"""The prestretch study's secondary threshold in 3D: the m = 1 onset and the state past it (issue 33).

The axisymmetric study (benchmarks/prestretch_thresholds.py) finds the first m > 0 mode of the
buckled branch to be m = 1 at two points: lambda_p = 1.2 without gravity (on the bulged branch
born at the flat state's m = 0 bifurcation) and lambda_p = 1.1 with gravity (on the sagging
branch). m = 1 is symmetric about one diameter only, so the 3D check runs on the half disc
(prm/disc.prm's mesh, Domain = half, direct solver, the index at every point). Each run follows
the branches in tau_n from just below the onsets, stops each branch at its first bifurcation and
switches onto one half of the branch born there (at most 12 points a branch); with `Start from
branches` the states where the switched branches pass the run's load are kept and written (VTU,
a profile) as solutions: the m = 1 state and its picture. Without gravity the m = 1 branch turns
back below its onset (measured: subcritical), so the loads, 6.325 and 3.70, lie just below the
onsets, where the buckled branch and a subcritical m = 1 branch both pass them.

    python3 benchmarks/prestretch_wrinkles_3d.py [--ranks 2] [--cases gravity0-1.2 gravity-1.1]
        [--reuse]

Writes benchmarks/results/prestretch_wrinkles_3d.md (the onsets against the axisymmetric
study's, in tau_n and in kV by the study's law), the runs' logs and branches.csv copies beside
it; postprocess/gallery.py OUTPUT --full-disc draws the kept states.
"""
import argparse
import csv
import os
import shutil

import buckle_runs
from prestretch_thresholds_3d import D_REF, branches_prm, disc_prm, voltage

RESULTS = buckle_runs.RESULTS
# case: (gravity, stretch, start, load, maximum, branches, axisymmetric tau_w, V_w)
CASES = {
    "gravity0-1.2": ("0", 1.2, 5.5, 6.325, 7.0, 3, 6.340983203, 5.310241212),
    "gravity-1.1": ("3.6e-4", 1.1, 3.6, 3.70, 4.2, 2, 3.743645463, 6.328192922),
}


def prm(case, output):
    gravity, stretch, start, load, maximum, branches, _, _ = CASES[case]
    extra = (f"  set Switched halves           = one\n"
             f"  set Maximum branches          = {branches}\n"
             f"  set Maximum points            = 12\n")
    return (disc_prm(gravity, stretch, load, output, eigenvalues=3, domain="half")
            + "subsection Deflation\n  set Enabled             = false\n"
            + "  set Start from branches = true\nend\n"
            + branches_prm(start, maximum, True, extra))


def bifurcations(path):
    """(branch, tau_n, thickness, index) of the points typed 'bifurcation' in branches.csv."""
    rows = list(csv.DictReader(open(path)))
    return [(int(r["branch"]), float(r["tau_n"]), float(r["thickness"]), int(r["index"]))
            for r in rows if r["type"] == "bifurcation"]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--ranks", type=int, default=2)
    parser.add_argument("--cases", nargs="+", default=list(CASES))
    parser.add_argument("--reuse", action="store_true",
                        help="read the runs already in output/ instead of running them again")
    args = parser.parse_args()
    executable = buckle_runs.private_copy()
    lines = [
        "# The prestretch study's m = 1 onset in 3D (half disc)",
        "",
        f"{buckle_runs.stamp()}, {args.ranks} MPI ranks; command `{buckle_runs.command_line()}`. "
        "The paper's disc on the 3D half disc (prm/disc.prm's mesh, direct solver), the "
        "branches in tau_n with the index at every point, each stopped at its first "
        "bifurcation and switched there; against the axisymmetric study "
        "(benchmarks/results/prestretch_thresholds.md); voltages by the same law "
        f"(D_ref = {D_REF}).",
        "",
        "| case | 3D bifurcations (branch: tau_n, V) | axisymmetric m = 1 onset | difference "
        "(tau_n) | states kept at the load | 3D run [s] |",
        "|---|---|---|---|---|---|"]
    for case in args.cases:
        output = f"output/benchmark-wrinkles-3d-{case}"
        log = os.path.join(RESULTS, f"prestretch_wrinkles_3d-{case}.log")
        done = buckle_runs.read_summary(output) if args.reuse else None
        if done:
            status, elapsed = 0, done["wall_time"]
        else:
            status, _, elapsed = buckle_runs.run(prm(case, output), args.ranks, executable, log,
                                                 output_directory=output)
        branches = os.path.join(buckle_runs.ROOT, output, "branches.csv")
        if not os.path.exists(branches):
            lines.append(f"| {case} | run failed ({status}) | | | | {elapsed:.0f} |")
            continue
        shutil.copy(branches, os.path.join(RESULTS, f"prestretch_wrinkles_3d-{case}.csv"))
        points = bifurcations(branches)
        tau_w, v_w = CASES[case][6], CASES[case][7]
        text = "; ".join(f"{b}: {t:.5f}, {voltage(t, D):.4f} kV (index {i})"
                         for b, t, D, i in points)
        # The m = 1 onset is the last branch's start point's bifurcation: the first bifurcation
        # on the buckled branch (branch 1 without gravity, branch 0 with it).
        buckled = 1 if CASES[case][0] == "0" else 0
        onset = next((t for b, t, _, _ in points if b == buckled), None)
        diff = "-" if onset is None else f"{100 * (onset - tau_w) / tau_w:+.2f} %"
        s = buckle_runs.read_summary(output) or {}
        kept = [x for x in s.get("solutions") or [] if (x.get("found_by") or "").startswith("branch switching")]
        kept_text = ", ".join(f"id {x['id']}: Pi {x['energy']:.2f}, w(0) "
                              f"{x.get('central_deflection', float('nan')):.3f}, index "
                              f"{x.get('index')}" for x in kept) or "none"
        lines.append(f"| {case} | {text} | tau_n {tau_w:.5f}, {v_w:.4f} kV | {diff} | "
                     f"{kept_text} | {elapsed:.0f} |")
    buckle_runs.write_report(os.path.join(RESULTS, "prestretch_wrinkles_3d.md"),
                             "\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
