#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-2.1-or-later
"""The strip's reduced cells against the full strip's deflation search (issue 32).

A state of the strip (prm/paper/strip.prm: height H0 = 250, u_y = 0 at both ends) that is
mirror symmetric about the planes y = j H0 / k lives on the cell 0 <= y <= H0 / k: the cell's
ends hold u_y = 0, which is the mirror condition, and the cell's state mirrored k - 1 times is
an equilibrium of the whole strip with k times the cell's energy and ripple count. So the
deflation search of the shipped strip file run on the cell (its `Height` set to H0 / k, every
other entry as shipped: the coarse-mesh search, the fine-mesh finish, the index) finds the
strip's states of that symmetry at a fraction of the cost, and the cells together say which
number of ripples along the electrode has the lowest energy per strip.

Runs, in one go and with one private copy of the executable:

  full      prm/paper/strip.prm as a user types it (k = 1: the whole strip);
  k = K     the same file with `Height = 250 / K`, for each K of --cells.

Writes

  benchmarks/results/strip_cells.md     per cell: its states with Pi and ripples per full
                                        strip (K times the cell's), index, found by; the
                                        lowest per strip marked; the full search's states
  benchmarks/results/strip_cells.csv    one row per state
  benchmarks/results/strip_cells.png    Pi per strip against the wavelength along y
  benchmarks/results/strip_cells-{full,kK}.log

    python3 benchmarks/strip_cells.py [--cells 2 3 4 5 6 8] [--ranks 2] [--reuse]
        [--second-solver K ...]

--reuse reads the runs already in output/benchmark-strip-* instead of running them again;
--second-solver runs the cells K again with LU and compares the two sets of states.
"""
import argparse
import csv
import os

import buckle_runs

RESULTS = buckle_runs.RESULTS
STRIP = os.path.join(buckle_runs.ROOT, "prm", "paper", "strip.prm")
HEIGHT = 250.0


# The direct solvers compared by --second-solver: the shipped one and LU.
TAGS = {"MUMPS LDL^T": "", "Amesos_Mumps": "-lu"}


def output_of(k, solver="MUMPS LDL^T"):
    base = "output/benchmark-strip-full" if k == 1 else f"output/benchmark-strip-cell-{k}"
    return base + TAGS[solver]


def run_cell(k, ranks, executable, solver="MUMPS LDL^T"):
    """Run the shipped strip file on the cell H0 / k (k = 1: as shipped) with the direct
    solver @p solver; its wall time."""
    output = output_of(k, solver)
    text = f"include {STRIP}\nset Output directory = {output}\n"
    if k > 1:
        text += f"subsection Strip\n  set Height = {HEIGHT / k!r}\nend\n"
    if TAGS[solver]:
        text += f"subsection Linear solver\n  set Direct solver = {solver}\nend\n"
    name = ("full" if k == 1 else f"k{k}") + TAGS[solver]
    status, _, elapsed = buckle_runs.run(
        text, ranks, executable, os.path.join(RESULTS, f"strip_cells-{name}.log"),
        output_directory=output)
    if status != 0:
        raise SystemExit(f"the run on the cell k = {k} failed ({status})")
    return elapsed


def states(k, solver="MUMPS LDL^T"):
    """The states the run on cell k found, per full strip: dicts of k, id, Pi, ripples,
    wavelength, index, found_by, cell_energy."""
    s = buckle_runs.read_summary(output_of(k, solver))
    if s is None:
        raise SystemExit(f"no summary.json in {output_of(k, solver)}")
    rows = []
    for x in buckle_runs.solutions_by_energy(s):
        if x.get("energy") is None:
            continue
        ripples = None if x.get("ripples") is None else k * x["ripples"]
        rows.append({"k": k, "id": x["id"], "cell_energy": x["energy"],
                     "energy": k * x["energy"], "ripples": ripples,
                     "wavelength": HEIGHT / ripples if ripples else None,
                     "index": x.get("index"), "found_by": x.get("found_by", ""),
                     "dofs": s["dofs"]})
    return rows


def domain(k, full, prefix):
    return full if k == 1 else f"{prefix}H0/{k}"


def fmt(v, spec):
    return "-" if v is None else format(v, spec)


def same_state(x, y, tolerance=1e-5):
    """Whether @p x and @p y are one state of the whole strip: the same ripple count and Pi to
    @p tolerance relative, above the gaps between the cells' meshes (mirror images and the
    shifted copies of one ripple pattern have the same energy and count once)."""
    return (x["ripples"] == y["ripples"]
            and abs(x["energy"] - y["energy"]) <= tolerance * abs(y["energy"]))


def distinct(rows):
    """The distinct states of the whole strip among @p rows (a state of cell H0/k is also one
    of H0/(k/j) for j dividing k, on a different mesh)."""
    kept = []
    for r in sorted(rows, key=lambda r: r["energy"]):
        if not any(same_state(r, q) for q in kept):
            kept.append(r)
    return kept


def same_sets(a, b):
    """Whether the distinct states @p a and @p b agree one for one."""
    return (len(a) == len(b) and all(any(same_state(x, y) for y in b) for x in a)
            and all(any(same_state(y, x) for x in a) for y in b))


