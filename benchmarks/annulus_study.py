#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-2.1-or-later
"""The paper's annulus study at the loads of SPEC 4b: which ripples each width picks.

For each electrode width l0 (prm/paper/annulus-l0-L0.prm: kappa 0.6, rho_g 3.6e-4, the common
tau_n = 0.6176; with --onset-factor F instead F times the width's own onset, so tau_t follows),
runs the program with the search seeded by the branches and the unstable
directions of the axisymmetric state: the rippled branches of its first --branches bifurcations,
followed (one half each) from 0.95 times the width's onset (benchmarks/onset_table.py) up to
the load, where their states are kept ('Deflation/Start from branches', 'Branches/Start
at'); its --modes lowest eigenpairs, deflated Newton from the state plus and minus each
('Deflation/Start from unstable modes'); then the alpha schedule from every state found until
--time-limit, all on the prm file's coarse mesh (Global refinements --refinements). A width
stable at the load has no branch below it: only the modes and the schedule. Reads from
the run summary (output/benchmark-study-L0/summary.json) every solution's energy, ripple count
(full circle), wavelength and index, and writes

  benchmarks/results/annulus_study.md   one row a width: the axisymmetric state's index, the
                                        distinct rippled equilibria found, the minimum-energy
                                        one (Pi, ripples, wavelength, index), the wall time;
                                        then every solution of every width;
  benchmarks/results/annulus_study.png  the minimum-energy wavelength against l0, with the
                                        critical wavelength at onset (onset_runs.json) where
                                        it is known.

Each run's log is kept as benchmarks/results/annulus_study-L0.log, its rows in
annulus_study_runs.json (--reuse takes those instead of running again); with --onset-factor F
the names end in -onsetF (annulus_study-onset1.2.md, ...).

    python3 benchmarks/annulus_study.py [--widths 20 40 53 80 120] [--ranks 2] [--modes 3]
        [--branches 3] [--time-limit 120] [--maximum-iterations 80] [--locate-tolerance 1e-2]
        [--refinements 0] [--onset-factor F] [--reuse]
"""
import argparse
import json
import math
import os

import buckle_runs

ROOT = buckle_runs.ROOT
ONSETS = os.path.join(buckle_runs.RESULTS, "onset_runs.json")
COMMON = 0.6176  # the common tau_n of SPEC 4b (the prm files carry it)
# The full circle over the domain a width is solved on (its prm file's 'Domain').
SECTORS = {"quarter": 4, "half": 2, "full": 1}
L0 = {"20": 20.0, "40": 40.0, "53": 160 / 3, "80": 80.0, "120": 120.0}


def tag(args):
    """The suffix of the study's file names: '' at the common load, '-onsetF' at F times the
    onset."""
    return f"-onset{args.onset_factor:g}" if args.onset_factor else ""


def load_of(width, args):
    """The tau_n of the study of @p width (None: its onset is not known)."""
    if not args.onset_factor:
        return COMMON
    onset = onset_of(width)
    return round(args.onset_factor * onset, 4) if onset else None


def run(width, args, executable):
    prm = os.path.join(ROOT, "prm", "paper", f"annulus-l0-{width}.prm")
    output = f"output/benchmark-study{tag(args)}-{width}"
    load = load_of(width, args)
    if load is None:
        return {"failed": "no onset in onset_runs.json", "elapsed": 0}
    settings = [f"Loads/Normal traction={load}"] if load != COMMON else []
    settings += [f"Discretisation/Global refinements={args.refinements}",
                "Deflation/Enabled=true",
                f"Deflation/Start from unstable modes={args.modes}",
                f"Deflation/Time limit={args.time_limit}",
                f"Deflation/Maximum iterations={args.maximum_iterations}"]
    onset = onset_of(width)
    if args.branches and onset and onset < load:
        # The branches that leave the axisymmetric state at its first bifurcations, from just
        # below them up to the load, where their states are kept and swept from.
        settings += ["Deflation/Start from branches=true", "Branches/Enabled=true",
                     "Branches/Parameter=tau_n", f"Branches/Start at={0.95 * onset:.4f}",
                     "Branches/Minimum=0.2", f"Branches/Maximum={load + 0.01:.4f}",
                     f"Branches/Locate tolerance={args.locate_tolerance}", "Branches/Step=2",
                     "Branches/Maximum step=4", "Branches/Switched halves=one",
                     f"Branches/Maximum branches={1 + args.branches}",
                     "Branches/Switch amplitude=0.2", "Stability/Eigenvalues=2",
                     "Stability/Unstable eigenpairs=4"]
    text = (f"include {prm}\nset Output directory = {output}\n" + buckle_runs.NO_SELECTION
            + buckle_runs.overrides(settings))
    log = os.path.join(buckle_runs.RESULTS, f"annulus_study{tag(args)}-{width}.log")
    status, _, elapsed = buckle_runs.run(text, args.ranks, executable, log,
                                         output_directory=output)
    s = buckle_runs.read_summary(output)
    result = {"elapsed": elapsed, "ranks": args.ranks, "measured": buckle_runs.stamp(),
              "settings": settings, "tau_n": load}
    if status != 0 or not buckle_runs.completed(s):
        result["failed"] = status if status != 0 else (s or {}).get("exit_reason", "no summary")
        return result
    with open(prm) as f:
        domain = next((line.split("=")[1].strip() for line in f
                       if line.strip().startswith("set Domain")), "quarter")
    result["dofs"] = s.get("dofs")
    result["sector"] = SECTORS[domain]
    result["solutions"] = [
        {"id": x["id"], "energy": x.get("energy"), "ripples": x.get("ripples"),
         "wavelength": x.get("wavelength"), "index": x.get("index"),
         "found_by": x.get("found_by", ""), "minimum": bool(x.get("minimum_energy"))}
        for x in buckle_runs.solutions_by_energy(s)]
    return result


