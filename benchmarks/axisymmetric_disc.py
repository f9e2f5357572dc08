#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-2.1-or-later
"""The paper's 3 kV disc in the axisymmetric model against the 3D model (SPEC 8), in one go:

  3D             prm/disc.prm (quarter disc, its defaults) on --ranks ranks (2), the same
                 without the stability analysis (the axisymmetric model has none yet), and
                 the same started from the revolved axisymmetric solution instead of the
                 nested iteration (Discretisation/Start from axisymmetric)
  axisymmetric   prm/disc-axisymmetric.prm (the same radial faces and layers, 1 refinement)
                 on 1 rank, and at 2 ... --reference-refinements (4) global refinements, the
                 finest being the reference

and the paper's voltage series (0 to 5 kV from the 3 kV calibration) in both models:
prm/paper/disc-voltages.prm (3D, --ranks ranks) and prm/paper/disc-voltages-axisymmetric.prm
(1 rank); --skip-voltages leaves it out.

Pi of the 3D quarter is multiplied by 4 (the axisymmetric model's Pi is that of the full disc).
Each model's deviation from the reference, the DoFs, the wall time (the program's own, from
summary.json) and the Newton iterations go to

  benchmarks/results/axisymmetric_disc.md    the table
  benchmarks/results/axisymmetric_disc-*.log the runs' logs

    python3 benchmarks/axisymmetric_disc.py [--ranks 2] [--reference-refinements 4]
                                            [--skip-voltages]
"""
import argparse
import os
import sys

import buckle_runs

ROOT = buckle_runs.ROOT
DISC_3D = os.path.join(ROOT, "prm", "disc.prm")
DISC_2D = os.path.join(ROOT, "prm", "disc-axisymmetric.prm")
VOLTAGES_3D = os.path.join(ROOT, "prm", "paper", "disc-voltages.prm")
VOLTAGES_2D = os.path.join(ROOT, "prm", "paper", "disc-voltages-axisymmetric.prm")


def solve(name, prm, ranks, executable, extra="", summary=False):
    """Run @p prm (with @p extra entries) on @p ranks ranks; its results (buckle_runs.results),
    or with @p summary its whole summary."""
    output = f"output/benchmark-axisymmetric-{name}"
    log = os.path.join(buckle_runs.RESULTS, f"axisymmetric_disc-{name}.log")
    text = f"include {prm}\nset Output directory = {output}\n{extra}"
    status, _, _ = buckle_runs.run(text, ranks, executable, log, output_directory=output)
    s = buckle_runs.read_summary(output)
    if status != 0 or not buckle_runs.completed(s):
        sys.exit(f"the {name} run failed (status {status}); see {log}")
    return s if summary else buckle_runs.results(s)


