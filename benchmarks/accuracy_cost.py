#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-2.1-or-later
"""Accuracy versus cost for prm/disc.prm: a ladder of resolutions and Newton tolerances.

Runs the Release build on each resolution of the ladder below (every run is
prm/disc.prm with a few entries overridden), reads the run summary it writes
(output/accuracy-cost-NAME/summary.json), and writes a Markdown table (benchmarks/results/accuracy_cost.md) and a plot
(benchmarks/results/accuracy_cost.png): DoFs, wall time, peak memory, energy
Pi, central deflection, their errors against a reference, and the observed
convergence orders. Each run's log is kept as
benchmarks/results/accuracy_cost-NAME.log; --from-logs rebuilds the table and
the plot from them without running (parsing the logs, which predate
summary.json).

The in-plane sizes are those of the coarse mesh (a global refinement halves
them and doubles the layers through the thickness); the element size at the
clamp equals the one over the electrode except in the case that reproduces
the former default (40 D0 at the clamp), whose clamp elements dominate its
error. The reference is a Richardson extrapolation of the one-refinement
ladder (coarse sizes 20, 14.1, 10: ratio sqrt 2) when its energies converge
monotonically, otherwise the finest run.

    python3 benchmarks/accuracy_cost.py [--ranks 2] [--large] [--cases NAME ...]
                                        [--from-logs]

--large adds Q2 with two global refinements (~7e5 DoFs, iterative solver: the
8x larger problem), Q3 with one (direct) and Q2 with three (5.3e6 DoFs,
matrix-free, no stability analysis): many minutes each and 10-20 GiB on this
machine. With refinements 1-3 the report adds the Richardson estimate of that
global-refinement ladder against the reference.
"""
import argparse
import math
import os
import time

import buckle_runs

RESULTS = buckle_runs.RESULTS
SQRT2 = math.sqrt(2.0)


def case(name, what, refinements=1, degree=2, size=10.0, clamp=None, solver="direct",
         relative_tolerance=None, large=False):
    clamp = size if clamp is None else clamp
    text = (f"subsection Discretisation\n  set Global refinements = {refinements}\n"
            f"  set Polynomial degree = {degree}\nend\n"
            f"subsection Disc\n  set Element size in active region = {size}\n"
            f"  set Element size at clamp = {clamp}\nend\n"
            f"subsection Linear solver\n  set Type = {solver}\nend\n")
    if relative_tolerance is not None:
        text += f"subsection Newton\n  set Relative tolerance = {relative_tolerance}\nend\n"
    return {"name": name, "what": what, "refinements": refinements, "degree": degree,
            "size": size, "solver": solver, "tolerance": relative_tolerance,
            "overrides": text, "large": large}


H14 = 10 * SQRT2
H7 = 10 / SQRT2
CASES = [
    case("q2-r0-h20", "Q2, coarse mesh, h 20", refinements=0, size=20),
    case("q2-r0-h14", "Q2, coarse mesh, h 14.1", refinements=0, size=H14),
    case("q2-r0-h10", "Q2, coarse mesh, h 10", refinements=0, size=10),
    case("q2-r0-h7", "Q2, coarse mesh, h 7.1", refinements=0, size=H7),
    case("q2-r1-h20", "Q2, 1 refinement, h 20", size=20),
    case("q2-r1-h14", "Q2, 1 refinement, h 14.1 (prm/disc.prm)", size=H14),
    case("q2-r1-h10", "Q2, 1 refinement, h 10", size=10),
    case("q2-r1-h10-c40", "Q2, 1 refinement, h 10, clamp 40 (former default)", size=10,
         clamp=40),
    case("q3-r0-h20", "Q3, coarse mesh, h 20", refinements=0, degree=3, size=20),
    case("q3-r0-h14", "Q3, coarse mesh, h 14.1", refinements=0, degree=3, size=H14),
    case("q2-r1-h14-tol1e-4", "Q2, 1 refinement, h 14.1, Newton relative tolerance 1e-4",
         size=H14, relative_tolerance=1e-4),
    case("q2-r1-h14-tol1e-6", "Q2, 1 refinement, h 14.1, Newton relative tolerance 1e-6",
         size=H14, relative_tolerance=1e-6),
    case("q2-r2-h14", "Q2, 2 refinements, h 14.1 (iterative)", refinements=2, size=H14,
         solver="iterative", large=True),
    case("q3-r1-h14", "Q3, 1 refinement, h 14.1", degree=3, size=H14, large=True),
    case("q2-r3-h14", "Q2, 3 refinements, h 14.1 (matrix-free, no stability analysis)",
         refinements=3, size=H14, solver="matrix-free", large=True),
]
GLOBAL_LADDER = ("q2-r1-h14", "q2-r2-h14", "q2-r3-h14")
LADDER = ("q2-r1-h20", "q2-r1-h14", "q2-r1-h10")
COARSE_LADDER = ("q2-r0-h14", "q2-r0-h10", "q2-r0-h7")


