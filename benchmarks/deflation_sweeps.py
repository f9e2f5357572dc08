#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-2.1-or-later
"""Benchmark the search for many equilibria on the paper's cases.

Runs each case's prm file (default: the annuli with l0 = 20, 53 1/3, 80 and the
strip) with the deflation sweep, on a given number of MPI ranks and mesh
level, with a wall-time limit per sweep, and writes a Markdown table to
benchmarks/results/deflation_sweeps.md (and stdout): DoFs, wall time, deflated
solves and Newton iterations, solutions found, and the minimum-energy
solution (its id, energy, ripple count, wavelength) against the first one,
all read from the run summary the program writes
(output/benchmark-sweep-CASE[TAG]/summary.json). Each run's log is kept as
benchmarks/results/deflation_sweep-CASE[TAG]-refinementsN.log; --from-logs
rebuilds the table from them (parsing the logs, which predate summary.json).

    python3 benchmarks/deflation_sweeps.py [--cases annulus-l0-20 strip ...]
        [--ranks 2] [--refinements 0] [--time-limit 900]
        [--set Loads/Gravity=0 ...] [--tag name]

--set overrides an entry of every case (subsection path/entry=value); --tag
names the variant in the output file names.
"""
import argparse
import os
import re
import time

import buckle_runs

ROOT = buckle_runs.ROOT
ROW = re.compile(r"^\s+(\*?)\s*(\d+)\s+(-?[0-9.]+)\s+(-?[0-9.]+)\s+(-?[0-9.]+)\s+"
                 r"(-?[0-9.]+)\s+([0-9.]+)\s+(.*)$")


def parse(log):
    """The results of a kept log: --from-logs only, for the logs from before summary.json (the
    output directories may hold a later run's summary); runs read from_summary()."""
    def grab(pattern, cast=float):
        return buckle_runs.grab(log, pattern, cast)

    solves = re.findall(r"deflation: alpha \S+, (\d+) iterations", log)
    rows = []
    table = log.split("solutions by energy:")[-1] if "solutions by energy:" in log else ""
    for line in table.splitlines()[2:]:
        m = ROW.match(line)
        if not m:
            break
        rows.append({"minimum": m.group(1) == "*", "id": int(m.group(2)),
                     "energy": float(m.group(3)), "deflection": float(m.group(4)),
                     "ripples": float(m.group(5)), "wavelength": float(m.group(6)),
                     "alpha": float(m.group(7)), "found_by": m.group(8).strip()})
    return {
        "dofs": grab(r"DoFs\s+=\s+(\d+)", int),
        "wall": grab(r"wall time\s+=\s+([0-9.eE+-]+) s"),
        "memory": grab(r"peak memory per rank\s+=\s+([0-9.eE+-]+) MiB"),
        "solves": len(solves),
        "deflated_iterations": sum(int(s) for s in solves),
        "newton_path": grab(r"Newton iterations\s+=\s+(\d+)", int),
        "equivalent": len(re.findall(r"equivalent to solution", log)),
        "same": len(re.findall(r"the same as solution", log)),
        "time_limited": "time limit of" in log,
        "rows": rows,
    }


def number(x):
    """A number of summary.json; NaN for null (non-finite, or not counted for the scene)."""
    return float("nan") if x is None else x


def from_summary(s):
    """What parse() reads from a log, from a run's summary.json."""
    r = buckle_runs.results(s)
    search = buckle_runs.search(s)
    solves = buckle_runs.deflated_solves(s)
    rows = [{"minimum": bool(x.get("minimum_energy")), "id": x["id"],
             "energy": number(x.get("energy")), "deflection": number(x.get("central_deflection")),
             "ripples": number(x.get("ripples")), "wavelength": number(x.get("wavelength")),
             "alpha": number(x.get("shift")), "found_by": x.get("found_by", "")}
            for x in buckle_runs.solutions_by_energy(s)]
    return {
        "dofs": r["dofs"],
        "wall": r["wall"],
        "memory": r["memory"],
        "solves": len(solves),
        "deflated_iterations": sum(x["iterations"] for x in solves),
        "newton_path": r["newton"],
        "equivalent": search.get("equivalent", 0),
        "same": search.get("same", 0),
        "time_limited": bool(search.get("time_limited")),
        "rows": rows,
    }


def found_by(rows):
    """How the solutions were found, counted ("deflation 5, unstable mode 3")."""
    counts = {}
    for x in rows:
        how = x["found_by"].split(" + ")[0]  # without "+ nested iteration"
        counts[how] = counts.get(how, 0) + 1
    return ", ".join(f"{how} {n}" for how, n in counts.items())


def output_directory(case, tag):
    return f"output/benchmark-sweep-{case}{tag}"


