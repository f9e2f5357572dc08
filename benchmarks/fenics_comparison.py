#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-2.1-or-later
"""buckle against a plain legacy-FEniCS solve of the same default disc, on 1 and 2 ranks.

Runs, in one go, for each number of ranks (--ranks, 1 and 2):

  buckle   the Release build (build/buckle, or --executable; a private copy) on
           prm/disc.prm as it is (its own way to the full load on the final mesh and
           its own linear solver, which the table names), output in
           output/benchmark-fenics-comparison-npN
  FEniCS   benchmarks/fenics_disc.py (dolfin 2019, --python, default /usr/bin/python3):
           the same problem with Taylor-Hood P2-P1 on tetrahedra with buckle's vertex
           lattice (so the same 99,162 DoFs), MUMPS through PETSc, the whole
           continuation (fixed load factors, full Newton steps) on that one mesh

after one FEniCS run on a tiny mesh that only compiles the forms (FFC's cache), so
that no timed run includes the JIT compilation. Writes a Markdown table to
benchmarks/results/fenics_comparison.md (and stdout), stamped with the date, commit
and machine: DoFs, load steps, Newton iterations (all / on the final mesh), the mean
wall time of a Newton iteration and of its assembly and linear solve (buckle: the
steps summary.json lists for the final mesh; FEniCS: every iteration, all on the one
mesh), the whole run's wall time as the program measures it and as the
mpirun process took, the peak memory per rank, energy Pi (of the quarter) and central
deflection, and FEniCS's deviation from buckle. The logs go beside the table as
fenics_comparison-PROGRAM-npN.log (FEniCS's results also as
fenics_comparison-fenics-npN.json).

    python3 benchmarks/fenics_comparison.py [--ranks 1 2] [--executable build/buckle]
        [--python /usr/bin/python3] [--output benchmarks/results/fenics_comparison.md]
        [--set "Disc/Element size in active region=28.28" ...]
        [--fenics-args="--element-size 28.28 ..."] [--tag NAME]

--set overrides entries of buckle's prm file and --fenics-args are passed on to
fenics_disc.py (to compare on another mesh; they must describe the same one); --tag
then names the variant in the log names. The two programs run one after the other,
never side by side; the load average at the start is recorded, since the timings
mean little on a busy machine.
"""
import argparse
import json
import os
import re
import shlex
import subprocess
import sys
import time

import buckle_runs

ROOT = buckle_runs.ROOT
DISC = os.path.join(ROOT, "prm", "disc.prm")
FENICS = os.path.join(ROOT, "benchmarks", "fenics_disc.py")
PYTHON = "/usr/bin/python3"


def run_buckle(ranks, executable, folder, tag, settings):
    """buckle on prm/disc.prm: its results (buckle_runs.results) and final-mesh steps."""
    output = f"output/benchmark-fenics-comparison-np{ranks}{tag}"
    text = (f"include {DISC}\nset Output directory = {output}\n"
            + buckle_runs.overrides(settings))
    log = os.path.join(folder, f"fenics_comparison-buckle-np{ranks}{tag}.log")
    status, log_text, elapsed = buckle_runs.run(text, ranks, executable, log,
                                                  output_directory=output)
    s = buckle_runs.read_summary(output)
    if status != 0 or not buckle_runs.completed(s):
        return {"failed": status if status != 0 else
                ("no summary.json" if s is None else s["exit_reason"]), "elapsed": elapsed}
    r = buckle_runs.results(s)
    # The Newton steps listed for the final mesh (linear its, step s, solve s, assembly s):
    # after the refinement of a nested iteration, or those from a start on the final mesh.
    meshes = s.get("meshes") or []
    steps = buckle_runs.newton_steps(meshes[-1]) if meshes else []
    if steps:
        r["step"] = sum(x[1] for x in steps) / len(steps)
        r["solve"] = sum(x[2] for x in steps) / len(steps)
        r["assembly"] = sum(x[3] for x in steps) / len(steps)
    # The stability analysis (part of the wall time; FEniCS has none), as the log gives it.
    r["stability"] = sum(float(t) for t in re.findall(r"stability: .*, ([0-9.]+) s$",
                                                       log_text, re.MULTILINE))
    # Where the load path ran (the first mesh listed) and the final mesh's linear solver.
    r["path_dofs"] = meshes[0].get("dofs") if len(meshes) > 1 else None
    if meshes and meshes[-1].get("linear_solver"):
        r["solver"] = meshes[-1]["linear_solver"]
    r["elapsed"] = elapsed
    return r


