#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-2.1-or-later
"""The 3D confirmation of the prestretch study's primary threshold (issue 33): the paper's disc
at lambda_p = 1.2 on the default 3D quarter (prm/disc.prm's mesh, 99,162 DoFs, direct solver),
the branch of tau_n followed with stability, without gravity (to the flat state's first
bifurcation) and with gravity (past the voltage maximum), against the axisymmetric study's
rows and branch (benchmarks/prestretch_thresholds.py must have run: its output folders).
Writes

  benchmarks/results/prestretch_thresholds_3d.md    the 3D bifurcation and voltage maximum
                                                    against the axisymmetric ones
  benchmarks/results/prestretch_thresholds_3d.png   |w(0)| against V, 3D points on the
                                                    axisymmetric branch
  benchmarks/results/prestretch_thresholds_3d-GRAVITY.log   each run's log

    python3 benchmarks/prestretch_thresholds_3d.py [--ranks 2]
"""
import argparse
import csv
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import buckle_runs

RESULTS = buckle_runs.RESULTS
D_REF, TAU_REF, V_REF = 0.95390295, 0.18, 3.0
CASES = {"gravity0": ("0", 5.4, 6.0), "gravity": ("3.6e-4", 5.2, 5.65)}


def voltage(tau, D):
    return V_REF * (tau / TAU_REF) ** 0.5 * (D / D_REF) ** 1.5


def disc_prm(gravity, stretch, load, output, eigenvalues=2, domain=None):
    """The paper's disc on prm/disc.prm's 3D mesh at @p stretch and the loads (tau_n @p load,
    kappa 0.6, s0 of the study), direct solver, the index with @p eigenvalues eigenvalues;
    @p domain (e.g. half) instead of the quarter."""
    disc = os.path.join(buckle_runs.ROOT, "prm", "disc.prm")
    text = f"include {disc}\nset Output directory = {output}\n"
    if domain:
        text += f"subsection Disc\n  set Domain = {domain}\nend\n"
    return text + f"""subsection Loads
  set Gravity             = {gravity}
  set Normal traction     = {load}
  set Tangential traction =
  set Fringing strength   = 0.6
  set Fringe width        = 13.333333333333334
end
subsection Prestretch
  set Stretch = {stretch}
end
subsection Discretisation
  set Start from axisymmetric = false
  set Nested iteration        = false
end
subsection Linear solver
  set Type = direct
end
subsection Stability
  set Enabled     = true
  set Eigenvalues = {eigenvalues}
end
"""


def branches_prm(start, maximum, switch, extra=""):
    """Subsection Branches: tau_n from @p start up to @p maximum, each branch stopped at its
    first bifurcation, switched there if @p switch; @p extra: more entries."""
    return f"""subsection Branches
  set Enabled                   = true
  set Parameter                 = tau_n
  set Start at                  = {start}
  set Minimum                   = {start - 0.4}
  set Maximum                   = {maximum}
  set Parameter weight          = 1000
  set Stop at first bifurcation = true
  set Switch branches           = {'true' if switch else 'false'}
{extra}end
"""


def prm(gravity, start, maximum, output):
    return disc_prm(gravity, 1.2, start, output) + branches_prm(start, maximum, False)


def branch(path):
    """(tau, D, V, |w(0)|) of branch 0 of a branches.csv."""
    rows = [r for r in csv.DictReader(open(path)) if r["branch"] == "0"]
    return [(float(r["tau_n"]), float(r["thickness"]),
             voltage(float(r["tau_n"]), float(r["thickness"])),
             abs(float(r["central_deflection"]))) for r in rows]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--ranks", type=int, default=2)
    args = parser.parse_args()
    executable = buckle_runs.private_copy()
    lines = ["# The prestretch study's primary threshold in 3D (lambda_p = 1.2)", "",
             f"{buckle_runs.stamp()}, {args.ranks} MPI ranks; command "
             f"`{buckle_runs.command_line()}`. The paper's disc on the 3D quarter (prm/disc.prm's "
             "mesh, direct solver) against the axisymmetric study "
             "(benchmarks/results/prestretch_thresholds.md); voltages by the same law "
             f"(D_ref = {D_REF}).", "",
             "| gravity | 3D | axisymmetric | difference | 3D run [s] |", "|---|---|---|---|---|"]
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    for name, (gravity, start, maximum) in CASES.items():
        output = f"output/benchmark-thresholds-3d-{name}"
        log = os.path.join(RESULTS, f"prestretch_thresholds_3d-{name}.log")
        status, _, elapsed = buckle_runs.run(prm(gravity, start, maximum, output), args.ranks,
                                             executable, log, output_directory=output)
        s = buckle_runs.read_summary(output)
        if status != 0 or not buckle_runs.completed(s):
            raise SystemExit(f"the 3D run {name} failed; see {log}")
        points = branch(os.path.join(buckle_runs.ROOT, output, "branches.csv"))
        axi_dir = os.path.join(buckle_runs.ROOT, f"output/benchmark-thresholds-{name}")
        axi_row = next(r for r in csv.DictReader(open(os.path.join(axi_dir, "thresholds.csv")))
                       if abs(float(r["lambda_p"]) - 1.2) < 1e-9)
        if gravity == "0":
            bif = next(p for p in s["branches"]["special_points"] if p["type"] == "bifurcation")
            tau = bif["parameter"]
            below = max((p for p in points if p[0] <= tau), key=lambda p: p[0])
            above = min((p for p in points if p[0] >= tau), key=lambda p: p[0])
            D = below[1] + (tau - below[0]) / (above[0] - below[0]) * (above[1] - below[1])
            what, three_d, axi = "m = 0 bifurcation V_c", voltage(tau, D), float(axi_row["V_c"])
            lines.append(f"| 0 | {what} {three_d:.4f} kV (tau_n {tau:.5f}) | {axi:.4f} kV "
                         f"(tau_n {float(axi_row['tau_c']):.5f}) | {three_d / axi - 1:+.2%} | "
                         f"{elapsed:.0f} |")
        else:
            top = max(points, key=lambda p: p[2])
            axi = float(axi_row["V_c"])
            lines.append(f"| 3.6e-4 | voltage maximum {top[2]:.4f} kV (at the point tau_n "
                         f"{top[0]:.4f}) | {axi:.4f} kV (tau_n {float(axi_row['tau_c']):.4f}) | "
                         f"{top[2] / axi - 1:+.2%} | {elapsed:.0f} |")
            axi_points = branch(os.path.join(axi_dir, "lambda-1.200", "branches.csv"))
            ax.plot([p[2] for p in axi_points], [p[3] for p in axi_points], "-", color="C0",
                    label="axisymmetric, rho_g = 3.6e-4")
            ax.plot([p[2] for p in points], [p[3] for p in points], "o", color="C1",
                    label="3D quarter, rho_g = 3.6e-4")
    ax.set_xlabel("voltage V (kV)")
    ax.set_ylabel("|w(0)| (D0)")
    ax.set_xlim(5.0, 5.5)
    ax.set_title("lambda_p = 1.2: the sagging branch up to its voltage maximum")
    ax.legend(fontsize="small")
    ax.grid(alpha=0.3)
    fig.tight_layout()
    figure = os.path.join(RESULTS, "prestretch_thresholds_3d.png")
    fig.savefig(figure, dpi=120)
    lines += ["", "![3D against axisymmetric](prestretch_thresholds_3d.png)", ""]
    buckle_runs.write_report(os.path.join(RESULTS, "prestretch_thresholds_3d.md"),
                             "\n".join(lines))


if __name__ == "__main__":
    main()