def log_path(case, tag, refinements):
    level = "-as-shipped" if refinements is None else f"-refinements{refinements}"
    return os.path.join(buckle_runs.RESULTS, f"deflation_sweep-{case}{tag}{level}.log")


def run(case, ranks, refinements, time_limit, executable, settings=(), tag=""):
    prm = os.path.join(ROOT, "prm", "paper", case + ".prm")
    output = output_directory(case, tag)
    text = f"include {prm}\nset Output directory = {output}\n" + buckle_runs.NO_SELECTION
    if refinements is not None:  # else the prm file as shipped
        text += (f"subsection Discretisation\n  set Global refinements = {refinements}\nend\n"
                 f"subsection Deflation\n  set Enabled = true\n"
                 f"  set Time limit = {time_limit}\nend\n")
    text += buckle_runs.overrides(settings)
    status, _, elapsed = buckle_runs.run(text, ranks, executable,
                                         log_path(case, tag, refinements),
                                         output_directory=output)
    if status != 0:
        return {"failed": status, "elapsed": elapsed}
    s = buckle_runs.read_summary(output)
    if not buckle_runs.completed(s):
        return {"failed": "no summary.json" if s is None else s["exit_reason"],
                "elapsed": elapsed}
    result = from_summary(s)
    result["elapsed"] = elapsed
    return result


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--cases", nargs="+",
                        default=["annulus-l0-20", "annulus-l0-53", "annulus-l0-80", "strip"])
    parser.add_argument("--ranks", type=int, default=2)
    parser.add_argument("--refinements", type=int, default=0)
    parser.add_argument("--time-limit", type=float, default=900)
    parser.add_argument("--set", nargs="*", default=[], dest="settings")
    parser.add_argument("--tag", default="")
    parser.add_argument("--executable", default=buckle_runs.EXECUTABLE)
    parser.add_argument("--output", default=os.path.join(buckle_runs.RESULTS,
                                                         "deflation_sweeps.md"))
    parser.add_argument("--as-shipped", action="store_true",
                        help="run each prm file as it is (its refinements, time limit and "
                             "search), not with --refinements and --time-limit")
    parser.add_argument("--from-logs", action="store_true",
                        help="rebuild the table from the kept logs of these cases")
    args = parser.parse_args()

    results = []
    if args.from_logs:
        for case in args.cases:
            with open(log_path(case, args.tag, args.refinements)) as f:
                results.append((case, parse(f.read())))
    else:
        # A private copy, so that rebuilding during a long benchmark changes nothing.
        executable = buckle_runs.private_copy(args.executable)
        for case in args.cases:
            print(f"running {case} on {args.ranks} rank(s) ...", flush=True)
            results.append((case, run(case, args.ranks,
                                      None if args.as_shipped else args.refinements,
                                      args.time_limit,
                                      executable, args.settings, args.tag)))

    lines = [
        f"Deflation sweeps on {buckle_runs.machine()}, "
        + ("table rebuilt from the kept logs, " if args.from_logs else
           f"{time.strftime('%Y-%m-%d')}, ")
        + f"{args.ranks} MPI rank(s), "
        + ("the prm files as shipped (their refinements, time limits and search)"
           if args.as_shipped else
           f"{args.refinements} global refinement(s), sweep time limit {args.time_limit:g} s")
        + (f", overrides {' '.join(args.settings)}" if args.settings else "")
        + f"; command `{buckle_runs.command_line()}`.",
        "",
        "| case | DoFs | wall [s] | deflated solves / iterations | solutions | images / repeats "
        "rejected | first: Pi, ripples | minimum: id, Pi, ripples, wavelength | found by |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for case, r in results:
        if "failed" in r:
            lines.append(f"| {case} | failed (status {r['failed']}) after {r['elapsed']:.0f} s "
                         "| | | | | | | |")
            continue
        rows = r["rows"]
        first = next((x for x in rows if x["id"] == 0), None)
        best = next((x for x in rows if x["minimum"]), None)
        first_text = f"{first['energy']:.4f}, {first['ripples']:g}" if first else ""
        best_text = (f"{best['id']}, {best['energy']:.4f}, {best['ripples']:g}, "
                     f"{best['wavelength']:.1f}" if best else "")
        limited = " (time limit)" if r["time_limited"] else ""
        lines.append(f"| {case} | {r['dofs']} | {r['wall']:.0f}{limited} | {r['solves']} / "
                     f"{r['deflated_iterations']} | {len(rows)} | {r['equivalent']} / "
                     f"{r['same']} | {first_text} | {best_text} | {found_by(rows)} |")
    buckle_runs.write_report(args.output, "\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