def voltage_table(executable, ranks):
    """Both models' voltage series, one row a voltage, as markdown lines."""
    full = solve("voltages-3d", VOLTAGES_3D, ranks, executable, summary=True)
    axi = solve("voltages-axisymmetric", VOLTAGES_2D, 1, executable, summary=True)
    lines = [
        "",
        f"The voltage series (tau_n = 0.18 (V/3)^2 (D_ref/D)^3, D on the axis): 3D "
        f"{full['dofs']} DoFs on {ranks} ranks, {full['wall_time']:.1f} s; axisymmetric "
        f"{axi['dofs']} DoFs on 1 rank, {axi['wall_time']:.2f} s (whole runs, the program's "
        "wall time; the 3D run includes its stability analyses).",
        "",
        "| V (kV) | tau_n, 3D | tau_n, axisymmetric | difference | D, 3D | D, axisymmetric | "
        "central deflection, 3D | axisymmetric |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for a, b in zip(full["voltage_series"], axi["voltage_series"]):
        tau_a, tau_b = a["tau_n"], b["tau_n"]
        diff = "-" if tau_a == 0 else f"{100 * (tau_b - tau_a) / tau_a:+.3f} %"
        lines.append(
            f"| {a['voltage']:g} | {tau_a:.6g} | {tau_b:.6g} | {diff} | {a['thickness']:.6f} | "
            f"{b['thickness']:.6f} | {a['solution']['central_deflection']:.6g} | "
            f"{b['solution']['central_deflection']:.6g} |")
    return lines


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--ranks", type=int, default=2, help="ranks of the 3D run")
    parser.add_argument("--reference-refinements", type=int, default=4)
    parser.add_argument("--skip-voltages", action="store_true")
    parser.add_argument("--executable", default=buckle_runs.EXECUTABLE)
    args = parser.parse_args()
    executable = buckle_runs.private_copy(args.executable)

    runs = [
        ("3d", args.ranks, solve("3d", DISC_3D, args.ranks, executable)),
        ("3d, Stability/Enabled = false", args.ranks,
         solve("3d-no-stability", DISC_3D, args.ranks, executable,
               "subsection Stability\n  set Enabled = false\nend\n")),
        ("3d, Start from axisymmetric = true", args.ranks,
         solve("3d-axisymmetric-start", DISC_3D, args.ranks, executable,
               "subsection Discretisation\n  set Start from axisymmetric = true\nend\n")),
        ("axisymmetric (prm, 1 refinement)", 1, solve("axisymmetric", DISC_2D, 1, executable)),
    ]
    for level in range(2, args.reference_refinements + 1):
        runs.append((f"axisymmetric, {level} refinements", 1,
                     solve(f"axisymmetric-{level}", DISC_2D, 1, executable,
                           "subsection Discretisation\n  set Global refinements = "
                           f"{level}\nend\n")))
    for _, _, r in runs[:3]:
        r["energy"] *= 4  # the quarter disc's Pi
    ref = runs[-1][2]

    def deviation(r, key):
        return 100 * (r[key] - ref[key]) / abs(ref[key])

    lines = [
        f"The 3 kV disc, axisymmetric model against 3D ({buckle_runs.stamp()}), command "
        f"`{buckle_runs.command_line()}`. Pi of the full disc (the 3D quarter's times 4); "
        "deviations from the axisymmetric model at "
        f"{args.reference_refinements} global refinements; wall time as the program measured "
        "it (summary.json).",
        "",
        "| model | ranks | DoFs | Pi (full disc) | dev. | central deflection | dev. | Newton "
        "iterations (all / final mesh) | wall (s) |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for name, ranks, r in runs:
        lines.append(
            f"| {name} | {ranks} | {r['dofs']} | {r['energy']:.8g} | "
            f"{deviation(r, 'energy'):+.3f} % | {r['deflection']:.7g} | "
            f"{deviation(r, 'deflection'):+.3f} % | {r['newton']} / {r['newton_fine']} | "
            f"{r['wall']:.2f} |")
    d, a, started = runs[0][2], runs[3][2], runs[2][2]
    lines += [
        "",
        f"Axisymmetric against 3D: Pi {100 * (a['energy'] - d['energy']) / abs(d['energy']):+.3f} %, "
        f"central deflection {100 * (a['deflection'] - d['deflection']) / abs(d['deflection']):+.3f} %; "
        f"the axisymmetric run {d['wall'] / a['wall']:.0f} times faster than the 3D default "
        f"({runs[1][2]['wall'] / a['wall']:.0f} times without its stability analysis).",
        "",
        "The 3D disc started from the revolved axisymmetric solution: "
        f"{started['newton_fine']} Newton iterations on the final mesh against the nested "
        f"iteration's {d['newton_fine']}, {started['wall']:.1f} s against {d['wall']:.1f} s; Pi "
        f"differs by {abs(started['energy'] - d['energy']) / abs(d['energy']):.1e} (relative).",
    ]
    if not args.skip_voltages:
        lines += voltage_table(executable, args.ranks)
    lines.append("")
    buckle_runs.write_report(os.path.join(buckle_runs.RESULTS, "axisymmetric_disc.md"),
                             "\n".join(lines))


if __name__ == "__main__":
    main()