def log_path(c):
    return os.path.join(RESULTS, f"accuracy_cost-{c['name']}.log")


def run(c, ranks, executable):
    """Run one case; its results from its summary.json (or 'failed')."""
    output = f"output/accuracy-cost-{c['name']}"
    text = (f"include {os.path.join(buckle_runs.ROOT, 'prm', 'disc.prm')}\n"
            f"set Output directory = {output}\n"
            f"subsection Output\n  set Write VTU = false\nend\n" + c["overrides"])
    if c["refinements"] >= 3:  # the stability analysis factorises the Jacobian: no room
        text += "subsection Stability\n  set Enabled = false\nend\n"
    status, _, elapsed = buckle_runs.run(text, ranks, executable, log_path(c),
                                           output_directory=output)
    if status != 0:
        return {"failed": status, "elapsed": elapsed}
    s = buckle_runs.read_summary(output)
    if not buckle_runs.completed(s):
        return {"failed": "no summary.json" if s is None else s["exit_reason"],
                "elapsed": elapsed}
    return buckle_runs.results(s)


def from_log(c):
    """The results of a case's kept log, or None.

    --from-logs only: the kept logs predate summary.json (and the output directories may hold a
    later run's), so this parses the log's results block.
    """
    if not os.path.exists(log_path(c)):
        return None
    with open(log_path(c)) as f:
        r = buckle_runs.parse_log(f.read())
    return r if r["energy"] is not None else {"failed": "see log", "elapsed": 0.0}


def richardson(coarse, medium, fine, ratio):
    """Extrapolated value and observed order of three values at sizes h r^2, h r, h."""
    d1, d2 = medium - coarse, fine - medium
    if d1 == 0 or d2 == 0 or d1 * d2 < 0 or abs(d2) >= abs(d1):
        return None, None
    order = math.log(abs(d1 / d2)) / math.log(ratio)
    return fine + d2 / (ratio ** order - 1), order


