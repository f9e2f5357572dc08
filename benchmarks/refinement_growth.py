#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-2.1-or-later
"""How the iterative solver's cost grows with one global refinement of prm/disc.prm.

Runs prm/disc.prm with two global refinements and the iterative solver (the
8x larger problem, ~7e5 DoFs) with each given executable (build/buckle for
the Trilinos back end, build-petsc/buckle for PETSc), and --set overrides if
any. Nested iteration solves on mesh level 1 (the default resolution) before
level 2, so one run gives both meshes' Newton steps. Writes a Markdown table
to benchmarks/results/refinement_growth.md (and stdout): per mesh level the
DoFs, the FGMRES iterations per Newton step, the mean step and assembly
times; then the growth of the worst iteration count and of the mean step
time from level 1 to level 2, the peak memory per rank, the wall time and
the energy, all read from the run summary the program writes
(output/refinement-growth-BUILD[TAG]/summary.json). Each run's log is kept as
benchmarks/results/refinement_growth-BUILD[TAG].log.

    python3 benchmarks/refinement_growth.py [--executables build/buckle build-petsc/buckle]
        [--ranks 2] [--set "Linear solver/AMG smoother=Chebyshev" ...] [--tag NAME]
"""
import argparse
import os
import time

import buckle_runs


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--executables", nargs="+", default=[buckle_runs.EXECUTABLE])
    parser.add_argument("--ranks", type=int, default=2)
    parser.add_argument("--set", dest="settings", nargs="*", default=[])
    parser.add_argument("--tag", default="")
    parser.add_argument("--output", default=None)
    args = parser.parse_args()
    output = args.output or os.path.join(buckle_runs.RESULTS,
                                         f"refinement_growth{args.tag}.md")
    load_before = os.getloadavg()[0]

    lines = [
        f"Growth of the iterative solver's cost with one global refinement of `prm/disc.prm`, on "
        f"{buckle_runs.machine()}, {args.ranks} MPI rank(s), {time.strftime('%Y-%m-%d')}, load "
        f"average before the runs {load_before:.1f}. Command: `{buckle_runs.command_line()}`.",
        "",
        "| back end | level | DoFs | FGMRES per step | mean step [s] | mean assembly [s] "
        "| worst FGMRES, level 2 / 1 | mean step, level 2 / 1 | peak memory per rank [MiB] "
        "| wall [s] | energy Pi |",
        "|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for executable in args.executables:
        build = os.path.basename(os.path.dirname(os.path.abspath(executable)))
        output_directory = f"output/refinement-growth-{build}{args.tag}"
        text = (f"include {os.path.join(buckle_runs.ROOT, 'prm', 'disc.prm')}\n"
                f"set Output directory = {output_directory}\n"
                "subsection Output\n  set Write VTU = false\nend\n"
                "subsection Discretisation\n  set Global refinements = 2\nend\n"
                "subsection Linear solver\n  set Type = iterative\nend\n"
                + buckle_runs.overrides(args.settings))
        log_path = os.path.join(buckle_runs.RESULTS, f"refinement_growth-{build}{args.tag}.log")
        print(f"running {executable} on {args.ranks} rank(s) ...", flush=True)
        status, _, elapsed = buckle_runs.run(text, args.ranks, executable, log_path,
                                               output_directory=output_directory)
        s = buckle_runs.read_summary(output_directory)
        if status == 0 and not buckle_runs.completed(s):
            status = "no summary.json" if s is None else s["exit_reason"]
        if status != 0:
            lines.append(f"| {build} | failed (status {status}) | | | | | | | | {elapsed:.0f} | |")
            continue
        r = buckle_runs.results(s)
        meshes = buckle_runs.refined_meshes(s)
        steps = {lv: st for lv, (_, st) in meshes.items()}
        dofs = {lv: n for lv, (n, _) in meshes.items()}
        mean = {lv: sum(s[1] for s in st) / len(st) for lv, st in steps.items() if st}
        worst = {lv: max(s[0] for s in st) for lv, st in steps.items() if st}
        for lv in sorted(steps):
            st = steps[lv]
            its = [s[0] for s in st]
            assembly = sum(s[3] for s in st) / len(st)
            growth = (f"{worst[2] / worst[1]:.2f} | {mean[2] / mean[1]:.1f} | {r['memory']:.0f} "
                      f"| {r['wall']:.1f} | {r['energy']:.6f}"
                      if lv == 2 and 1 in worst and 2 in worst else "| | | |")
            lines.append(f"| {r['solver'] or build} | {lv} | {dofs.get(lv, '')} "
                         f"| {min(its)}-{max(its)} | {mean[lv]:.2f} | {assembly:.2f} | {growth} |")
    buckle_runs.write_report(output, "\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