def runs_file(args):
    return os.path.join(buckle_runs.RESULTS, f"annulus_study{tag(args)}_runs.json")


def rippled(x):
    return x.get("ripples") is not None and x["ripples"] > 0.25


def turned_copy(x, others):
    """True if @p x has the ripple count and, to 1e-6 relative, the energy of one of @p others:
    the same ripples turned by half a wavelength (the plus and minus halves of a rippled branch,
    both admissible on the sector but one equilibrium of the whole annulus)."""
    return any(y["ripples"] == x["ripples"] and
               abs(y["energy"] - x["energy"]) <= 1e-6 * abs(x["energy"]) for y in others)


def distinct_rippled(solutions):
    """The rippled solutions, turned copies left out (the lower in energy kept)."""
    kept = []
    for x in sorted((x for x in solutions if rippled(x)), key=lambda x: x["energy"]):
        if not turned_copy(x, kept):
            kept.append(x)
    return kept


def onset_run(width):
    """The onset run of @p width on the coarse mesh with gravity (onset_table.py), or {}."""
    if not os.path.exists(ONSETS):
        return {}
    with open(ONSETS) as f:
        return json.load(f).get(json.dumps([width, 0.00036, "coarse"])) or {}


def onset_of(width):
    return onset_run(width).get("parameter_low")


def onset_wavelength(width):
    return onset_run(width).get("wavelength")


def fmt(x, digits=1):
    return "-" if x is None or (isinstance(x, float) and math.isnan(x)) else f"{x:.{digits}f}"


def table(results, args):
    at = (f"{args.onset_factor:g} times each width's onset (onset_table.py's coarse mesh)"
          if args.onset_factor else f"the common tau_n = {COMMON}")
    lines = [
        f"The annulus study at {at} ({buckle_runs.stamp()}; command "
        f"`{buckle_runs.command_line()}`): kappa 0.6, rho_g 3.6e-4, Global refinements "
        f"{args.refinements}; the search starts from the states where the rippled branches "
        f"of the axisymmetric state's first {args.branches} bifurcations (one half each, "
        f"followed from 0.95 times the width's onset, located to {args.locate_tolerance:g}) "
        "pass the load, and from the "
        f"axisymmetric state's {args.modes} "
        f"lowest eigenpairs (plus and minus each), then the alpha schedule until "
        f"{args.time_limit:g} s, at most {args.maximum_iterations} iterations per deflated "
        "solve. Ripples: full-circle wavenumber (the count on the solved sector times the "
        "sectors); wavelength: circumference at r0 + l0/2 over it (D0); index: unstable "
        "directions (0: stable). Rippled equilibria: distinct ones; '+k turned': solutions "
        "with the ripple count and energy (to 1e-6) of another, the same ripples turned by half "
        "a wavelength, one equilibrium of the whole annulus. Each run's date, commit, machine "
        "and settings: "
        f"benchmarks/results/{os.path.basename(runs_file(args))}.",
        "",
        "| l0 | tau_n | DoFs | axisymmetric index | rippled equilibria | minimum: Pi | ripples | "
        "wavelength | index | found by | wall [s] (ranks) |",
        "|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    details = ["", "Every solution, by energy:", "",
               "| l0 | id | Pi | ripples | wavelength | index | found by |",
               "|---|---|---|---|---|---|---|"]
    for width, r in results.items():
        if "failed" in r:
            lines.append(f"| {width} | failed ({r['failed']}) after {r['elapsed']:.0f} s "
                         "| | | | | | | | | |")
            continue
        sols = r["solutions"]
        first = next((x for x in sols if x["id"] == 0), {})
        best = next((x for x in sols if x["minimum"]), sols[0])
        distinct = distinct_rippled(sols)
        copies = sum(rippled(x) for x in sols) - len(distinct)
        n_rippled = f"{len(distinct)}" + (f" (+{copies} turned)" if copies else "")
        full = lambda x: None if x.get("ripples") is None else x["ripples"] * r["sector"]
        lines.append(
            f"| {width} | {r.get('tau_n', COMMON):g} | {r['dofs']} | {first.get('index', '-')} | "
            f"{n_rippled} | "
            f"{fmt(best['energy'], 4)} | {fmt(full(best))} | {fmt(best.get('wavelength'))} | "
            f"{best.get('index', '-')} | {best['found_by']} | {r['elapsed']:.0f} "
            f"({r['ranks']}) |")
        for x in sols:
            details.append(f"| {width} | {x['id']} | {fmt(x['energy'], 4)} | {fmt(full(x))} | "
                           f"{fmt(x.get('wavelength'))} | {x.get('index', '-')} | "
                           f"{x['found_by']} |")
    return "\n".join(lines + details) + "\n"


