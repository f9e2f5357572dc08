#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-2.1-or-later
"""Where the iterative solver's growth of FGMRES iterations under refinement comes from.

Runs prm/disc-nested.prm (the load path on the coarse mesh with the direct solver, then
Newton at full load on the mesh refined N times) with 'Type = iterative' and each variant
of the block preconditioner [[A, B^T], [0, S]]^-1:

  AMG / mass     today's: one AMG cycle for A, -mu M_p^-1 for S;
  exact A / mass A^-1 exact (inner CG with the AMG to 1e-8), S as today;
  AMG / exact S  A by the AMG cycle, S = -B A^-1 B^T exact (inner FGMRES, A by CG to 1e-10);
  exact / exact  both exact (FGMRES must then converge in about 2 iterations).

Every run solves each Newton step to the same fixed relative tolerance (no adaptive
forcing), so its FGMRES counts are comparable across variants and refinements. The
exact Schur complement costs an inner solve of A per application and is run only up to
--exact-schur-up-to refinements. Table to benchmarks/results/solver_diagnosis.md
(FGMRES iterations of each Newton step on the final mesh, their mean, and the growth of
the mean per refinement), logs beside it.

    python3 benchmarks/solver_diagnosis.py [--refinements 1 2] [--exact-schur-up-to 1]
        [--tolerance 1e-6] [--ranks 2]
"""
import argparse
import os
import re
import time

import buckle_runs

PRM = os.path.join(buckle_runs.ROOT, "prm", "disc-nested.prm")
VARIANTS = [("AMG / mass", "AMG cycle", "pressure mass"),
            ("exact A / mass", "inner CG", "pressure mass"),
            ("AMG / exact S", "AMG cycle", "exact"),
            ("exact / exact", "inner CG", "exact")]


def run(executable, label, block, schur, refinements, tolerance, ranks):
    """(DoFs, [FGMRES iterations per Newton step], wall s) of one variant; None on failure."""
    tag = label.replace(" / ", "-").replace(" ", "_")
    output = f"output/solver-diagnosis-{tag}-r{refinements}"
    with open(PRM) as f:
        base = re.sub(r"^\s*set Type\s*=.*$", "", f.read(), flags=re.MULTILINE)
    text = (base + f"set Output directory = {output}\n"
            "subsection Linear solver\n  set Type = iterative\n"
            f"  set Relative tolerance = {tolerance}\n"
            f"  set Displacement block solve = {block}\n  set Schur complement = {schur}\nend\n"
            "subsection Newton\n  set Adaptive linear tolerance = false\nend\n"
            f"subsection Discretisation\n  set Global refinements = {refinements}\nend\n"
            "subsection Stability\n  set Enabled = false\nend\n")
    log_path = os.path.join(buckle_runs.RESULTS, f"solver_diagnosis-{tag}-r{refinements}.log")
    status, _, elapsed = buckle_runs.run(text, ranks, executable, log_path,
                                         output_directory=output)
    s = buckle_runs.read_summary(output)
    if status != 0 or not buckle_runs.completed(s):
        return None
    steps = buckle_runs.final_mesh_steps(s)
    return buckle_runs.final_mesh(s).get("dofs"), [st[0] for st in steps], elapsed


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--refinements", type=int, nargs="+", default=[1, 2])
    parser.add_argument("--exact-schur-up-to", type=int, default=1)
    parser.add_argument("--tolerance", type=float, default=1e-6)
    parser.add_argument("--ranks", type=int, default=2)
    parser.add_argument("--output", default=os.path.join(buckle_runs.RESULTS,
                                                         "solver_diagnosis.md"))
    args = parser.parse_args()
    executable = buckle_runs.private_copy()
    results = {}
    for label, block, schur in VARIANTS:
        for r in args.refinements:
            if schur == "exact" and r > args.exact_schur_up_to:
                continue
            print(f"running {label}, {r} refinement(s) ...", flush=True)
            results[label, r] = run(executable, label, block, schur, r, args.tolerance,
                                    args.ranks)

    lines = [f"Measured {buckle_runs.stamp()}, {args.ranks} rank(s), command "
             f"`{buckle_runs.command_line()}`.", "",
             f"FGMRES iterations of each Newton step on the final mesh of "
             f"`prm/disc-nested.prm` (Type = iterative, every step to a relative "
             f"{args.tolerance:g}), with the block preconditioner's parts exact or not.", "",
             "| A^-1 / S^-1 | refinements | DoFs | iterations per Newton step | mean "
             "| growth of the mean per refinement | run wall time [s] |",
             "|---|---|---|---|---|---|---|"]
    for label, _, _ in VARIANTS:
        previous = None
        for r in args.refinements:
            if (label, r) not in results:
                continue
            result = results[label, r]
            if result is None:
                lines.append(f"| {label} | {r} | failed | | | | |")
                previous = None
                continue
            dofs, its, wall = result
            mean = sum(its) / len(its) if its else float("nan")
            growth = f"{mean / previous:.2f}x" if previous else ""
            lines.append(f"| {label} | {r} | {dofs} | {' '.join(map(str, its))} | {mean:.1f} "
                         f"| {growth} | {wall:.0f} |")
            previous = mean
    buckle_runs.write_report(args.output, "\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