def global_ladder(done, reference):
    """The Richardson estimate of the global-refinement ladder (refinements 1-3, h 14.1: the
    element size and the layers halved together) against @p reference, as report lines."""
    ladder = [done.get(n) for n in GLOBAL_LADDER]
    if not all(ladder):
        return []
    lines = []
    for key in ("energy", "deflection"):
        value, order = richardson(*(r[key] for r in ladder), 2.0)
        if value is None:
            lines.append(f"- {key}, global-refinement ladder (refinements 1-3): not monotone")
            continue
        lines.append(f"- {key}, Richardson on the global-refinement ladder (refinements 1-3, h "
                     f"14.1): {value:.6f}, observed order {order:.2f}; relative difference "
                     f"from the reference above "
                     f"{abs(value - reference[key]) / abs(reference[key]):.1e}")
    return lines


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--ranks", type=int, default=2)
    parser.add_argument("--large", action="store_true")
    parser.add_argument("--cases", nargs="+", help="run only these (names in the table)")
    parser.add_argument("--from-logs", action="store_true",
                        help="rebuild the table and plot from the kept logs")
    parser.add_argument("--executable", default=buckle_runs.EXECUTABLE)
    args = parser.parse_args()
    os.makedirs(RESULTS, exist_ok=True)
    if not args.from_logs:
        # A copy, so that rebuilding during a long benchmark does not change it.
        executable = buckle_runs.private_copy(args.executable)

    load_before = os.getloadavg()[0]
    rows = []
    for c in CASES:
        if args.from_logs:
            r = from_log(c)
            if r is not None:
                rows.append((c, r))
            continue
        if args.cases and c["name"] not in args.cases:
            continue
        if c["large"] and not args.large and not args.cases:
            continue
        print(f"running {c['name']} ({c['what']}) on {args.ranks} rank(s) ...", flush=True)
        rows.append((c, run(c, args.ranks, executable)))
    done = {c["name"]: r for c, r in rows if "failed" not in r}

    # The reference: Richardson on the one-refinement ladder, else the finest run.
    reference, how, orders = {}, "", {}
    for label, names in (("one refinement", LADDER), ("coarse mesh", COARSE_LADDER)):
        ladder = [done.get(n) for n in names]
        if not all(ladder):
            continue
        for key in ("energy", "deflection"):
            value, order = richardson(*(r[key] for r in ladder), SQRT2)
            orders[f"{key} (in-plane ladder, {label})"] = order
            if label == "one refinement" and value is not None:
                reference[key] = value
    if len(reference) == 2:
        how = ("Richardson extrapolation of the one-refinement ladder (coarse sizes 20, 14.1, "
               "10, clamp = active)")
    elif done:
        finest = max(done.values(), key=lambda r: r["dofs"])
        reference = {"energy": finest["energy"], "deflection": finest["deflection"]}
        how = f"the finest run ({finest['dofs']} DoFs)"
    coarse, fine = done.get("q2-r0-h14"), done.get("q2-r1-h14")
    if coarse and fine and reference:
        for key in ("energy", "deflection"):
            e0, e1 = abs(coarse[key] - reference[key]), abs(fine[key] - reference[key])
            if e0 > 0 and e1 > 0:
                orders[key + " (global refinement, h 14.1)"] = math.log(e0 / e1) / math.log(2)

    def error(r, key):
        if key not in reference or reference[key] == 0:
            return ""
        return f"{abs(r[key] - reference[key]) / abs(reference[key]):.2e}"

    when = ("from the kept logs" if args.from_logs else
            f"{time.strftime('%Y-%m-%d')}; load average before the runs {load_before:.1f}")
    lines = [
        f"Accuracy versus cost of `prm/disc.prm` on {buckle_runs.machine()}, "
        f"{args.ranks} MPI rank(s), {when}. Command: `{buckle_runs.command_line()}`.",
        "",
        f"Reference: {how}: Pi = {reference.get('energy', float('nan')):.6f}, "
        f"central deflection = {reference.get('deflection', float('nan')):.5f}.",
        "",
        "| case | DoFs | Newton its (all / final mesh) | wall [s] | peak memory per rank [MiB] "
        "| energy Pi | rel. error Pi | central deflection | rel. error |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for c, r in rows:
        if "failed" in r:
            lines.append(f"| {c['what']} | failed (status {r['failed']}) | | "
                         f"{r['elapsed']:.1f} | | | | | |")
            continue
        lines.append(
            f"| {c['what']} | {r['dofs']} | {r['newton']} / {r['newton_fine']} | {r['wall']:.1f} "
            f"| {r['memory']:.0f} | {r['energy']:.6f} | {error(r, 'energy')} "
            f"| {r['deflection']:.5f} | {error(r, 'deflection')} |")
    lines.append("")
    for key, order in orders.items():
        lines.append(f"- observed order, {key}: "
                     + ("not monotone" if order is None else f"{order:.2f}"))
    lines += global_ladder(done, reference)
    buckle_runs.write_report(os.path.join(RESULTS, "accuracy_cost.md"), "\n".join(lines) + "\n")
    plot(rows, reference)


def plot(rows, reference):
    """Relative errors of Pi and the central deflection against DoFs and wall time."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib missing: no plot")
        return
    resolution = [(c, r) for c, r in rows
                  if "failed" not in r and c["tolerance"] is None and reference]
    if not resolution:
        return
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for key, marker in (("energy", "o"), ("deflection", "s")):
        points = [(r["dofs"], r["wall"], abs(r[key] - reference[key]) / abs(reference[key]),
                   c["name"]) for c, r in resolution if key in reference]
        points = [p for p in points if p[2] > 0]
        for ax, x in zip(axes, (0, 1)):
            ax.loglog([p[x] for p in points], [p[2] for p in points], marker,
                      label="Pi" if key == "energy" else "central deflection")
            for p in points:
                ax.annotate(p[3], (p[x], p[2]), fontsize=7, xytext=(3, 3),
                            textcoords="offset points")
    axes[0].set_xlabel("DoFs")
    axes[1].set_xlabel("wall time [s]")
    for ax in axes:
        ax.set_ylabel("relative error against the reference")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend()
    fig.suptitle("prm/disc.prm: accuracy versus cost")
    fig.tight_layout()
    fig.savefig(os.path.join(RESULTS, "accuracy_cost.png"), dpi=120)
    print("plot: benchmarks/results/accuracy_cost.png")


if __name__ == "__main__":
    main()