def run_fenics(ranks, python, arguments, log=None, json_path=None):
    """fenics_disc.py with mpirun on @p ranks ranks; (status, elapsed s)."""
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
               OMPI_MCA_rmaps_base_oversubscribe="1")
    command = (["mpirun", "-np", str(ranks), "--oversubscribe", python, FENICS] + arguments
               + (["--json", json_path] if json_path else []))
    start = time.time()
    out = subprocess.run(command, cwd=ROOT, env=env, capture_output=True, text=True)
    elapsed = time.time() - start
    text = out.stdout + out.stderr
    if log:
        os.makedirs(os.path.dirname(log), exist_ok=True)
        with open(log, "w") as f:
            f.write(text)
    if out.returncode != 0:
        sys.stderr.write(text[-3000:])
    return out.returncode, elapsed


def fenics(ranks, python, arguments, folder, tag):
    """The FEniCS run's results under the names of buckle_runs.results()."""
    name = os.path.join(folder, f"fenics_comparison-fenics-np{ranks}{tag}")
    if os.path.exists(name + ".json"):
        os.remove(name + ".json")
    status, elapsed = run_fenics(ranks, python, arguments, name + ".log", name + ".json")
    try:
        with open(name + ".json") as f:
            j = json.load(f)
    except (FileNotFoundError, ValueError):
        return {"failed": status or "no JSON", "elapsed": elapsed}
    if not j.get("completed"):
        return {"failed": f"stopped at load {j.get('load')}", "elapsed": elapsed}
    return {"dofs": j["dofs"], "newton": j["newton_iterations"],
            "newton_fine": j["newton_iterations"], "load_steps": j["load_steps"],
            "step": j["mean_newton_seconds"], "assembly": j["mean_assembly_seconds"],
            "solve": j["mean_solve_seconds"], "wall": j["wall_time"],
            "memory": j["peak_memory_per_rank_mib"], "energy": j["energy"],
            "deflection": j["central_deflection"], "elapsed": elapsed,
            "failed_steps": len(j["load_path"]) - j["load_steps"]}


def number(value, form):
    return "" if value is None else format(value, form)


