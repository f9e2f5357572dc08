#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-2.1-or-later
"""Benchmark prm/disc.prm with each linear solver and back end on 1 and 2 MPI ranks.

Runs Release builds (build/buckle and, if it exists, build-petsc/buckle, or the
--executables given), all in one go, each from a private copy, parses the run
summaries and writes a Markdown table to benchmarks/results/disc_solvers.md (and
stdout). Solver 'default' runs the prm file as it is (prm/disc.prm: 'automatic',
which chooses per mesh); 'direct', 'iterative' and 'automatic' override
'Linear solver/Type'. Columns: DoFs, Newton iterations, wall time, the speed-up
from 1 rank, the stability analysis's time (part of the wall time), peak memory,
energy, central deflection, and for the Newton steps on the final mesh (the
first solution's last mesh) the solver chosen there, the linear iterations per
step, the mean wall time of a step, its split (set-up: AMG hierarchy or
factorisation; solve: Krylov iterations or substitutions; assembly: the
Jacobian at the new state; line search: its other evaluations) and how many
Jacobian assemblies a step costs (step over assembly). Each run's log is kept
in benchmarks/results/disc_solvers-SOLVER-npRANKS[-build-petsc].log.

    python3 benchmarks/disc_solvers.py [--prm prm/disc.prm] [--ranks 1 2] [--repeat 1]
        [--solvers default direct iterative] [--executables build/buckle build-petsc/buckle]
        [--output FILE.md] [--set "Disc/Element size in active region=20" ...] [--tag NAME]

--set overrides entries of the prm file (subsection path/entry=value), and
--tag then names the variant in the log names. --repeat N runs each case N
times and reports the fastest (all its wall times in an extra column).
"""
import argparse
import os
import re
import time

import buckle_runs


def run(prm, solver, ranks, executable, tag, settings):
    output = f"output/benchmark-{solver}-np{ranks}{tag}"
    text = f"include {os.path.abspath(prm)}\nset Output directory = {output}\n"
    if solver != "default":
        text += f"subsection Linear solver\n  set Type = {solver}\nend\n"
    text += buckle_runs.overrides(settings)
    log_path = os.path.join(buckle_runs.RESULTS, f"disc_solvers-{solver}-np{ranks}{tag}.log")
    status, log, elapsed = buckle_runs.run(text, ranks, executable, log_path,
                                           output_directory=output)
    if status != 0:
        return {"failed": status, "elapsed": elapsed}
    s = buckle_runs.read_summary(output)
    if not buckle_runs.completed(s):
        return {"failed": "no summary.json" if s is None else s["exit_reason"],
                "elapsed": elapsed}
    result = buckle_runs.results(s)
    mesh = buckle_runs.final_mesh(s)
    result["steps"] = buckle_runs.newton_steps(mesh)
    result["split"] = buckle_runs.step_split(mesh)
    result["final_solver"] = mesh.get("linear_solver", "")
    result["fallback"] = mesh.get("solver_fallback", "")
    stability = re.findall(r"stability: .*, ([0-9.]+) s$", log, re.MULTILINE)
    result["stability"] = sum(float(t) for t in stability)
    return result


def step_columns(r):
    """Linear its per step (min-max), mean step [s], mean split, mean step / mean assembly."""
    steps, split = r["steps"], r["split"]
    if not steps:
        return "", "", "", ""
    its = [s[0] for s in steps]
    step = sum(s[1] for s in steps) / len(steps)
    parts = [sum(s[k] for s in split) / len(split) for k in range(4)]
    ratio = f"{step / parts[2]:.1f}" if parts[2] > 0 else ""
    return (f"{min(its)}-{max(its)}", f"{step:.2f}", " / ".join(f"{p:.2f}" for p in parts),
            ratio)


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--prm", default=os.path.join(buckle_runs.ROOT, "prm", "disc.prm"))
    parser.add_argument("--ranks", type=int, nargs="+", default=[1, 2])
    parser.add_argument("--solvers", nargs="+", default=["default", "direct", "iterative"])
    petsc = os.path.join(buckle_runs.ROOT, "build-petsc", "buckle")
    parser.add_argument("--executables", nargs="+",
                        default=[buckle_runs.EXECUTABLE] + ([petsc] if os.path.exists(petsc)
                                                             else []))
    parser.add_argument("--output", default=os.path.join(buckle_runs.RESULTS,
                                                         "disc_solvers.md"))
    parser.add_argument("--set", dest="settings", nargs="*", default=[])
    parser.add_argument("--tag", default="")
    parser.add_argument("--repeat", type=int, default=1,
                        help="run each case this many times, one after the other, and report "
                             "the fastest (for a machine whose speed varies)")
    args = parser.parse_args()

    rows = []
    for executable in args.executables:
        build = os.path.basename(os.path.dirname(os.path.abspath(executable)))
        tag = args.tag + ("" if build == "build" else "-" + build)
        copy = buckle_runs.private_copy(executable)
        for solver in args.solvers:
            for ranks in args.ranks:
                print(f"running {build}, {solver} on {ranks} rank(s) ...", flush=True)
                runs = [run(args.prm, solver, ranks, copy, tag, args.settings)
                        for _ in range(args.repeat)]
                done = [r for r in runs if "failed" not in r]
                best = min(done, key=lambda r: r["wall"]) if done else runs[0]
                if args.repeat > 1 and done:
                    best["walls"] = sorted(r["wall"] for r in done)
                rows.append((build, solver, ranks, best))

    lines = [
        f"Benchmark of `{os.path.relpath(args.prm, buckle_runs.ROOT)}` on "
        f"{buckle_runs.machine()}, {time.strftime('%Y-%m-%d')}, command "
        f"`{buckle_runs.command_line()}`.",
        "",
    ] + ([f"Each case ran {args.repeat} times; the row is its fastest run (all wall times "
          "in the last column; the log kept is the last run's).", ""]
         if args.repeat > 1 else []) + [
        "| build | solver | ranks | DoFs | Newton its (all / final mesh) | wall time [s] "
        "| speed-up from 1 rank | of which stability [s] | peak memory per rank [MiB] "
        "| energy Pi | central deflection | final mesh: solver | linear its per step "
        "| s per Newton step | split: set-up / solve / assembly / line search [s] "
        "| step / assembly |" + (" wall times of the runs [s] |" if args.repeat > 1 else ""),
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"
        + ("---|" if args.repeat > 1 else ""),
    ]
    one_rank = {(b, s): r["wall"] for b, s, n, r in rows if n == 1 and "failed" not in r}
    for build, solver, ranks, r in rows:
        if "failed" in r:
            lines.append(f"| {build} | {solver} | {ranks} | failed (status {r['failed']}) "
                         f"| | {r['elapsed']:.1f} | | | | | | | | | | |")
            continue
        its, step, split, ratio = step_columns(r)
        base = one_rank.get((build, solver))
        speedup = f"{base / r['wall']:.2f}x" if base and ranks > 1 else ""
        chosen = r["final_solver"] + (f" (fell back: {r['fallback']})" if r["fallback"] else "")
        lines.append(
            f"| {build} | {solver} | {ranks} | {r['dofs']} | {r['newton']} / {r['newton_fine']} "
            f"| {r['wall']:.1f} | {speedup} | {r['stability']:.1f} | {r['memory']:.0f} "
            f"| {r['energy']:.9f} | {r['deflection']:.5f} | {chosen} | {its} | {step} "
            f"| {split} | {ratio} |"
            + (" " + ", ".join(f"{w:.1f}" for w in r.get("walls", [])) + " |"
               if args.repeat > 1 else ""))
    buckle_runs.write_report(args.output, "\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
