#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-2.1-or-later
"""Where the iterative solver's growth of FGMRES iterations under refinement comes from.

Runs prm/disc-nested.prm (the paper's disc: the load path on the coarse mesh with the
direct solver, then Newton at full load on the mesh refined N times), and the tests'
small disc (diameter 60, thickness 1, element sizes 4 to 8 times the
thickness, one element layer) likewise, with 'Type = iterative' and
each variant of the block preconditioner [[A, B^T], [0, S]]^-1:

  AMG / mass     today's: one AMG cycle for A, -mu M_p^-1 for S;
  exact A / mass A^-1 exact (inner CG with the AMG to 1e-8), S as today;
  AMG / exact S  A by the AMG cycle, S = -B A^-1 B^T exact (inner FGMRES, A by CG to 1e-10);
  exact / exact  both exact (FGMRES must then converge in about 2 iterations).

Every run solves each Newton step to the same fixed relative tolerance (no adaptive
forcing), so its FGMRES counts are comparable across variants and refinements. The
exact Schur complement costs an inner solve of A per application (hours on the paper's
disc) and is run on the small disc only, at --exact-schur-refinements, each run given
--exact-schur-timeout seconds (a run that times out reports the Newton steps its log
shows). Table to benchmarks/results/solver_diagnosis.md
(FGMRES iterations of each Newton step on the final mesh, their mean, and the growth of
the mean per refinement), logs beside it. --reuse takes a run's summary.json from its
output directory where a complete one is there (a run of the same code, interrupted
later).

    python3 benchmarks/solver_diagnosis.py [--refinements 1 2] [--tolerance 1e-6]
        [--ranks 2] [--reuse] [--exact-schur-refinements 1] [--exact-schur-timeout 1800]
"""
import argparse
import os
import re
import time

import buckle_runs

PRM = os.path.join(buckle_runs.ROOT, "prm", "disc-nested.prm")
SMALL_DISC = """set Scene = disc
subsection Loads
  set Gravity             = 0.01
  set Normal traction     = 0.1
  set Fringing strength   = 0.6
  set Fringe width        = 4
end
subsection Disc
  set Diameter                      = 60
  set Electrode diameter            = 24
  set Element size in active region = 4
  set Element size at clamp         = 8
  set Elements across fringe band   = 2
  set Layers through thickness      = 1
end
subsection Discretisation
  set Nested iteration = true
end
"""
CASES = {"paper disc": "prm/disc-nested.prm", "small disc": "small disc"}
VARIANTS = [("AMG / mass", "AMG cycle", "pressure mass"),
            ("exact A / mass", "inner CG", "pressure mass"),
            ("AMG / exact S", "AMG cycle", "exact"),
            ("exact / exact", "inner CG", "exact")]