def figure(rows, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    for k in sorted({r["k"] for r in rows}):
        pts = [r for r in rows if r["k"] == k and r["wavelength"]]
        label = "full strip search" if k == 1 else f"cell H0/{k}"
        ax.plot([r["wavelength"] for r in pts], [r["energy"] for r in pts],
                "ks" if k == 1 else "o", mfc="none" if k == 1 else None, ms=9 if k == 1 else 5,
                label=label)
    best = min((r for r in rows if r["k"] > 1 and r["wavelength"]), key=lambda r: r["energy"])
    ax.plot([best["wavelength"]], [best["energy"]], "r*", ms=14, label="cells' minimum")
    ax.set_ylim(best["energy"] - 1, best["energy"] + 20)  # the low states; the rest above
    ax.set_xscale("log")
    ax.set_xlabel("wavelength along the electrode [D0] (H0 / ripples)")
    ax.set_ylabel("Pi of the whole strip (states up to 20 above the lowest)")
    ax.legend(fontsize=8)
    ax.set_title("strip: states of the reduced cells against the full search")
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--cells", type=int, nargs="+", default=[2, 3, 4, 5, 6, 8])
    parser.add_argument("--ranks", type=int, default=2)
    parser.add_argument("--reuse", action="store_true",
                        help="read the runs already in output/ instead of running them again")
    parser.add_argument("--second-solver", type=int, nargs="*", default=[], metavar="K",
                        help="also run these cells with LU (Amesos_Mumps) and compare the states")
    args = parser.parse_args()
    executable = buckle_runs.private_copy()

    def wall(k, solver="MUMPS LDL^T"):
        s = buckle_runs.read_summary(output_of(k, solver)) if args.reuse else None
        return s["wall_time"] if s else run_cell(k, args.ranks, executable, solver)

    walls = {k: wall(k) for k in [1] + args.cells}
    lu_walls = {k: wall(k, "Amesos_Mumps") for k in args.second_solver}
    rows = [r for k in [1] + args.cells for r in states(k)]
    figure(rows, os.path.join(RESULTS, "strip_cells.png"))

    full = [r for r in rows if r["k"] == 1]
    cells = [r for r in rows if r["k"] > 1]
    best_full = min(full, key=lambda r: r["energy"])
    best_cell = min(cells, key=lambda r: r["energy"])
    lines = [
        f"The strip's reduced cells against the full strip ({buckle_runs.stamp()}, "
        f"{args.ranks} ranks; command `{buckle_runs.command_line()}`). prm/paper/strip.prm "
        "as shipped, on the whole strip (k = 1) and with `Height = 250 / k`: a cell's state "
        "mirrored k - 1 times is a state of the whole strip with k times its energy and "
        "ripple count; Pi and ripples below are per whole strip, the index is on the run's "
        "own domain.",
        "",
        "| domain | DoFs (fine) | wall [s] | states | lowest Pi per strip | its ripples | "
        "wavelength [D0] | index |",
        "|---|---|---|---|---|---|---|---|"]
    for k in [1] + args.cells:
        mine = [r for r in rows if r["k"] == k]
        b = min(mine, key=lambda r: r["energy"])
        lines.append(f"| {domain(k, 'full strip', 'cell ')} | {b['dofs']} | {walls[k]:.0f} | "
                     f"{len(mine)} | {b['energy']:.4f} | {fmt(b['ripples'], 'g')} | "
                     f"{fmt(b['wavelength'], '.1f')} | {fmt(b['index'], 'd')} |")
    cell_time = sum(walls[k] for k in args.cells)
    lines += [
        "",
        f"Cells' minimum: Pi {best_cell['energy']:.4f} per strip, {fmt(best_cell['ripples'], 'g')}"
        f" ripples (wavelength {fmt(best_cell['wavelength'], '.1f')}), on cell H0/{best_cell['k']}"
        f" (index {fmt(best_cell['index'], 'd')}); the full search's minimum: Pi "
        f"{best_full['energy']:.4f}, {fmt(best_full['ripples'], 'g')} ripples (index "
        f"{fmt(best_full['index'], 'd')}); relative difference "
        f"{abs(best_cell['energy'] - best_full['energy']) / abs(best_full['energy']):.2e}. "
        f"All cells together: {cell_time:.0f} s.",
        "",
        f"Distinct states of the whole strip: {len(distinct(full))} from the full search, "
        f"{len(distinct(cells))} from the cells together, "
        f"{len(distinct(full + cells))} from both."]
    for k in args.second_solver:
        lu = states(k, "Amesos_Mumps")
        ldlt = [r for r in cells if r["k"] == k]
        lines += [
            "",
            f"Cell H0/{k} again with LU (`Direct solver = Amesos_Mumps`, {lu_walls[k]:.0f} s): "
            f"{len(distinct(lu))} distinct states (LDL^T: {len(distinct(ldlt))}), lowest Pi "
            f"{min(r['energy'] for r in lu):.4f}; the same set as with LDL^T (energies to 1e-5, "
            f"ripple counts): {'yes' if same_sets(distinct(lu), distinct(ldlt)) else 'NO'}."]
        for r in lu:
            r["k"] = f"{r['k']} LU"
        rows += lu
    lines += [
        "",
        "Every state, per whole strip:",
        "",
        "| domain | id | Pi | ripples | wavelength | index | found by |",
        "|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {domain(r['k'], 'full', '')} | {r['id']} | "
                     f"{r['energy']:.4f} | {fmt(r['ripples'], 'g')} | "
                     f"{fmt(r['wavelength'], '.1f')} | {fmt(r['index'], 'd')} | {r['found_by']} |")
    lines += ["", "![Pi per strip against the wavelength](strip_cells.png)"]
    with open(os.path.join(RESULTS, "strip_cells.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    buckle_runs.write_report(os.path.join(RESULTS, "strip_cells.md"), "\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