def row(program, ranks, r):
    if "failed" in r:
        cells = [program, str(ranks), f"failed ({r['failed']})"] + [""] * 6 + [
            f"{r['elapsed']:.1f}"] + [""] * 3
        return "| " + " | ".join(cells) + " |"
    return (f"| {program} | {ranks} | {r['dofs']} | {r['load_steps']} "
            f"| {r['newton']} / {r['newton_fine']} | {number(r.get('step'), '.2f')} "
            f"| {number(r.get('assembly'), '.2f')} | {number(r.get('solve'), '.2f')} "
            f"| {number(r['wall'], '.1f')} | {r['elapsed']:.1f} | {number(r['memory'], '.0f')} "
            f"| {r['energy']:.6f} | {r['deflection']:.5f} |")


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--ranks", type=int, nargs="+", default=[1, 2])
    parser.add_argument("--executable", default=buckle_runs.EXECUTABLE)
    parser.add_argument("--python", default=PYTHON, help="the Python with dolfin")
    parser.add_argument("--output", default=os.path.join(buckle_runs.RESULTS,
                                                         "fenics_comparison.md"))
    parser.add_argument("--set", dest="settings", nargs="*", default=[])
    parser.add_argument("--fenics-args", default="",
                        help="arguments for fenics_disc.py, as one string")
    parser.add_argument("--tag", default="")
    args = parser.parse_args()
    folder = os.path.dirname(os.path.abspath(args.output))
    fenics_arguments = shlex.split(args.fenics_args)
    executable = buckle_runs.private_copy(args.executable)
    load_before = os.getloadavg()

    print("compiling the FEniCS forms (tiny mesh) ...", flush=True)
    status, _ = run_fenics(1, args.python, ["--mesh-only", "--element-size", "100",
                                            "--clamp-size", "100", "--refinements", "0"])
    if status != 0:
        sys.exit("fenics_disc.py does not run; is dolfin installed for " + args.python + "?")

    rows = []
    for ranks in args.ranks:
        print(f"running buckle on {ranks} rank(s) ...", flush=True)
        rows.append(("buckle", ranks, run_buckle(ranks, executable, folder, args.tag,
                                                 args.settings)))
        print(f"running FEniCS on {ranks} rank(s) ...", flush=True)
        rows.append(("FEniCS", ranks, fenics(ranks, args.python, fenics_arguments, folder,
                                             args.tag)))

    lines = [
        f"buckle against legacy FEniCS on the default disc ({buckle_runs.stamp()}; load "
        f"average {' '.join(f'{x:.2f}' for x in load_before)} at the start, "
        f"{' '.join(f'{x:.2f}' for x in os.getloadavg())} at the end), command "
        f"`{buckle_runs.command_line()}`"
        + (f", buckle with {' '.join(args.settings)}" if args.settings else "")
        + (f", fenics_disc.py with `{args.fenics_args}`" if args.fenics_args else "") + ".",
        "",
        "buckle: `prm/disc.prm` as it is (Q2-Q1 hexahedra; the linear solver and the "
        "mesh of the load path of each run below the table); the Newton iteration times "
        "are those of the steps on the final mesh (summary.json: a step's seconds, its "
        "solve_seconds and assembly_seconds). FEniCS: `benchmarks/fenics_disc.py` "
        "(dolfin 2019, P2-P1 tetrahedra on buckle's vertex lattice, MUMPS through PETSc, "
        "quadrature degree 4), the whole continuation with full Newton steps on its one "
        "mesh, so all its iterations are on the final mesh; its assembly is residual plus "
        "Jacobian, its form compilation was done before (cached). Wall time: as the "
        "program measures it; process: the mpirun command as timed from outside "
        "(FEniCS's includes importing dolfin). Pi is that of the simulated quarter.",
        "",
        "| program | ranks | DoFs | load steps | Newton its (all / final mesh) "
        "| s per Newton iteration (final mesh) | assembly [s] | solve [s] | wall time [s] "
        "| process [s] | peak memory per rank [MiB] | energy Pi | central deflection |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    lines += [row(program, ranks, r) for program, ranks, r in rows]
    lines.append("")
    for ranks in args.ranks:
        b = next(r for p, n, r in rows if p == "buckle" and n == ranks)
        f = next(r for p, n, r in rows if p == "FEniCS" and n == ranks)
        if "failed" in b or "failed" in f:
            continue
        note = (f"On {ranks} rank(s): buckle's linear solver on the final mesh: "
                f"{b.get('solver') or 'unknown'}"
                + (f"; its load path ran on a mesh of {b['path_dofs']} DoFs"
                   if b.get("path_dofs") else "")
                + f". FEniCS's Pi differs from buckle's by "
                f"{100 * (f['energy'] - b['energy']) / abs(b['energy']):+.3f} %, its central "
                f"deflection by {100 * (f['deflection'] - b['deflection']) / abs(b['deflection']):+.3f} %")
        if b.get("step") and f.get("step"):
            note += (f"; a Newton iteration takes {f['step'] / b['step']:.2f} times buckle's "
                     f"(assembly {f['assembly'] / b['assembly']:.2f}, solve "
                     f"{f['solve'] / b['solve']:.2f} times)")
        note += (f"; whole run {f['wall'] / b['wall']:.1f} times buckle's"
                 + (f" (buckle's includes {b['stability']:.1f} s of stability analysis)"
                    if b.get("stability") else "")
                 + (f"; FEniCS retried {f['failed_steps']} failed load step(s)"
                    if f.get("failed_steps") else "") + ".")
        lines.append(note)
    buckle_runs.write_report(args.output, "\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