def plot(results, path, label):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("no matplotlib: the plot is not drawn")
        return
    figure, ax = plt.subplots(figsize=(5.5, 4))
    xs, ys, ox, oy = [], [], [], []
    for width, r in results.items():
        if "failed" in r:
            continue
        best = next((x for x in r["solutions"] if x["minimum"]), None)
        if best and rippled(best) and best.get("wavelength"):
            xs.append(L0[width])
            ys.append(best["wavelength"])
        w = onset_wavelength(width)
        if w:
            ox.append(L0[width])
            oy.append(w)
    ax.plot(xs, ys, "o-", label=f"minimum-energy equilibrium at {label}")
    ax.plot(ox, oy, "s--", markerfacecolor="none", label="critical mode at onset")
    ax.set_xlabel("electrode width l0 (D0)")
    ax.set_ylabel("ripple wavelength (D0)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    figure.tight_layout()
    figure.savefig(path, dpi=120)
    print(f"wrote {path}")


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--widths", nargs="+", default=["20", "40", "53", "80", "120"])
    parser.add_argument("--ranks", type=int, default=2)
    parser.add_argument("--modes", type=int, default=3,
                        help="Deflation/Start from unstable modes")
    parser.add_argument("--time-limit", type=float, default=120,
                        help="Deflation/Time limit (s) of the alpha schedule after the starts")
    parser.add_argument("--maximum-iterations", type=int, default=80,
                        help="Deflation/Maximum iterations of one deflated solve")
    parser.add_argument("--branches", type=int, default=3,
                        help="the rippled branches of the first bifurcations, followed from "
                             "0.95 times the onset (onset_runs.json) up to the load, "
                             "where their states seed the search (0: none)")
    parser.add_argument("--locate-tolerance", type=float, default=1e-2,
                        help="Branches/Locate tolerance: the bifurcations only start the "
                             "branches here (the onsets are located to 1e-3 by "
                             "onset_table.py)")
    parser.add_argument("--refinements", type=int, default=0)
    parser.add_argument("--onset-factor", type=float, default=0,
                        help="study each width at this factor times its onset (onset_runs.json) "
                             "instead of the common tau_n 0.6176 (0)")
    parser.add_argument("--reuse", action="store_true",
                        help="take the runs kept in benchmarks/results/annulus_study_runs.json")
    parser.add_argument("--executable", default=buckle_runs.EXECUTABLE)
    args = parser.parse_args()

    executable = buckle_runs.private_copy(args.executable)
    report = os.path.join(buckle_runs.RESULTS, f"annulus_study{tag(args)}.md")
    kept = {}
    if os.path.exists(runs_file(args)):
        with open(runs_file(args)) as f:
            kept = json.load(f)
    results = {}
    for width in args.widths:
        if args.reuse and width in kept and "failed" not in kept[width]:
            results[width] = kept[width]
            continue
        print(f"running l0 {width} ...", flush=True)
        results[width] = kept[width] = run(width, args, executable)
        with open(runs_file(args), "w") as f:
            json.dump(kept, f, indent=1)
        buckle_runs.write_report(report, table(results, args))
    buckle_runs.write_report(report, table(results, args))
    plot(results, os.path.join(buckle_runs.RESULTS, f"annulus_study{tag(args)}.png"),
         f"{args.onset_factor:g} x onset" if args.onset_factor else f"tau_n {COMMON}")


if __name__ == "__main__":
    main()
