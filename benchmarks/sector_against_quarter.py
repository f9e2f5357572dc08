#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-2.1-or-later
"""The sector pi/18 against the quarter-domain search on the l0 = 53 1/3 annulus (issue 32).

Runs, in one go and with one private copy of the executable:

  quarter   the quarter-domain search of benchmarks/annulus_study.py for l0 = 53 1/3 at the
            common tau_n = 0.6176 (its default settings: the branches of the first three
            bifurcations, three unstable modes, the alpha schedule for 120 s, Global
            refinements 0);
  sector    prm/paper/annulus-l0-53-sector18.prm as a user types it (the same mesh sizes,
            Global refinements 0): deflated Newton along the sector's two most unstable modes.

and compares their 18-ripple states: the energy gain per full disc Pi_18 - Pi_axisymmetric
(each against its own axisymmetric state, the run's first solution; summary.json's
full_disc_factor turns each domain's Pi into the full disc's), the ripple amplitude (half the
range of u_z along r0 + l0/2), the index on each domain and the wall times. Writes

  benchmarks/results/sector_against_quarter.md    the table, stamped
  benchmarks/results/sector_against_quarter-{quarter,sector}.log

    python3 benchmarks/sector_against_quarter.py [--ranks 2] [--reuse-quarter]

--reuse-quarter reads the quarter's output/benchmark-study-53 instead of running it again.
"""
import argparse
import os
import time

import buckle_runs

RESULTS = buckle_runs.RESULTS


def quarter_search(ranks, executable):
    """The study's quarter run of width 53 (benchmarks/annulus_study.py's defaults)."""
    import annulus_study
    args = argparse.Namespace(modes=3, branches=3, time_limit=120, maximum_iterations=80,
                              locate_tolerance=1e-2, refinements=0, onset_factor=None,
                              ranks=ranks)
    start = time.time()
    annulus_study.run("53", args, executable)
    os.replace(os.path.join(RESULTS, "annulus_study-53.log"),
               os.path.join(RESULTS, "sector_against_quarter-quarter.log"))
    return time.time() - start, "output/benchmark-study-53"


def sector_run(ranks, executable):
    prm = os.path.join(buckle_runs.ROOT, "prm", "paper", "annulus-l0-53-sector18.prm")
    output = "output/benchmark-sector18"
    with open(prm) as f:
        text = f.read() + f"\nset Output directory = {output}\n"
    status, _, elapsed = buckle_runs.run(
        text, ranks, executable, os.path.join(RESULTS, "sector_against_quarter-sector.log"),
        output_directory=output)
    if status != 0:
        raise SystemExit(f"the sector run failed ({status})")
    return elapsed, output


def eighteen_ripples(output):
    """(gain per full disc, amplitude, index, Pi, the run's summary) of the lowest state with
    18 ripples around the full disc."""
    s = buckle_runs.read_summary(output)
    factor = s["full_disc_factor"]
    sols = buckle_runs.solutions_by_energy(s)
    first = next(x for x in sols if x["id"] == 0)
    # The full disc holds factor copies of the domain (4 quarters, 2k sectors), and as many
    # times its ripple count.
    best = min((x for x in sols if x.get("ripples") is not None
                and abs(x["ripples"] * factor - 18) < 0.01), key=lambda x: x["energy"])
    gain = factor * (best["energy"] - first["energy"])
    return gain, best.get("ripple_amplitude"), best.get("index"), best["energy"], s


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--ranks", type=int, default=2)
    parser.add_argument("--reuse-quarter", action="store_true")
    args = parser.parse_args()
    executable = buckle_runs.private_copy()
    if args.reuse_quarter:
        quarter_time, quarter_out = None, "output/benchmark-study-53"
    else:
        quarter_time, quarter_out = quarter_search(args.ranks, executable)
    sector_time, sector_out = sector_run(args.ranks, executable)
    q = eighteen_ripples(quarter_out)
    k = eighteen_ripples(sector_out)
    gap = abs(k[0] - q[0]) / abs(q[0])
    amp = abs(k[1] - q[1]) / abs(q[1])
    qt = q[4]["wall_time"] if quarter_time is None else quarter_time
    lines = [
        f"The sector pi/18 against the quarter-domain search, l0 = 53 1/3 annulus at tau_n = "
        f"0.6176, Global refinements 0 ({buckle_runs.stamp()}, {args.ranks} ranks; command "
        f"`{buckle_runs.command_line()}`). Gain: Pi of the 18-ripple state minus Pi of the "
        "axisymmetric state (each run's first solution), per full disc; amplitude: half the "
        "range of u_z along r0 + l0/2; index on the run's own domain.",
        "",
        "| domain | DoFs | Pi axisymmetric (full disc) | Pi 18 ripples (full disc) | gain | "
        "amplitude | index | wall [s] |",
        "|---|---|---|---|---|---|---|---|"]
    for name, r, t in (("quarter (search)", q, qt), ("sector pi/18", k, sector_time)):
        s = r[4]
        f = s["full_disc_factor"]
        first = next(x for x in s["solutions"] if x["id"] == 0)
        lines.append(f"| {name} | {s['dofs']} | {f * first['energy']:.4f} | {f * r[3]:.4f} | "
                     f"{r[0]:.3f} | {r[1]:.4f} | {r[2]} | {t:.1f} |")
    lines += ["",
              f"Gain within {100 * gap:.2f} % of the quarter's (at most 2 %: "
              f"{'yes' if gap <= 0.02 else 'NO'}); amplitude within {100 * amp:.2f} % "
              f"({'yes' if amp <= 0.02 else 'NO'}); both stable: "
              f"{'yes' if q[2] == 0 and k[2] == 0 else 'NO'}; sector time / quarter time "
              f"{sector_time / qt:.4f} (at most 0.1: {'yes' if sector_time <= 0.1 * qt else 'NO'})."]
    buckle_runs.write_report(os.path.join(RESULTS, "sector_against_quarter.md"),
                             "\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
