#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-2.1-or-later
"""The paper's annulus study redone by wavenumber selection (issue 32): which wavelength each
width selects, at the common load and at 1.2 times each width's onset.

For each electrode width l0 runs prm/paper/annulus-l0-L0.prm as shipped (the common
tau_n = 0.6176: 'Wavenumber selection' on, the onset's critical wavenumber m_c plus and minus
4, the quarter study's mesh) and, with --factor F (default 1.2), the same file at F times the
width's onset (onset_runs.json of benchmarks/onset_table.py, coarse mesh, with gravity; tau_t
follows at fixed kappa). Reads each run's summary.json and writes

  benchmarks/results/wavenumber_selection.md    per width and load: m_c and its onset, the
                                                selected k, its wavelength, gain and index,
                                                the onset's critical wavelength, the quarter
                                                study's minimum-energy wavelength, the wall
                                                time; the fits lambda = a + b l0 and
                                                lambda = b l0 with their residuals; then
                                                every k of every run
  benchmarks/results/wavenumber_selection.png   the selected wavelength against l0 at both
                                                loads, with the onset's critical wavelength
                                                and the quarter study's minimum
  benchmarks/results/wavenumber_selection_runs.json   the rows, stamped (--reuse reads them)
  benchmarks/results/wavenumber_selection-L0-LOAD.log  each run's log

    python3 benchmarks/wavenumber_selection.py [--widths 20 40 53 80 120] [--ranks 2]
        [--factor 1.2] [--reuse]
"""
import argparse
import json
import math
import os

import buckle_runs
from annulus_study import COMMON, L0, onset_of

RESULTS = buckle_runs.RESULTS
RUNS = os.path.join(RESULTS, "wavenumber_selection_runs.json")
R0 = 500 / 3  # the electrode's outer radius
QUARTER_STUDIES = {"common": "annulus_study_runs.json", "onset": "annulus_study-onset1.2_runs.json"}


def path_radius(width):
    """The radius of the ripple path, r0 + l0/2."""
    return R0 - L0[width] / 2


def run(width, load_name, load, ranks, executable):
    prm = os.path.join(buckle_runs.ROOT, "prm", "paper", f"annulus-l0-{width}.prm")
    output = f"output/benchmark-selection-{width}-{load_name}"
    text = f"include {prm}\nset Output directory = {output}\n"
    if load != COMMON:
        text += buckle_runs.overrides([f"Loads/Normal traction={load}"])
    log = os.path.join(RESULTS, f"wavenumber_selection-{width}-{load_name}.log")
    status, _, elapsed = buckle_runs.run(text, ranks, executable, log, output_directory=output)
    s = buckle_runs.read_summary(output)
    result = {"width": width, "load_name": load_name, "tau_n": load, "elapsed": elapsed,
              "ranks": ranks, "measured": buckle_runs.stamp()}
    if status != 0 or not buckle_runs.completed(s):
        result["failed"] = status if status != 0 else (s or {}).get("exit_reason", "no summary")
        return result
    result.update(s["wavenumber_selection"])
    return result


def quarter_minimum(width, load_name):
    """The quarter study's minimum-energy wavelength of @p width (None if not known)."""
    path = os.path.join(RESULTS, QUARTER_STUDIES[load_name])
    if not os.path.exists(path):
        return None
    with open(path) as f:
        r = json.load(f).get(width) or {}
    best = next((x for x in r.get("solutions", []) if x.get("minimum")), None)
    if not best or not best.get("ripples"):
        return None
    return best.get("wavelength")


def selected(r):
    """The selected row of run @p r: the crossed one of lowest gain, if below 0 (as the
    program selects); None: the axisymmetric state."""
    crossed = [x for x in r.get("rows", []) if x["status"] == "crossed" and x["gain"] < 0]
    return min(crossed, key=lambda x: x["gain"]) if crossed else None


def fit(points):
    """Least squares of lambda = a + b l0 and lambda = b l0 on (l0, lambda) @p points:
    ((a, b, rms residual), (b, rms residual))."""
    n = len(points)
    if n < 2:
        return None, None
    sx = sum(x for x, _ in points)
    sy = sum(y for _, y in points)
    sxx = sum(x * x for x, _ in points)
    sxy = sum(x * y for x, y in points)
    b = (n * sxy - sx * sy) / (n * sxx - sx * sx)
    a = (sy - b * sx) / n
    affine = math.sqrt(sum((y - a - b * x) ** 2 for x, y in points) / n)
    b0 = sxy / sxx
    proportional = math.sqrt(sum((y - b0 * x) ** 2 for x, y in points) / n)
    return (a, b, affine), (b0, proportional)


def fmt(x, digits=2):
    return "-" if x is None else f"{x:.{digits}f}"


