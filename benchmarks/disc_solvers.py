#!/usr/bin/env python3
"""Benchmark prm/disc.prm with each linear solver on 1 and 2 MPI ranks.

Runs the Release build (build/buckle), parses what the program prints and
writes a Markdown table to benchmarks/results/disc_solvers.md (and stdout):
DoFs, Newton iterations, wall time, peak memory, energy, central deflection.

    python3 benchmarks/disc_solvers.py [--prm prm/disc.prm] [--ranks 1 2]
                                       [--solvers direct iterative]
"""
import argparse
import os
import platform
import re
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def parse(log):
    def grab(pattern, cast=float):
        m = re.search(pattern, log)
        return cast(m.group(1)) if m else None

    return {
        "dofs": grab(r"DoFs\s+=\s+(\d+)", int),
        "newton": grab(r"Newton iterations\s+=\s+(\d+)", int),
        "newton_fine": grab(r"\(final mesh (\d+)\)", int),
        "wall": grab(r"wall time\s+=\s+([0-9.eE+-]+) s"),
        "memory": grab(r"peak memory per rank\s+=\s+([0-9.eE+-]+) MiB"),
        "energy": grab(r"energy Pi\s+=\s+([0-9.eE+-]+)"),
        "deflection": grab(r"central deflection\s+=\s+([0-9.eE+-]+)"),
        "load_steps": grab(r"reached full load in (\d+) load steps", int),
        "solver": grab(r"linear solver: (.*)", str),  # names the back end
    }


def run(prm, solver, ranks, executable):
    with tempfile.NamedTemporaryFile("w", suffix=".prm", delete=False) as f:
        f.write(f"include {os.path.abspath(prm)}\n"
                f"set Output directory = output/benchmark-{solver}-np{ranks}\n"
                f"subsection Linear solver\n  set Type = {solver}\nend\n")
        name = f.name
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    command = ["mpirun", "-np", str(ranks), "--oversubscribe", executable, name]
    start = time.time()
    out = subprocess.run(command, cwd=ROOT, env=env, capture_output=True, text=True)
    elapsed = time.time() - start
    os.unlink(name)
    if out.returncode != 0:
        sys.stderr.write(out.stdout[-3000:] + out.stderr[-3000:])
        return {"failed": out.returncode, "elapsed": elapsed}
    result = parse(out.stdout)
    result["elapsed"] = elapsed
    return result


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--prm", default=os.path.join(ROOT, "prm", "disc.prm"))
    parser.add_argument("--ranks", type=int, nargs="+", default=[1, 2])
    parser.add_argument("--solvers", nargs="+", default=["direct", "iterative"])
    parser.add_argument("--executable", default=os.path.join(ROOT, "build", "buckle"))
    parser.add_argument("--output", default=os.path.join(ROOT, "benchmarks", "results",
                                                         "disc_solvers.md"))
    args = parser.parse_args()

    rows = []
    for solver in args.solvers:
        for ranks in args.ranks:
            print(f"running {solver} on {ranks} rank(s) ...", flush=True)
            rows.append((solver, ranks, run(args.prm, solver, ranks, args.executable)))

    lines = [
        f"Benchmark of `{os.path.relpath(args.prm, ROOT)}` on {os.cpu_count()} cores "
        f"({platform.processor() or platform.machine()}), "
        f"{time.strftime('%Y-%m-%d')}, command `python3 benchmarks/disc_solvers.py`.",
        "",
        "| solver | ranks | DoFs | load steps | Newton its (all / final mesh) | wall time [s] "
        "| peak memory per rank [MiB] | energy Pi | central deflection |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for solver, ranks, r in rows:
        if "failed" in r:
            lines.append(f"| {solver} | {ranks} | failed (status {r['failed']}) "
                         f"| | | {r['elapsed']:.1f} | | | |")
            continue
        lines.append(
            f"| {r['solver'] or solver} | {ranks} | {r['dofs']} | {r['load_steps']} "
            f"| {r['newton']} / "
            f"{r['newton_fine']} | {r['wall']:.1f} | {r['memory']:.0f} | {r['energy']:.6f} "
            f"| {r['deflection']:.5f} |")
    text = "\n".join(lines) + "\n"
    os.makedirs(os.path.dirname(args.output), exist_ok=True)
    with open(args.output, "w") as f:
        f.write(text)
    print(text)


if __name__ == "__main__":
    main()
