#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-2.1-or-later
"""The paper's voltage series from its 3 kV calibration (SPEC 7): runs
prm/paper/disc-voltages.prm (the 3 kV fit disc, then 0 ... 5 kV by the law
tau_n = 0.18 (V/3)^2 (D_ref/D)^3) and writes, beside the paper's values of the
same law, each voltage's tau_n, tau_t, thickness D at the centre, fixed-point
and Newton iterations, Pi and central deflection, with the run's wall time:

  benchmarks/results/voltage_series.md    the table
  benchmarks/results/voltage_series.png   postprocess/voltage_series.py's panels
  benchmarks/results/voltage_series.log   the run's log

    python3 benchmarks/voltage_series.py [--ranks 2] [--prm prm/paper/disc-voltages.prm] [--reuse]
"""
import argparse
import os
import subprocess
import sys

import buckle_runs

ROOT = buckle_runs.ROOT
# tau_n per kV in the paper (its fit case, SPEC 2), from the same law.
PAPER = {0.0: 0.0, 1.0: 0.01857, 2.0: 0.07633, 3.0: 0.18, 4.0: 0.347, 5.0: 0.6176}


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--ranks", type=int, default=2)
    parser.add_argument("--prm", default=os.path.join(ROOT, "prm", "paper", "disc-voltages.prm"))
    parser.add_argument("--executable", default=buckle_runs.EXECUTABLE)
    parser.add_argument("--reuse", action="store_true",
                        help="tabulate the last run's output instead of running again")
    args = parser.parse_args()

    output = "output/benchmark-voltage-series"
    text = f"include {os.path.abspath(args.prm)}\nset Output directory = {output}\n"
    log = os.path.join(buckle_runs.RESULTS, "voltage_series.log")
    if args.reuse:
        s = buckle_runs.read_summary(output)
        status, elapsed = 0, (s or {}).get("wall_time", 0)
    else:
        executable = buckle_runs.private_copy(args.executable)
        status, _, elapsed = buckle_runs.run(text, args.ranks, executable, log,
                                             output_directory=output)
        s = buckle_runs.read_summary(output)
    if status != 0 or not buckle_runs.completed(s):
        sys.exit(f"the run failed (status {status}); see {log}")
    lines = [
        f"The paper's voltage series ({buckle_runs.stamp()}), command "
        f"`{buckle_runs.command_line()}`: the 3 kV fit disc (tau_n 0.18) as the reference, "
        "then each voltage's tau_n from tau_n = 0.18 (V/3)^2 (D_ref/D)^3 by fixed-point "
        "iteration (D the deformed thickness at the centre), each voltage started from the "
        f"previous one's solution; {s['dofs']} DoFs; wall time {elapsed:.0f} s for the whole "
        "run (load path, 3 kV solution and the series). 'paper': the values the paper states "
        "from the same law.",
        "",
        "| V (kV) | tau_n | paper | difference | tau_t | D at the centre | fixed-point its | "
        "Newton its | Pi | central deflection |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for v in s["voltage_series"]:
        V, tau = v["voltage"], v["tau_n"]
        paper = PAPER.get(V)
        diff = "" if paper is None else "-" if paper == 0 else f"{100 * (tau / paper - 1):+.2f} %"
        lines.append(
            f"| {V:g} | {tau:.5g} | {'' if paper is None else f'{paper:g}'} | {diff} | "
            f"{v['tau_t']:.4g} | {v['thickness']:.6f} | {v['iterations']} | "
            f"{v['newton_iterations']} | {v['solution']['energy']:.6g} | "
            f"{v['solution']['central_deflection']:.5g} |")
    buckle_runs.write_report(os.path.join(buckle_runs.RESULTS, "voltage_series.md"),
                             "\n".join(lines) + "\n")
    subprocess.run([sys.executable, os.path.join(ROOT, "postprocess", "voltage_series.py"),
                    os.path.join(ROOT, output), "--output",
                    os.path.join(buckle_runs.RESULTS, "voltage_series.png")], check=True)


if __name__ == "__main__":
    main()