def run(executable, case, label, block, schur, refinements, args):
    """(DoFs, [FGMRES iterations per Newton step], wall s) of one variant; None on failure."""
    tag = label.replace(" / ", "-").replace(" ", "_")
    if case == "small disc":
        tag = "small-" + tag
        base = SMALL_DISC
    else:
        with open(PRM) as f:
            base = re.sub(r"^\s*set Type\s*=.*$", "", f.read(), flags=re.MULTILINE)
    output = f"output/solver-diagnosis-{tag}-r{refinements}"
    tolerance, ranks = args.tolerance, args.ranks
    text = (base + f"set Output directory = {output}\n"
            "subsection Linear solver\n  set Type = iterative\n"
            f"  set Relative tolerance = {tolerance}\n"
            f"  set Displacement block solve = {block}\n  set Schur complement = {schur}\nend\n"
            "subsection Newton\n  set Adaptive linear tolerance = false\nend\n"
            f"subsection Discretisation\n  set Global refinements = {refinements}\nend\n"
            "subsection Stability\n  set Enabled = false\nend\n")
    log_path = os.path.join(buckle_runs.RESULTS, f"solver_diagnosis-{tag}-r{refinements}.log")
    s = buckle_runs.read_summary(output) if args.reuse else None
    ended_path = log_path + ".ended"  # how an incomplete run ended, and its wall time
    if s and buckle_runs.completed(s):
        elapsed = s.get("wall_time", 0.0)
    else:
        if args.reuse and os.path.exists(ended_path):
            with open(log_path) as f:
                log = f.read()
            with open(ended_path) as f:
                status, elapsed = f.read().split()
            elapsed = float(elapsed)
        else:
            timeout = args.exact_schur_timeout if schur == "exact" else None
            status, log, elapsed = buckle_runs.run(text, ranks, executable, log_path,
                                                   timeout=timeout, output_directory=output)
            s = buckle_runs.read_summary(output)
            if status != 0 or not buckle_runs.completed(s):
                with open(ended_path, "w") as f:
                    f.write(f"{status} {elapsed:.0f}\n")
        if status != 0 or not buckle_runs.completed(s):
            # the Newton steps of the final mesh that the log shows before the end
            marker = f"Newton at full load on mesh level {refinements}:"
            fine = log.split(marker, 1)[1] if marker in log else ""
            its = [int(n) for n in re.findall(r"^\s+Newton\s+\d+ .*linear its\s+(\d+)", fine,
                                              re.MULTILINE)]
            return None, its, elapsed, "timed out" if status == "timeout" else f"status {status}"
    steps = buckle_runs.final_mesh_steps(s)
    return buckle_runs.final_mesh(s).get("dofs"), [st[0] for st in steps], elapsed, ""


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--refinements", type=int, nargs="+", default=[1, 2])
    parser.add_argument("--reuse", action="store_true")
    parser.add_argument("--exact-schur-refinements", type=int, nargs="+", default=[1])
    parser.add_argument("--exact-schur-timeout", type=float, default=1800,
                        help="seconds a run with the exact Schur complement may take")
    parser.add_argument("--tolerance", type=float, default=1e-6)
    parser.add_argument("--ranks", type=int, default=2)
    parser.add_argument("--output", default=os.path.join(buckle_runs.RESULTS,
                                                         "solver_diagnosis.md"))
    args = parser.parse_args()
    executable = buckle_runs.private_copy()
    results = {}
    for case in CASES:
        for label, block, schur in VARIANTS:
            if schur == "exact" and case != "small disc":
                continue
            for r in args.refinements:
                if schur == "exact" and r not in args.exact_schur_refinements:
                    continue
                print(f"running {case}, {label}, {r} refinement(s) ...", flush=True)
                results[case, label, r] = run(executable, case, label, block, schur, r, args)

    lines = [f"Measured {buckle_runs.stamp()}, {args.ranks} rank(s), command "
             f"`{buckle_runs.command_line()}`.", "",
             "FGMRES iterations of each Newton step on the final mesh (Type = iterative, "
             f"every step to a relative {args.tolerance:g}), with the block "
             "preconditioner's parts exact or not.", "",
             "| case | A^-1 / S^-1 | refinements | DoFs | iterations per Newton step | mean "
             "| growth of the mean per refinement | run wall time [s] |",
             "|---|---|---|---|---|---|---|---|"]
    for case in CASES:
        for label, _, _ in VARIANTS:
            previous = None
            for r in args.refinements:
                if (case, label, r) not in results:
                    continue
                dofs, its, wall, ended = results[case, label, r]
                mean = sum(its) / len(its) if its else float("nan")
                growth = f"{mean / previous:.2f}x" if previous and not ended else ""
                steps = " ".join(map(str, its)) + (f" ({ended})" if ended else "")
                lines.append(f"| {CASES[case]} | {label} | {r} | {dofs or ''} | {steps} "
                             f"| {mean:.1f} | {growth} | {wall:.0f} |")
                previous = None if ended else mean
    buckle_runs.write_report(args.output, "\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
