#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-2.1-or-later
"""Where the time of a Newton step goes, on the default disc and on the 8x problem.

Runs prm/disc-nested.prm (the load path on the coarse mesh, then Newton at full
load on the mesh refined once: 99,162 DoFs; with --refinements 2 also twice:
the 8x problem, 702,800 DoFs) with each executable given (e.g. a build before a
change and one after, in one go, each from a private copy) and each linear
solver, and splits the Newton steps on the final mesh from the log's lines:
set-up (AMG hierarchy or numeric factorisation), solve (Krylov iterations or
substitutions), assembly (the Jacobian at the new state) and line search (its
other evaluations). A build that logs only "(solve S, assembly A x N)" gets its
set-up counted in the solve and its line search as the evaluations beyond the
first. The last column is a step's cost in assemblies (mean step over mean
assembly). The stability analysis is off unless --stability (then its time
is a column). Markdown table to benchmarks/results/newton_steps.md, logs in
benchmarks/results/newton_steps-LABEL-SOLVER-rN.log.

    python3 benchmarks/newton_steps.py --executables OLD/buckle build/buckle
        --labels before after [--solvers direct iterative] [--refinements 1 2]
        [--ranks 2] [--direct-up-to 1] [--stability] [--output FILE.md]
"""
import argparse
import os
import re
import time

import buckle_runs

PRM = os.path.join(buckle_runs.ROOT, "prm", "disc-nested.prm")
NEW = re.compile(r"^\s+Newton\s+\d+ .* ([0-9.]+) s \(set-up ([0-9.]+), solve ([0-9.]+), "
                 r"assembly ([0-9.]+), line search ([0-9.]+) in (\d+)\)$", re.MULTILINE)
OLD = re.compile(r"^\s+Newton\s+\d+ .* ([0-9.]+) s \(solve ([0-9.]+), assembly ([0-9.]+) x "
                 r"(\d+)\)$", re.MULTILINE)


def final_mesh_lines(log, refinements):
    """The part of @p log after the final mesh's header."""
    marker = f"Newton at full load on mesh level {refinements}:"
    return log.split(marker, 1)[1] if marker in log else ""


def split(text):
    """[(step, set-up, solve, assembly, line search, evaluations)] of the Newton lines."""
    steps = [tuple(float(v) for v in m) for m in NEW.findall(text)]
    if steps:
        return steps
    # step, solve with set-up, assembly per evaluation, evaluations
    return [(t, 0.0, s, a, a * (n - 1), n - 1) for t, s, a, n in
            ((float(t), float(s), float(a), int(n)) for t, s, a, n in OLD.findall(text))]


def run(label, executable, solver, refinements, ranks, stability):
    output = f"output/newton-steps-{label}-{solver}-r{refinements}"
    # The prm file without its 'Type' (a build before 'automatic' would reject it).
    with open(PRM) as f:
        base = re.sub(r"^\s*set Type\s*=.*$", "", f.read(), flags=re.MULTILINE)
    text = (base + f"set Output directory = {output}\n"
            f"subsection Linear solver\n  set Type = {solver}\nend\n"
            f"subsection Discretisation\n  set Global refinements = {refinements}\nend\n"
            f"subsection Stability\n  set Enabled = {'true' if stability else 'false'}\nend\n")
    log_path = os.path.join(buckle_runs.RESULTS,
                            f"newton_steps-{label}-{solver}-r{refinements}.log")
    status, log, elapsed = buckle_runs.run(text, ranks, executable, log_path,
                                           output_directory=output)
    s = buckle_runs.read_summary(output)
    if status != 0 or not buckle_runs.completed(s):
        return {"failed": status, "elapsed": elapsed}
    analyses = re.findall(r"stability: .*, ([0-9.]+) s$", log, re.MULTILINE)
    return {"dofs": s.get("dofs"), "wall": s.get("wall_time"),
            "steps": split(final_mesh_lines(log, refinements)),
            "stability": sum(float(t) for t in analyses)}


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    buckle_runs.add_executable_arguments(parser)
    parser.add_argument("--solvers", nargs="+", default=["direct", "iterative"])
    parser.add_argument("--refinements", type=int, nargs="+", default=[1, 2])
    parser.add_argument("--direct-up-to", type=int, default=1,
                        help="the direct solver only up to this many refinements (memory)")
    parser.add_argument("--ranks", type=int, default=2)
    parser.add_argument("--stability", action="store_true",
                        help="keep the stability analysis of the solution (its time is reported)")
    parser.add_argument("--output", default=os.path.join(buckle_runs.RESULTS,
                                                         "newton_steps.md"))
    args = parser.parse_args()
    labels, copies = buckle_runs.labelled_copies(parser, args)
    rows = []
    for refinements in args.refinements:
        for solver in args.solvers:
            if solver == "direct" and refinements > args.direct_up_to:
                continue
            for label, executable in zip(labels, copies):
                print(f"running {label}, {solver}, {refinements} refinement(s) ...", flush=True)
                rows.append((label, solver, refinements,
                             run(label, executable, solver, refinements, args.ranks,
                                 args.stability)))

    lines = [
        f"Newton steps on the final mesh of `prm/disc-nested.prm`, {buckle_runs.machine()}, "
        f"{args.ranks} rank(s), {time.strftime('%Y-%m-%d')}, command "
        f"`{buckle_runs.command_line()}` "
        f"({buckle_runs.named_executables(labels, args.executables)}).",
        "",
        "| build | solver | refinements | DoFs | steps | mean step [s] | set-up [s] | solve [s] "
        "| assembly [s] | line search [s] (evaluations) | step / assembly | stability [s] "
        "| run wall time [s] |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for label, solver, refinements, r in rows:
        if "failed" in r or not r["steps"]:
            lines.append(f"| {label} | {solver} | {refinements} | failed | | | | | | | | | "
                         f"{r.get('elapsed', 0):.1f} |")
            continue
        n = len(r["steps"])
        mean = [sum(s[k] for s in r["steps"]) / n for k in range(5)]
        evaluations = int(sum(s[5] for s in r["steps"]))
        lines.append(
            f"| {label} | {solver} | {refinements} | {r['dofs']} | {n} | {mean[0]:.2f} "
            f"| {mean[1]:.2f} | {mean[2]:.2f} | {mean[3]:.2f} | {mean[4]:.2f} ({evaluations}) "
            f"| {mean[0] / mean[3]:.1f} | {r['stability']:.1f} | {r['wall']:.1f} |")
    buckle_runs.write_report(args.output, "\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
