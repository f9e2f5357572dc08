#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-2.1-or-later
"""'Linear solver/Type = automatic' on an unstable state: the iterative solver's worst case.

The annulus of prm/paper/annulus-l0-20.prm at its common load, refined once (488,118
DoFs), as a user would run it without the wavenumber selection: its first solution is
the axisymmetric state, unstable with an index of about 25 (the stability analysis
reports it), whose displacement block is indefinite and which the AMG does not
approximate. A deflation sweep would start from it (and its deflated solves meet the
same states); the runs stop after the first solution and its stability analysis. Runs, in one go from a private copy of the executable:

  automatic     today's choice (FGMRES, and the direct solver once a Newton step needs
                more than 'Automatic iteration limit' iterations);
  no limit      the same with the limit at 'Maximum iterations' (1000), i.e. the choice as
                it was before the limit (given --no-limit-timeout seconds);
  direct        'Type = direct' throughout;
  matrix-free   'Type = matrix-free' (FGMRES + geometric multigrid; the direct solver
                past the same limit).

Reports each run's FGMRES iterations and seconds per Newton step on the fine mesh, where
the direct solver took over, the time to the first solution, the whole run and the peak
memory per rank. Table to benchmarks/results/automatic_choice.md, logs beside it.

    python3 benchmarks/automatic_choice.py [--ranks 2] [--no-limit-timeout 600]
        [--skip-no-limit] [--variants automatic direct matrix-free ...]
"""
import argparse
import os
import re

import buckle_runs

PRM = os.path.join(buckle_runs.ROOT, "prm", "paper", "annulus-l0-20.prm")
VARIANTS = {
    "automatic": "  set Type = automatic\n",
    "no limit": "  set Type = automatic\n  set Automatic iteration limit = 1000\n",
    "direct": "  set Type = direct\n",
    "matrix-free": "  set Type = matrix-free\n",
}
STEP = re.compile(r"^\s+Newton\s+(\d+) .*linear its\s+(\d+).* ([0-9.]+) s \(set-up",
                  re.MULTILINE)


def run(executable, label, ranks, timeout):
    tag = label.replace(" ", "_")
    output = f"output/automatic-choice-{tag}"
    with open(PRM) as f:
        text = f.read()
    text += (buckle_runs.NO_SELECTION + f"set Output directory = {output}\n"
             "subsection Discretisation\n  set Global refinements = 1\nend\n"
             "subsection Deflation\n  set Enabled = false\nend\n"
             "subsection Linear solver\n" + VARIANTS[label] + "end\n")
    log_path = os.path.join(buckle_runs.RESULTS, f"automatic_choice-{tag}.log")
    status, log, elapsed = buckle_runs.run(text, ranks, executable, log_path, timeout=timeout,
                                           output_directory=output)
    marker = "Newton at full load on mesh level 1:"
    fine = log.split(marker, 1)[1] if marker in log else ""
    first = fine.split("converged", 1)[0] if "converged" in fine else fine
    steps = [(int(its), float(sec)) for _, its, sec in STEP.findall(first)]
    fallback = re.search(r"linear solver: (FGMRES did not converge in \d+ iterations)", log)
    index = re.search(r"index (\d+)", log)
    s = buckle_runs.read_summary(output)
    return {"status": status, "elapsed": elapsed, "steps": steps,
            "fallback": fallback.group(1) if fallback else "",
            "memory": s.get("peak_memory_per_rank_mib") if s else None,
            "dofs": buckle_runs.final_mesh(s).get("dofs") if s else None,
            "index": index.group(1) if index else ""}


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--ranks", type=int, default=2)
    parser.add_argument("--no-limit-timeout", type=float, default=600)
    parser.add_argument("--skip-no-limit", action="store_true")
    parser.add_argument("--variants", nargs="+", choices=list(VARIANTS), default=list(VARIANTS))
    parser.add_argument("--output", default=os.path.join(buckle_runs.RESULTS,
                                                         "automatic_choice.md"))
    args = parser.parse_args()
    executable = buckle_runs.private_copy()
    rows = []
    for label in args.variants:
        if label == "no limit" and args.skip_no_limit:
            continue
        print(f"running {label} ...", flush=True)
        timeout = args.no_limit_timeout if label == "no limit" else None
        rows.append((label, run(executable, label, args.ranks, timeout)))

    lines = [f"Measured {buckle_runs.stamp()}, {args.ranks} rank(s), command "
             f"`{buckle_runs.command_line()}`.", "",
             "`prm/paper/annulus-l0-20.prm` with Global refinements 1, no wavenumber "
             "selection and no deflation sweep: the first solution's Newton steps on the "
             "fine mesh (the axisymmetric state) and its index.", "",
             "| Linear solver | DoFs | Newton steps: FGMRES iterations (s) | switch to the "
             "direct solver | index | run status | run wall time [s] "
             "| peak memory per rank [MiB] |",
             "|---|---|---|---|---|---|---|---|"]
    for label, r in rows:
        steps = ", ".join(f"{its} ({sec:.0f})" for its, sec in r["steps"])
        status = "timed out" if r["status"] == "timeout" else str(r["status"])
        memory = f"{r['memory']:.0f}" if r["memory"] else ""
        lines.append(f"| {label} | {r['dofs'] or ''} | {steps} | {r['fallback']} "
                     f"| {r['index']} | {status} | {r['elapsed']:.0f} | {memory} |")
    buckle_runs.write_report(args.output, "\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
