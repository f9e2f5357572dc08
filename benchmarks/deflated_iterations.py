#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-2.1-or-later
"""Time per deflated Newton iteration on the l0 = 53 1/3 annulus and on the strip.

For each executable given (e.g. a build before a change and one after, run in one
go, each from a private copy) and each case, runs the case's prm file with a
short, deterministic deflation sweep: only the initial shift alpha = 1 (the sweep
stops at its first failed solve), at most --iterations deflated Newton iterations
per solve, no starts from unstable modes or branches, no stability analysis, on
the coarse mesh only (Global refinements = 0: the search mesh). Reads the
deflated solves from each run's summary.json and writes a Markdown table to
benchmarks/results/deflated_iterations.md: solves, deflated Newton iterations,
their wall time and the time per iteration, with the mean Newton step's split
(linear solve and evaluations) taken from the log. Logs in
benchmarks/results/deflated_iterations-CASE-LABEL.log.

    python3 benchmarks/deflated_iterations.py --executables OLD/buckle build/buckle
        [--labels before after] [--cases annulus-l0-53 strip] [--ranks 2] [--iterations 20]
        [--variants "NAME:Section/entry=value;..." ...] [--reuse] [--output FILE.md]

--variants runs each case with each executable once per variant: its entries
set (e.g. "lu:Linear solver/Direct solver=Amesos_Mumps" or
"reuse0.5:Deflation/Jacobian reuse=0.5"), its name appended to the label;
without it the prm file as it is. --reuse tabulates the logs and summaries an
earlier run kept (same labels).
"""
import argparse
import os
import re
import time

import buckle_runs

CASES = {
    "annulus-l0-53": "prm/paper/annulus-l0-53.prm",
    "strip": "prm/paper/strip.prm",
}

SWEEP = """
subsection Discretisation
  set Global refinements = 0
end
subsection Stability
  set Enabled = false
end
subsection Deflation
  set Enabled                   = true
  set Minimum shift             = 1
  set Initial shift             = 1
  set Maximum iterations        = {iterations}
  set Start from unstable modes = 0
  set Start from branches       = false
  set Time limit                = 0
  set Log iterations            = true
end
"""


def run(case, label, executable, ranks, iterations, reuse, settings=()):
    output = f"output/deflated-{case}-{label}"
    text = (f"include {os.path.join(buckle_runs.ROOT, CASES[case])}\n"
            f"set Output directory = {output}\n" + buckle_runs.NO_SELECTION
            + SWEEP.format(iterations=iterations))
    text += buckle_runs.overrides(settings)
    log_path = os.path.join(buckle_runs.RESULTS, f"deflated_iterations-{case}-{label}.log")
    if reuse and os.path.exists(log_path):
        with open(log_path) as f:
            status, log, elapsed = 0, f.read(), 0.0
    else:
        status, log, elapsed = buckle_runs.run(text, ranks, executable, log_path,
                                               output_directory=output)
    s = buckle_runs.read_summary(output)
    if status != 0 or not buckle_runs.completed(s):
        return {"failed": status, "elapsed": elapsed}
    solves = [d for d in buckle_runs.deflated_solves(s) if not d.get("replayed")]
    its = sum(d["iterations"] for d in solves)
    seconds = sum(d["seconds"] for d in solves)
    # The deflated Newton steps' lines of the log, each right after its "deflated Newton"
    # line: "... 0.41 s (set-up a, solve b, assembly c, line search d in n)" (a build
    # before the split does not log them).
    split = re.findall(r"^\s+deflated Newton .*\n\s+Newton.* s \(set-up ([0-9.]+), "
                       r"solve ([0-9.]+), assembly ([0-9.]+), line search ([0-9.]+) in (\d+)\)",
                       log, re.MULTILINE)
    # "deflation: alpha A, N iterations (K with an earlier Jacobian), ..." (modified Newton)
    kept = sum(int(k) for k in re.findall(r"deflation: alpha .*, \d+ iterations "
                                          r"\((\d+) with an earlier Jacobian\)", log))
    return {"solves": len(solves), "iterations": its, "seconds": seconds,
            "wall": s.get("wall_time"), "dofs": s.get("dofs"), "split": split, "kept": kept,
            "outcomes": ", ".join(d.get("outcome", "") for d in solves)}


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    buckle_runs.add_executable_arguments(parser)
    parser.add_argument("--cases", nargs="+", default=list(CASES))
    parser.add_argument("--ranks", type=int, default=2)
    parser.add_argument("--iterations", type=int, default=20)
    parser.add_argument("--variants", nargs="+", default=[":"],
                        help='"NAME:Section/entry=value;..." (default: the prm file as it is)')
    parser.add_argument("--reuse", action="store_true",
                        help="tabulate the kept logs and summaries of an earlier run")
    parser.add_argument("--output", default=os.path.join(buckle_runs.RESULTS,
                                                         "deflated_iterations.md"))
    args = parser.parse_args()
    labels, copies = buckle_runs.labelled_copies(parser, args)
    rows = []
    for case in args.cases:
        for label, executable in zip(labels, copies):
            for variant in args.variants:
                suffix, _, entries = variant.partition(":")
                name = f"{label}-{suffix}" if suffix else label
                settings = [e for e in entries.split(";") if e]
                print(f"running {case} with {name} ...", flush=True)
                rows.append((case, name, run(case, name, executable, args.ranks, args.iterations,
                                             args.reuse, settings)))

    lines = [
        f"Deflated Newton iterations on {buckle_runs.machine()}, {args.ranks} rank(s), "
        f"{time.strftime('%Y-%m-%d')}, command `{buckle_runs.command_line()}` "
        f"({buckle_runs.named_executables(labels, args.executables)}).",
        "",
        "| case | build | DoFs (search mesh) | deflated solves | deflated Newton its "
        "| their time [s] | s per deflated iteration | of which with an earlier Jacobian "
        "| mean split per step: set-up / solve / assembly / line search [s] (line-search "
        "evaluations) | outcome | run wall time [s] |",
        "|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for case, label, r in rows:
        if "failed" in r:
            lines.append(f"| {case} | {label} | failed (status {r['failed']}) | | | | | | | | "
                         f"{r['elapsed']:.1f} |")
            continue
        per = r["seconds"] / r["iterations"] if r["iterations"] else float("nan")
        split = ""
        if r["split"]:
            n = len(r["split"])
            means = [sum(float(s[k]) for s in r["split"]) / n for k in range(4)]
            evals = sum(int(s[4]) for s in r["split"])
            split = " / ".join(f"{m:.3f}" for m in means) + f" ({evals} in {n} steps)"
        lines.append(f"| {case} | {label} | {r['dofs']} | {r['solves']} | {r['iterations']} "
                     f"| {r['seconds']:.1f} | {per:.3f} | {r['kept']} | {split} | {r['outcomes']} "
                     f"| {r['wall']:.1f} |")
    lines.append("")
    lines.append("The split is the mean over the deflated Newton steps (a build that does not log "
                 "it: empty); set-up is the factorisation (or AMG set-up) of the step's Jacobian.")
    buckle_runs.write_report(args.output, "\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
