#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-2.1-or-later
"""The matrix-free solver against the iterative one on the disc at refinements 1, 2 and 3.

prm/disc.prm (the axisymmetric start revolved onto the final mesh, then Newton at full load)
with Global refinements 1, 2, 3, stability analysis and VTU output off, in one go from a
private copy of the executable:

  iterative     'Type = iterative' (FGMRES + AMG), refinements 1 and 2 (its assembled
                Jacobian and AMG hierarchy do not fit this machine at refinement 3);
  matrix-free   'Type = matrix-free' (FGMRES + geometric multigrid, no Jacobian
                assembled), refinements 1, 2 and 3;
  strong scaling  matrix-free at refinement 2 on 1 rank against the 2-rank run;
  8 ranks       matrix-free at refinement 1 on 8 ranks (oversubscribed) against 1 rank:
                the energies must agree to the Newton tolerance.

Per run: DoFs, the FGMRES iterations and seconds of each Newton step on the final mesh,
the mean step, peak memory per rank, wall time, Pi and the central deflection; then the
growth of the mean iterations per refinement, the step time and memory ratios at
refinement 2, the strong-scaling speed-up and the 8-rank energy difference. The energies of
refinements 1-3 give a Richardson estimate on the global-refinement ladder, compared with
the in-plane ladder's reference of benchmarks/results/accuracy_cost.md. Table to
benchmarks/results/matrix_free_scaling.md, logs beside it.

    python3 benchmarks/matrix_free_scaling.py [--ranks 2] [--skip-refinement-3]
        [--skip-scaling]
"""
import argparse
import os

import accuracy_cost
import buckle_runs

PRM = os.path.join(buckle_runs.ROOT, "prm", "disc.prm")
# The in-plane ladder's Richardson extrapolation (benchmarks/results/accuracy_cost.md).
REFERENCE = {"energy": -692.769425, "deflection": -49.39772}


def run(executable, solver, refinements, ranks):
    tag = f"{solver}-r{refinements}-np{ranks}"
    output = f"output/matrix-free-scaling-{tag}"
    text = (f"include {PRM}\nset Output directory = {output}\n"
            f"subsection Discretisation\n  set Global refinements = {refinements}\nend\n"
            f"subsection Linear solver\n  set Type = {solver}\nend\n"
            "subsection Stability\n  set Enabled = false\nend\n"
            "subsection Output\n  set Write VTU = false\nend\n")
    log_path = os.path.join(buckle_runs.RESULTS, f"matrix_free_scaling-{tag}.log")
    print(f"running {tag} ...", flush=True)
    status, _, elapsed = buckle_runs.run(text, ranks, executable, log_path,
                                         output_directory=output)
    s = buckle_runs.read_summary(output)
    if status != 0 or not buckle_runs.completed(s):
        return {"failed": status if status != 0 else "incomplete", "elapsed": elapsed,
                "solver": solver, "refinements": refinements, "ranks": ranks}
    r = buckle_runs.results(s)
    mesh = buckle_runs.final_mesh(s)
    r.update(solver=solver, refinements=refinements, ranks=ranks, elapsed=elapsed,
             steps=[(its, sec) for its, sec, _, _ in buckle_runs.newton_steps(mesh)],
             fallback=mesh.get("solver_fallback") or "")
    return r


def mean(values):
    return sum(values) / len(values) if values else float("nan")


