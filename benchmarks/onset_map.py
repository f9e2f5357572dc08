#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-2.1-or-later
"""The onset map of the annuli in the axisymmetric model (SPEC 8), and its check against 3D.

The map: for each electrode width l0 and fringing strength kappa of a grid, and for
rho_g = 3.6e-4 and 0, the axisymmetric model (prm/paper/annulus-l0-53.prm's geometry and
element sizes, the electrode width changed, the outer radius kept) follows the axisymmetric
state up in tau_n (tau_t = kappa tau_n D0 / s0) with its stability by Fourier modes
m = 0 ... 40 on the full circle, until the index first changes; summary.json gives the
located tau_n_c and the critical wavenumber m. With rho_g = 0 the flat sheet first bulges
(m = 0): the run switches onto the bulge and the onset is the bulge's first bifurcation, as
in benchmarks/onset_table.py. Runs two at a time on one rank each (the 2D problems are
small). Writes benchmarks/results/onset_map.md (tables of tau_n_c and m), onset_map.png
(heat maps), onset_map_runs.json (each run's result, date and commit) and one log per run.

The check (--check): the five widths' own prm files (prm/paper/annulus-l0-L0.prm: their
meshes and simulated domains, whose admitted wavenumbers the analysis counts) at kappa 0.6,
both gravities, against the 3D onsets of benchmarks/results/onset_runs.json (coarse meshes).

    python3 benchmarks/onset_map.py [--widths 20 40 53 80 120] [--kappas 0 0.2 0.4 0.6 0.8 1]
        [--gravities 3.6e-4 0] [--jobs 2] [--check] [--reuse]
"""
import argparse
import concurrent.futures
import json
import os

import buckle_runs

ROOT = buckle_runs.ROOT
RUNS = os.path.join(buckle_runs.RESULTS, "onset_map_runs.json")
WIDTHS = {"20": 20.0, "40": 40.0, "53": 160.0 / 3, "80": 80.0, "120": 120.0}
START = {3.6e-4: 0.15, 0.0: 1e-4}  # where the branch starts
MAXIMUM = 1.0  # where it stops
MAXIMUM_WAVENUMBER = 40


def run(width, kappa, gravity, check, executable):
    """The onset of one grid point (or, with @p check, of the width's own prm file)."""
    case = f"annulus-l0-{width}" if check else "annulus-l0-53"
    prm = os.path.join(ROOT, "prm", "paper", case + ".prm")
    name = (f"onset-axisymmetric-{width}-g{gravity:g}" if check else
            f"onset-map-{width}-k{kappa:g}-g{gravity:g}")
    output = f"output/benchmark-{name}"
    settings = [f"Loads/Gravity={gravity}", f"Loads/Normal traction={START[gravity]}",
                f"Loads/Fringing strength={kappa}", "Discretisation/Global refinements=0",
                "Deflation/Enabled=false", "Stability/Eigenvalues=1",
                # Per mode its eigenvalue nearest 0 only, also where it is unstable: the
                # crossing one near the onset, and no search for deeply unstable ones.
                "Stability/Unstable eigenpairs=0",
                f"Stability/Maximum wavenumber={MAXIMUM_WAVENUMBER}", "Branches/Enabled=true",
                "Branches/Parameter=tau_n", "Branches/Step=2", "Branches/Maximum step=4",
                f"Branches/Maximum={MAXIMUM}", "Branches/Maximum points=80",
                "Branches/Stop at first bifurcation=true", "Branches/Switch branches=false"]
    if not check:
        settings += [f"Annulus/Electrode width={WIDTHS[width]!r}", "Annulus/Domain=full"]
    if gravity == 0:
        settings += ["Branches/Switch branches=true", "Branches/Switched halves=one",
                     "Branches/Maximum branches=2", "Branches/Switch amplitude=1"]
    text = (f"include {prm}\nset Model = axisymmetric\nset Output directory = {output}\n"
            + buckle_runs.NO_SELECTION
            + buckle_runs.overrides(settings))
    log_path = os.path.join(buckle_runs.RESULTS, "onset_map", name + ".log")
    status, _, elapsed = buckle_runs.run(text, 1, executable, log_path, output_directory=output,
                                         bind=False)
    s = buckle_runs.read_summary(output)
    r = {"elapsed": elapsed, "measured": buckle_runs.stamp()}
    if status != 0 or not buckle_runs.completed(s):
        r["failed"] = status if status != 0 else (s or {}).get("exit_reason", "no summary")
        return r
    r["dofs"] = s.get("dofs")
    r["start_index"] = buckle_runs.first_solution(s).get("index")
    points = [p for p in s["branches"]["special_points"] if p["type"] == "bifurcation"]
    if gravity == 0 and points and round(points[0]["wavenumber"]) == 0:
        r["bulge"] = points[0]["parameter"]
        points = [p for p in points if p["branch"] == 1]
    if points:
        r.update({k: points[0][k] for k in ("parameter", "parameter_low", "parameter_high",
                                             "wavenumber", "wavelength", "located")})
    return r


