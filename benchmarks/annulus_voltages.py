#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-2.1-or-later
"""The voltage series on the l0 = 53 1/3 annulus, 3 to 6 kV (SPEC 7): runs
prm/paper/annulus-l0-53-voltages.prm (the disc's 3 kV calibration, tau_n 0.18, as the
reference; each voltage's tau_n from the law, each state's stability analysed, unstable states
left along their most unstable mode for the lowest-energy state deflated Newton finds) and
writes each voltage's tau_n, thickness D on the axis, switches, Pi, central deflection, ripple
count (full circle) and wavelength, index and smallest eigenvalue, with the wall time:

  benchmarks/results/annulus_voltages.md    the table
  benchmarks/results/annulus_voltages.png   postprocess/voltage_series.py's panels
  benchmarks/results/annulus_voltages.log   the run's log

    python3 benchmarks/annulus_voltages.py [--ranks 2] [--reuse]
"""
import argparse
import os
import re
import subprocess
import sys

import buckle_runs

ROOT = buckle_runs.ROOT
PRM = os.path.join(ROOT, "prm", "paper", "annulus-l0-53-voltages.prm")


def sectors():
    """How many copies of the simulated domain make the full circle (the prm file's Domain)."""
    with open(PRM) as f:
        domain = re.search(r"set\s+Domain\s*=\s*(\w+)", f.read())
    return {"quarter": 4, "half": 2, "full": 1}[domain.group(1) if domain else "quarter"]


def cell(x, form):
    """@p x in @p form, or empty where it is missing."""
    return "" if x is None else format(x, form)


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--ranks", type=int, default=2)
    parser.add_argument("--executable", default=buckle_runs.EXECUTABLE)
    parser.add_argument("--reuse", action="store_true",
                        help="tabulate the last run's output instead of running again")
    args = parser.parse_args()

    output = "output/benchmark-annulus-voltages"
    log = os.path.join(buckle_runs.RESULTS, "annulus_voltages.log")
    if args.reuse:
        s = buckle_runs.read_summary(output)
        status, elapsed = 0, (s or {}).get("wall_time", 0)
    else:
        text = f"include {PRM}\nset Output directory = {output}\n"
        status, _, elapsed = buckle_runs.run(text, args.ranks,
                                             buckle_runs.private_copy(args.executable), log,
                                             output_directory=output)
        s = buckle_runs.read_summary(output)
    if status != 0 or not buckle_runs.completed(s):
        sys.exit(f"the run failed (status {status}); see {log}")
    lines = [
        f"The voltage series on the l0 = 53 1/3 annulus ({buckle_runs.stamp()}), command "
        f"`{buckle_runs.command_line()}`: the reference is 3 kV at tau_n 0.18 (the disc's "
        "calibration, the same sheet), each voltage's tau_n from tau_n = 0.18 (V/3)^2 "
        "(D_ref/D)^3 (D on the axis), kappa 0.6, rho_g 3.6e-4, the coarse mesh "
        f"({s['dofs']} DoFs); an unstable state is left along its most unstable mode. Wall time "
        f"{elapsed:.0f} s on {args.ranks} ranks for the whole run.",
        "",
        "| V (kV) | tau_n | D on the axis | switches | Pi | central deflection | ripples (full "
        "circle) | wavelength | index | smallest eigenvalue |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for v in s["voltage_series"]:
        r = v["solution"]
        lines.append(
            f"| {v['voltage']:g} | {v['tau_n']:.5g} | {v['thickness']:.6f} | "
            f"{v.get('switches', 0)} | {r['energy']:.7g} | {r['central_deflection']:.5g} | "
            f"{cell(None if r.get('ripples') is None else r['ripples'] * sectors(), 'g')} | "
            f"{cell(r.get('wavelength'), '.1f')} | "
            f"{cell(r.get('index'), 'd')} | {cell((r.get('eigenvalues') or [None])[0], '.3g')} |")
    buckle_runs.write_report(os.path.join(buckle_runs.RESULTS, "annulus_voltages.md"),
                             "\n".join(lines) + "\n")
    subprocess.run([sys.executable, os.path.join(ROOT, "postprocess", "voltage_series.py"),
                    os.path.join(ROOT, output), "--output",
                    os.path.join(buckle_runs.RESULTS, "annulus_voltages.png")], check=True)


if __name__ == "__main__":
    main()