def table(rows):
    lines = ["| solver | refinements | ranks | DoFs | final-mesh Newton steps: FGMRES "
             "iterations (s) | mean step [s] | peak memory per rank [MiB] | wall [s] | Pi "
             "| central deflection |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        if "failed" in r:
            lines.append(f"| {r['solver']} | {r['refinements']} | {r['ranks']} | failed "
                         f"({r['failed']}) after {r['elapsed']:.0f} s | | | | | | |")
            continue
        steps = ", ".join(f"{its} ({sec:.1f})" for its, sec in r["steps"])
        if r["fallback"]:
            steps += f"; direct solver after: {r['fallback']}"
        lines.append(f"| {r['solver']} | {r['refinements']} | {r['ranks']} | {r['dofs']} "
                     f"| {steps} | {mean([sec for _, sec in r['steps']]):.1f} "
                     f"| {r['memory']:.0f} | {r['wall']:.1f} | {r['energy']:.7f} "
                     f"| {r['deflection']:.6f} |")
    return lines


def findings(rows, ranks):
    ok = {(r["solver"], r["refinements"], r["ranks"]): r for r in rows if "failed" not in r}
    lines = []
    for solver in ("iterative", "matrix-free"):
        means = {n: mean([its for its, _ in ok[(solver, n, ranks)]["steps"]])
                 for n in (1, 2, 3) if (solver, n, ranks) in ok}
        growth = [f"{means[n] / means[n - 1]:.2f}x ({n - 1} to {n})"
                  for n in (2, 3) if n in means and n - 1 in means]
        lines.append(f"- {solver}: mean FGMRES iterations per final-mesh Newton step "
                     + ", ".join(f"{m:.1f} (refinement {n})" for n, m in means.items())
                     + "; growth per refinement " + (", ".join(growth) or "n/a"))
    it2, mf2 = ok.get(("iterative", 2, ranks)), ok.get(("matrix-free", 2, ranks))
    if it2 and mf2:
        step = mean([s for _, s in mf2["steps"]]) / mean([s for _, s in it2["steps"]])
        lines.append(f"- refinement 2: matrix-free mean Newton step {step:.2f} x the iterative "
                     f"one's; peak memory {mf2['memory'] / it2['memory']:.2f} x")
    one = ok.get(("matrix-free", 2, 1))
    if one and mf2:
        lines.append(f"- strong scaling, matrix-free, refinement 2: wall time 1 rank "
                     f"{one['wall']:.1f} s, {ranks} ranks {mf2['wall']:.1f} s: speed-up "
                     f"{one['wall'] / mf2['wall']:.2f}; final-mesh Newton steps "
                     f"{sum(s for _, s in one['steps']):.1f} s and "
                     f"{sum(s for _, s in mf2['steps']):.1f} s: speed-up "
                     f"{sum(s for _, s in one['steps']) / sum(s for _, s in mf2['steps']):.2f}")
    a, b = ok.get(("matrix-free", 1, 1)), ok.get(("matrix-free", 1, 8))
    if a and b:
        lines.append(f"- 8 ranks against 1, matrix-free, refinement 1: Pi {b['energy']:.9f} and "
                     f"{a['energy']:.9f}, relative difference "
                     f"{abs(b['energy'] - a['energy']) / abs(a['energy']):.1e}")
    ladder = {name: ok.get(("matrix-free", n, ranks))
              for n, name in zip((1, 2, 3), accuracy_cost.GLOBAL_LADDER)}
    if all(ladder.values()):
        lines += accuracy_cost.global_ladder(ladder, REFERENCE)
        fine = ladder[accuracy_cost.GLOBAL_LADDER[2]]
        lines.append(f"- refinement 3: Pi {fine['energy']:.7f}, central deflection "
                     f"{fine['deflection']:.6f} (the reference: the in-plane ladder's "
                     "Richardson estimate of benchmarks/results/accuracy_cost.md)")
    return lines


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--ranks", type=int, default=2)
    parser.add_argument("--skip-refinement-3", action="store_true")
    parser.add_argument("--skip-scaling", action="store_true")
    parser.add_argument("--output", default=os.path.join(buckle_runs.RESULTS,
                                                         "matrix_free_scaling.md"))
    args = parser.parse_args()
    executable = buckle_runs.private_copy()
    plan = [("iterative", 1, args.ranks), ("matrix-free", 1, args.ranks),
            ("iterative", 2, args.ranks), ("matrix-free", 2, args.ranks)]
    if not args.skip_scaling:
        plan += [("matrix-free", 2, 1), ("matrix-free", 1, 1), ("matrix-free", 1, 8)]
    if not args.skip_refinement_3:
        plan.append(("matrix-free", 3, args.ranks))
    rows = [run(executable, *p) for p in plan]
    lines = [f"Measured {buckle_runs.stamp()}, command `{buckle_runs.command_line()}`.", "",
             "`prm/disc.prm` with Global refinements 1-3, `Stability/Enabled = false`, no "
             "VTU; the final mesh's Newton steps (the axisymmetric start revolved onto it). "
             "Each step's FGMRES tolerance is the Newton forcing term (1e-3, tighter on the "
             "last step).", ""] + table(rows) + [""] + findings(rows, args.ranks)
    buckle_runs.write_report(args.output, "\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