def key(width, kappa, gravity, check):
    return json.dumps([width, kappa, gravity, "check" if check else "map"])


def table(title, rows, columns, cell):
    lines = [f"**{title}**", "", "| | " + " | ".join(columns) + " |",
             "|---|" + "---|" * len(columns)]
    for label, values in rows:
        lines.append(f"| {label} | " + " | ".join(cell(v) for v in values) + " |")
    return lines + [""]


def onset_text(r):
    if r is None or "failed" in r:
        return "failed"
    if r.get("start_index"):
        return f"unstable at the start (index {r['start_index']})"
    if "parameter" not in r:
        return f"none to {MAXIMUM:g}"
    m = round(r["wavenumber"])
    # At the largest wavenumber analysed the critical one may lie beyond it.
    return f"{r['parameter']:.4g} (m {m}{'+' if m == MAXIMUM_WAVENUMBER else ''})"


def picture(args, results, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
    figure, axes = plt.subplots(1, len(args.gravities), figsize=(6 * len(args.gravities), 4.5))
    axes = np.atleast_1d(axes)
    for ax, gravity in zip(axes, args.gravities):
        values = np.full((len(args.kappas), len(args.widths)), np.nan)
        for i, kappa in enumerate(args.kappas):
            for j, width in enumerate(args.widths):
                r = results.get(key(width, kappa, gravity, False)) or {}
                values[i, j] = np.nan if r.get("start_index") else r.get("parameter", np.nan)
        image = ax.imshow(values, origin="lower", aspect="auto", cmap="viridis")
        for i, kappa in enumerate(args.kappas):
            for j, width in enumerate(args.widths):
                r = results.get(key(width, kappa, gravity, False)) or {}
                stable = "parameter" not in r or r.get("start_index")
                label = (f"none to {MAXIMUM:g}" if "parameter" not in r else
                         "unstable at start" if r.get("start_index") else
                         f"m {round(r['wavenumber'])}")
                ax.text(j, i, label, ha="center", va="center", fontsize=8,
                        color="0.3" if stable else "w")
        ax.set_xticks(range(len(args.widths)),
                      [f"{WIDTHS[w]:.4g}" for w in args.widths])
        ax.set_yticks(range(len(args.kappas)), [f"{k:g}" for k in args.kappas])
        ax.set_xlabel("electrode width l0 (D0)")
        ax.set_ylabel("fringing strength kappa")
        ax.set_title(f"onset tau_n_c, rho_g = {gravity:g} (critical m in the cells)")
        figure.colorbar(image, ax=ax)
    figure.tight_layout()
    figure.savefig(path, dpi=120)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--widths", nargs="+", default=list(WIDTHS), choices=list(WIDTHS))
    parser.add_argument("--kappas", nargs="+", type=float, default=[0, 0.2, 0.4, 0.6, 0.8, 1])
    parser.add_argument("--gravities", nargs="+", type=float, default=[3.6e-4, 0.0])
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--check", action="store_true",
                        help="also the five widths' own prm files against the 3D onsets")
    parser.add_argument("--reuse", action="store_true", help="take kept runs instead of running")
    parser.add_argument("--executable", default=buckle_runs.EXECUTABLE)
    args = parser.parse_args()
    executable = buckle_runs.private_copy(args.executable)
    kept = {}
    if os.path.exists(RUNS):
        with open(RUNS) as f:
            kept = json.load(f)
    cases = [(w, k, g, False) for g in args.gravities for k in args.kappas for w in args.widths]
    if args.check:
        cases += [(w, 0.6, g, True) for g in args.gravities for w in args.widths]
    todo = [c for c in cases if not (args.reuse and key(*c) in kept)]
    results = {key(*c): kept[key(*c)] for c in cases if key(*c) in kept}
    import time
    start = time.time()
    with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
        futures = {pool.submit(run, *c, executable): c for c in todo}
        for future in concurrent.futures.as_completed(futures):
            c = futures[future]
            results[key(*c)] = future.result()
            kept[key(*c)] = results[key(*c)]
            with open(RUNS, "w") as f:
                json.dump(kept, f, indent=1)
            print(f"{key(*c)}: {onset_text(results[key(*c)])}, "
                  f"{results[key(*c)]['elapsed']:.1f} s", flush=True)
    wall = time.time() - start
    if todo:
        # The wall time of the runs made now, kept with them.
        kept[json.dumps(["wall", len(todo), buckle_runs.command_line()])] = {
            "runs": len(todo), "jobs": args.jobs, "wall": wall, "measured": buckle_runs.stamp(),
            "command": buckle_runs.command_line()}
        with open(RUNS, "w") as f:
            json.dump(kept, f, indent=1)
    walls = [v for k, v in kept.items() if k.startswith('["wall"')]

    lines = [f"Onset map of the annuli, axisymmetric model with Fourier modes m = 0 ... 40 on the "
             f"full circle ({buckle_runs.stamp()}); command `{buckle_runs.command_line()}`. "
             f"The geometry and element sizes of prm/paper/annulus-l0-53.prm (disc diameter "
             f"666 2/3 D0, electrode outer radius 166 2/3 D0), the electrode width varied; the "
             f"axisymmetric branch followed up in tau_n from {START[3.6e-4]} (rho_g 3.6e-4) or "
             f"{START[0.0]} (rho_g 0, onto the bulge first). Each cell: tau_n_c (critical "
             f"full-circle wavenumber; m 40+: the largest analysed, so the critical one "
             f"may lie beyond). The runs were made {args.jobs} at a time on one rank each: "
             + "; ".join(f"{w['runs']} runs in {w['wall']:.0f} s wall ({w['measured']}, "
                         f"`{w['command']}`)" for w in walls) + ".", ""]
    for gravity in args.gravities:
        rows = [(f"kappa {k:g}", [results.get(key(w, k, gravity, False)) for w in args.widths])
                for k in args.kappas]
        lines += table(f"rho_g = {gravity:g}", rows,
                       [f"l0 = {WIDTHS[w]:.4g}" for w in args.widths], onset_text)
    if args.check:
        with open(os.path.join(buckle_runs.RESULTS, "onset_runs.json")) as f:
            three_d = json.load(f)
        lines += ["**Check against 3D** (each width's own prm file, its mesh and simulated "
                  "domain, kappa 0.6; 3D: benchmarks/results/onset_runs.json, coarse meshes)", "",
                  "| l0 | rho_g | axisymmetric tau_n_c (m) | 3D tau_n_c (m) | difference | "
                  "axisymmetric DoFs | 3D DoFs | wall axisymmetric / 3D (s) |",
                  "|---|---|---|---|---|---|---|---|"]
        for gravity in args.gravities:
            for w in args.widths:
                r = results.get(key(w, 0.6, gravity, True)) or {}
                d = three_d.get(json.dumps([w, gravity, "coarse"])) or {}
                gap = (f"{100 * (r['parameter'] - d['parameter']) / d['parameter']:+.2f} %"
                       if "parameter" in r and "parameter" in d else "-")
                lines.append(f"| {WIDTHS[w]:.4g} | {gravity:g} | {onset_text(r)} | "
                             f"{onset_text(d)} | {gap} | {r.get('dofs', '-')} | "
                             f"{d.get('dofs', '-')} | {r.get('elapsed', 0):.1f} / "
                             f"{d.get('elapsed', 0):.0f} |")
        lines.append("")
    buckle_runs.write_report(os.path.join(buckle_runs.RESULTS, "onset_map.md"), "\n".join(lines))
    picture(args, results, os.path.join(buckle_runs.RESULTS, "onset_map.png"))


if __name__ == "__main__":
    main()
