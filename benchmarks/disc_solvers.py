#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-2.1-or-later
"""Benchmark prm/disc.prm with each linear solver on 1 and 2 MPI ranks.

Runs the Release build (build/buckle, or --executable, e.g. build-petsc/buckle
for the PETSc back end), parses what the program prints and writes a Markdown
table to benchmarks/results/disc_solvers.md (and stdout): DoFs, Newton
iterations, wall time, peak memory, energy, central deflection, and for the
Newton steps on the final mesh (the solver of the row; the load path runs on
the coarse mesh with the direct solver) the linear iterations per step, the
mean wall time of a step and how many Jacobian assemblies it costs (a step's
time over the time of one residual-and-Jacobian evaluation). Each run's log is
kept in benchmarks/results/disc_solvers-SOLVER-npRANKS.log (with the back end
in the name when it is not Trilinos).

    python3 benchmarks/disc_solvers.py [--prm prm/disc.prm] [--ranks 1 2]
        [--solvers direct iterative] [--executable build/buckle] [--output FILE.md]
        [--set "Disc/Element size in active region=20" ...] [--tag NAME]

--set overrides entries of the prm file (subsection path/entry=value), and
--tag then names the variant in the log names.
"""
import argparse
import os
import time

import buckle_runs


def run(prm, solver, ranks, executable, tag, settings):
    output = f"output/benchmark-{solver}-np{ranks}{tag}"
    text = (f"include {os.path.abspath(prm)}\n"
            f"set Output directory = {output}\n"
            f"subsection Linear solver\n  set Type = {solver}\nend\n"
            + buckle_runs.overrides(settings))
    log_path = os.path.join(buckle_runs.RESULTS, f"disc_solvers-{solver}-np{ranks}{tag}.log")
    status, _, elapsed = buckle_runs.run(text, ranks, executable, log_path,
                                           output_directory=output)
    if status != 0:
        return {"failed": status, "elapsed": elapsed}
    s = buckle_runs.read_summary(output)
    if not buckle_runs.completed(s):
        return {"failed": "no summary.json" if s is None else s["exit_reason"],
                "elapsed": elapsed}
    result = buckle_runs.results(s)
    result["steps"] = buckle_runs.final_mesh_steps(s)
    return result


def step_columns(steps):
    """Linear its per step (min-max), mean step [s], mean step / mean assembly."""
    if not steps:
        return "", "", ""
    its = [s[0] for s in steps]
    step = sum(s[1] for s in steps) / len(steps)
    assembly = sum(s[3] for s in steps) / len(steps)
    ratio = f"{step / assembly:.1f}" if assembly > 0 else ""
    return f"{min(its)}-{max(its)}", f"{step:.2f}", ratio


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--prm", default=os.path.join(buckle_runs.ROOT, "prm", "disc.prm"))
    parser.add_argument("--ranks", type=int, nargs="+", default=[1, 2])
    parser.add_argument("--solvers", nargs="+", default=["direct", "iterative"])
    parser.add_argument("--executable", default=buckle_runs.EXECUTABLE)
    parser.add_argument("--output", default=os.path.join(buckle_runs.RESULTS,
                                                         "disc_solvers.md"))
    parser.add_argument("--set", dest="settings", nargs="*", default=[])
    parser.add_argument("--tag", default="")
    args = parser.parse_args()
    build = os.path.basename(os.path.dirname(os.path.abspath(args.executable)))
    tag = args.tag + ("" if build == "build" else "-" + build)

    rows = []
    for solver in args.solvers:
        for ranks in args.ranks:
            print(f"running {solver} on {ranks} rank(s) ...", flush=True)
            rows.append((solver, ranks, run(args.prm, solver, ranks, args.executable, tag, args.settings)))

    lines = [
        f"Benchmark of `{os.path.relpath(args.prm, buckle_runs.ROOT)}` on "
        f"{buckle_runs.machine()}, {time.strftime('%Y-%m-%d')}, command "
        f"`{buckle_runs.command_line()}`.",
        "",
        "| solver | ranks | DoFs | load steps | Newton its (all / final mesh) | wall time [s] "
        "| peak memory per rank [MiB] | energy Pi | central deflection "
        "| final mesh: linear its per step | s per Newton step | step / assembly |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for solver, ranks, r in rows:
        if "failed" in r:
            lines.append(f"| {solver} | {ranks} | failed (status {r['failed']}) "
                         f"| | | {r['elapsed']:.1f} | | | | | | |")
            continue
        its, step, ratio = step_columns(r["steps"])
        lines.append(
            f"| {r['solver'] or solver} | {ranks} | {r['dofs']} | {r['load_steps']} "
            f"| {r['newton']} / {r['newton_fine']} | {r['wall']:.1f} | {r['memory']:.0f} "
            f"| {r['energy']:.6f} | {r['deflection']:.5f} | {its} | {step} | {ratio} |")
    buckle_runs.write_report(args.output, "\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
