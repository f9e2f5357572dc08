#!/usr/bin/env python3
"""Accuracy versus cost for prm/disc.prm: a ladder of resolutions and Newton tolerances.

Runs the Release build on each resolution of the ladder below (every run is
prm/disc.prm with a few entries overridden), parses what the program prints,
and writes a Markdown table (benchmarks/results/accuracy_cost.md) and a plot
(benchmarks/results/accuracy_cost.png): DoFs, wall time, peak memory, energy
Pi, central deflection, their errors against a reference, and the observed
convergence orders.

The reference is a Richardson extrapolation of the in-plane ladder (element
size over the electrode 14.1, 10, 7.1 at one global refinement: ratio sqrt 2)
when its three energies converge monotonically, otherwise the finest run.
The orders are the observed orders of that ladder and of global refinement.

    python3 benchmarks/accuracy_cost.py [--ranks 2] [--large] [--cases NAME ...]

--large adds Q2 with two global refinements (~1e6 DoFs, iterative solver) and
Q3 with one (direct): minutes to an hour each and 10-20 GiB on this machine.
"""
import argparse
import math
import os
import platform
import re
import shutil
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
RESULTS = os.path.join(ROOT, "benchmarks", "results")


def case(name, what, refinements=1, degree=2, size=10.0, solver="direct",
         relative_tolerance=None, large=False):
    clamp = 4 * size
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


SQRT2 = math.sqrt(2.0)
CASES = [
    case("q2-r0", "Q2, coarse mesh only", refinements=0),
    case("q2-r1-h14", "Q2, 1 refinement, in-plane size 14.1", size=10 * SQRT2),
    case("q2-r1", "Q2, 1 refinement (prm/disc.prm)"),
    case("q2-r1-h7", "Q2, 1 refinement, in-plane size 7.1", size=10 / SQRT2),
    case("q3-r0", "Q3, coarse mesh only", refinements=0, degree=3),
    case("q2-r1-tol1e-4", "Q2, 1 refinement, Newton relative tolerance 1e-4",
         relative_tolerance=1e-4),
    case("q2-r1-tol1e-6", "Q2, 1 refinement, Newton relative tolerance 1e-6",
         relative_tolerance=1e-6),
    case("q2-r1-tol1e-10", "Q2, 1 refinement, Newton relative tolerance 1e-10",
         relative_tolerance=1e-10),
    case("q3-r1", "Q3, 1 refinement", degree=3, large=True),
    case("q2-r2", "Q2, 2 refinements (iterative)", refinements=2, solver="iterative",
         large=True),
]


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
        "residual": grab(r"final residual\s+=\s+([0-9.eE+-]+)"),
    }


def run(c, ranks, executable):
    """Run one case; its parsed results (or 'failed')."""
    log_path = os.path.join(RESULTS, f"accuracy_cost-{c['name']}.log")
    with tempfile.NamedTemporaryFile("w", suffix=".prm", delete=False) as f:
        f.write(f"include {os.path.join(ROOT, 'prm', 'disc.prm')}\n"
                f"set Output directory = output/accuracy-cost-{c['name']}\n"
                f"subsection Output\n  set Write VTU = false\nend\n" + c["overrides"])
        name = f.name
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    command = ["mpirun", "-np", str(ranks), "--oversubscribe", executable, name]
    start = time.time()
    out = subprocess.run(command, cwd=ROOT, env=env, capture_output=True, text=True)
    elapsed = time.time() - start
    os.unlink(name)
    with open(log_path, "w") as f:
        f.write(out.stdout + out.stderr)
    if out.returncode != 0:
        sys.stderr.write(out.stderr[-2000:])
        return {"failed": out.returncode, "elapsed": elapsed}
    r = parse(out.stdout)
    r["elapsed"] = elapsed
    return r


def richardson(coarse, medium, fine, ratio):
    """Extrapolated value and observed order of three values at sizes h r^2, h r, h."""
    d1, d2 = medium - coarse, fine - medium
    if d1 == 0 or d2 == 0 or d1 * d2 < 0 or abs(d2) >= abs(d1):
        return None, None
    order = math.log(abs(d1 / d2)) / math.log(ratio)
    return fine + d2 / (ratio ** order - 1), order


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--ranks", type=int, default=2)
    parser.add_argument("--large", action="store_true")
    parser.add_argument("--cases", nargs="+", help="run only these (names in the table)")
    parser.add_argument("--executable", default=os.path.join(ROOT, "build", "buckle"))
    args = parser.parse_args()
    os.makedirs(RESULTS, exist_ok=True)
    # A copy, so that rebuilding during a long benchmark does not change it.
    executable = os.path.join(tempfile.mkdtemp(), "buckle")
    shutil.copy(args.executable, executable)

    load_before = os.getloadavg()[0]
    rows = []
    for c in CASES:
        if args.cases and c["name"] not in args.cases:
            continue
        if c["large"] and not args.large and not args.cases:
            continue
        print(f"running {c['name']} ({c['what']}) on {args.ranks} rank(s) ...", flush=True)
        rows.append((c, run(c, args.ranks, executable)))
    done = {c["name"]: r for c, r in rows if "failed" not in r}

    # The reference: Richardson on the in-plane ladder, else the finest run.
    ladder = [done.get(n) for n in ("q2-r1-h14", "q2-r1", "q2-r1-h7")]
    reference, how, orders = {}, "", {}
    for key in ("energy", "deflection"):
        if all(ladder):
            value, order = richardson(*(r[key] for r in ladder), SQRT2)
            orders[key] = order
            if value is not None:
                reference[key] = value
    if len(reference) == 2:
        how = ("Richardson extrapolation of the in-plane ladder (sizes 14.1, 10, 7.1 at one "
               "refinement)")
    elif done:
        finest = max(done.values(), key=lambda r: r["dofs"])
        reference = {"energy": finest["energy"], "deflection": finest["deflection"]}
        how = f"the finest run ({finest['dofs']} DoFs)"
    coarse, fine = done.get("q2-r0"), done.get("q2-r1")
    if coarse and fine and reference:
        for key in ("energy", "deflection"):
            e0, e1 = abs(coarse[key] - reference[key]), abs(fine[key] - reference[key])
            if e0 > 0 and e1 > 0:
                orders[key + " (global refinement)"] = math.log(e0 / e1) / math.log(2)

    def error(r, key):
        if key not in reference or reference[key] == 0:
            return ""
        return f"{abs(r[key] - reference[key]) / abs(reference[key]):.2e}"

    lines = [
        f"Accuracy versus cost of `prm/disc.prm` on {os.cpu_count()} cores "
        f"({platform.processor() or platform.machine()}), {args.ranks} MPI rank(s), "
        f"{time.strftime('%Y-%m-%d')}; load average before the runs {load_before:.1f}. "
        f"Command: `python3 benchmarks/accuracy_cost.py"
        f"{' --large' if args.large else ''}`.",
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
        label = key if "(" in key else key + " (in-plane ladder)"
        lines.append(f"- observed order, {label}: "
                     + ("not monotone" if order is None else f"{order:.2f}"))
    text = "\n".join(lines) + "\n"
    with open(os.path.join(RESULTS, "accuracy_cost.md"), "w") as f:
        f.write(text)
    print(text)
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