def report(results, args):
    measured = results[0].get("measured", "?") if results else "?"
    ranks = results[0].get("ranks", args.ranks) if results else args.ranks
    lines = [
        f"Wavenumber selection on the paper's annuli (runs measured {measured}; report "
        f"{buckle_runs.stamp()}, command `{buckle_runs.command_line()}`; {ranks} ranks): "
        f"prm/paper/annulus-l0-L0.prm as shipped (kappa 0.6, "
        f"rho_g 3.6e-4, Global refinements 0, the quarter study's element sizes on every "
        f"sector), at the common tau_n = {COMMON} and at {args.factor:g} times each width's "
        "onset (benchmarks/results/onset_runs.json, coarse mesh). m_c: the critical "
        "wavenumber of the onset in the axisymmetric model; for each k from m_c - 4 to "
        "m_c + 4, the branch born at the sector pi/k's first bifurcation followed to the "
        "load. Gain: Pi_k - Pi_axisymmetric of the full disc (each on its sector's mesh); "
        "wavelength: 2 pi (r0 + l0/2) / k (D0); index: on the sector. Quarter study: the "
        "minimum-energy state of benchmarks/annulus_study.py's search (the states its seeds "
        "reached).",
        "",
        "| l0 | load | tau_n | m_c (onset tau_n) | onset wavelength | selected k | "
        "wavelength | gain | index | band | quarter study's minimum | wall [s] |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    details = ["", "Every k:", "", "| l0 | load | k | onset tau_n | first mode | gain | "
               "amplitude | index | status | branch |", "|---|---|---|---|---|---|---|---|---|---|"]
    series = {"common": [], "onset": []}
    for r in results:
        w, name = r["width"], r["load_name"]
        if "failed" in r:
            lines.append(f"| {w} | {name} | {r['tau_n']} | failed ({r['failed']}) after "
                         f"{r['elapsed']:.0f} s | | | | | | | | |")
            continue
        m = r.get("critical_wavenumber") or 0
        onset_wavelength = 2 * math.pi * path_radius(w) / m if m else None
        s = selected(r)
        ks = [x["k"] for x in r["rows"]]
        edge = s is not None and s["k"] in (min(ks), max(ks))
        if s is not None:
            series[name].append((L0[w], s["wavelength"], onset_wavelength,
                                 quarter_minimum(w, name)))
        lines.append(
            f"| {L0[w]:.4g} | {name} | {r['tau_n']:.4g} | {m:.0f} ({r.get('onset', 0):.5f}) | "
            f"{fmt(onset_wavelength)} | {s['k'] if s else 'axisymmetric'}"
            f"{' (band edge)' if edge else ''} | {fmt(s and s['wavelength'])} | "
            f"{fmt(s and s['gain'], 3)} | {s['index'] if s else '-'} | "
            f"{min(ks) if ks else '-'}-{max(ks) if ks else '-'} | "
            f"{fmt(quarter_minimum(w, name))} | {r['elapsed']:.0f} |")
        for x in r["rows"]:
            crossed = x["status"] == "crossed"
            details.append(
                f"| {L0[w]:.4g} | {name} | {x['k']}{' *' if x is s else ''} | "
                f"{x['onset']:.5f} | {x['bifurcation_wavenumber']:.0f} | "
                f"{fmt(x['gain'], 3) if crossed else '-'} | "
                f"{fmt(x['ripple_amplitude'], 3) if crossed else '-'} | "
                f"{x['index'] if crossed else '-'} | {x['status']} | {x['branch']} |")
    lines += ["", "Does the selected wavelength grow in proportion to the width? Least squares "
              "over the widths that select a rippled state (rms residual in D0):", ""]
    for name, points in series.items():
        affine, proportional = fit([(x, y) for x, y, _, _ in points])
        if affine is None:
            lines.append(f"- {name}: fewer than two rippled widths")
            continue
        lines.append(f"- {name} load: lambda = {affine[0]:.2f} + {affine[1]:.4f} l0 (rms "
                     f"{affine[2]:.2f}); lambda = {proportional[0]:.4f} l0 (rms "
                     f"{proportional[1]:.2f}); {len(points)} widths")
    buckle_runs.write_report(os.path.join(RESULTS, "wavenumber_selection.md"),
                             "\n".join(lines + details) + "\n")
    picture(series)


def picture(series):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    styles = {"common": ("C0", "o", 11, "common tau_n = 0.6176"),
              "onset": ("C1", ".", 9, "1.2 x onset")}
    for name, points in series.items():
        if not points:
            continue
        colour, marker, size, label = styles[name]
        x = [p[0] for p in points]
        ax.plot(x, [p[1] for p in points], marker + "-", color=colour, ms=size,
                mfc="none" if marker == "o" else colour, label=f"selected, {label}")
        q = [(p[0], p[3]) for p in points if p[3]]
        if q:
            ax.plot(*zip(*q), "s", ms=size - 3, mfc="none", color=colour,
                    label=f"quarter study's minimum, {label}")
    # The onset's critical wavelength does not depend on the load.
    onset = sorted({(p[0], p[2]) for points in series.values() for p in points})
    ax.plot(*zip(*onset), "x--", color="grey", label="onset's critical (axisymmetric model)")
    ax.set_xlabel("electrode width l0 (D0)")
    ax.set_ylabel("ripple wavelength 2 pi (r0 + l0/2) / k (D0)")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(RESULTS, "wavenumber_selection.png"), dpi=120)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--widths", nargs="+", default=list(L0))
    parser.add_argument("--ranks", type=int, default=2)
    parser.add_argument("--factor", type=float, default=1.2)
    parser.add_argument("--reuse", action="store_true")
    args = parser.parse_args()
    if args.reuse:
        with open(RUNS) as f:
            results = json.load(f)
    else:
        executable = buckle_runs.private_copy()
        results = []
        for width in args.widths:
            onset = onset_of(width)
            loads = [("common", COMMON)]
            if onset:
                loads.append(("onset", round(args.factor * onset, 4)))
            for name, load in loads:
                results.append(run(width, name, load, args.ranks, executable))
                with open(RUNS, "w") as f:
                    json.dump(results, f, indent=1)
    report(results, args)


if __name__ == "__main__":
    main()
