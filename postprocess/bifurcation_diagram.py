#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-2.1-or-later
"""The bifurcation diagram of a run that followed branches, as PNG.

Reads OUTPUT_DIRECTORY/branches.csv (one row a continuation point) and the
located special points of OUTPUT_DIRECTORY/summary.json, and draws each
branch against the followed parameter: stable stretches (index 0) solid,
unstable ones dashed, folds as triangles and bifurcations as circles (at their
located parameter); index changes the run did not locate (no branch switched
onto there) as grey ticks. The quantity drawn (--y):
  relative-energy  Pi minus Pi of branch 0 (the first branch, e.g. the
                   axisymmetric one) at the same parameter (the default when
                   there are several branches);
  energy           Pi;
  amplitude        the ripple amplitude (annulus, strip);
  deflection       the central deflection.

    python3 postprocess/bifurcation_diagram.py OUTPUT_DIRECTORY [--y relative-energy]
        [--output FILE.png]

Needs numpy and matplotlib (Debian: python3-matplotlib).
"""
import argparse
import json
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import vtu  # noqa: E402

COLUMN = {"energy": "energy", "relative-energy": "energy", "amplitude": "ripple_amplitude",
          "deflection": "central_deflection"}
LABEL = {"energy": "Pi", "relative-energy": "Pi - Pi(branch 0)",
         "amplitude": "ripple amplitude / D0", "deflection": "central deflection / D0"}


def reference(branch0, column):
    """Pi of branch 0 as a function of the parameter (interpolated; branch 0 is taken on its
    points ordered by parameter)."""
    order = numpy.argsort(branch0[:, 0])
    x, y = branch0[order, 0], branch0[order, 1]
    if len(x) < 3:
        return lambda p: numpy.interp(p, x, y)

    def quadratic(p):
        # Through the three points of branch 0 nearest each p: Pi is strongly curved in the
        # parameter, and a straight line between points would put the branches that leave it
        # above or below it by more than their real difference.
        p = numpy.atleast_1d(numpy.asarray(p, dtype=float))
        out = numpy.empty_like(p)
        for k, q in enumerate(p):
            i = int(numpy.clip(numpy.searchsorted(x, q) - 1, 0, len(x) - 3))
            if i + 3 < len(x) and abs(x[i + 3] - q) < abs(x[i] - q):
                i += 1
            xs, ys = x[i:i + 3], y[i:i + 3]
            out[k] = sum(ys[j] * numpy.prod([(q - xs[m]) / (xs[j] - xs[m])
                                             for m in range(3) if m != j])
                         for j in range(3))
        return out
    return quadratic


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("directory", help="the run's output directory")
    parser.add_argument("--y", choices=list(COLUMN), default=None)
    parser.add_argument("--output", help="PNG file (default: DIRECTORY/bifurcation_diagram.png)")
    args = parser.parse_args()

    rows = vtu.read_csv(os.path.join(args.directory, "branches.csv"))
    if not rows:
        sys.exit(f"{args.directory}/branches.csv: no points")
    parameter = list(rows[0])[2]
    branches = sorted({int(r["branch"]) for r in rows})
    quantity = args.y or ("relative-energy" if len(branches) > 1 else "energy")
    column = COLUMN[quantity]

    def value(r):
        v = r[column]
        return v if isinstance(v, float) else numpy.nan

    data = {b: numpy.array([(r[parameter], value(r), r["index"]) for r in rows
                            if int(r["branch"]) == b]) for b in branches}
    shift = (reference(data[branches[0]][:, :2], column) if quantity == "relative-energy"
             else (lambda p: 0 * p))

    figure, ax = plt.subplots(figsize=(7, 4.8))
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for n, b in enumerate(branches):
        d = data[b]
        y = d[:, 1] - shift(d[:, 0])
        colour = colours[n % len(colours)]
        # Each stretch between points drawn solid when both ends are stable.
        for i in range(len(d) - 1):
            stable = d[i, 2] == 0 and d[i + 1, 2] == 0
            ax.plot(d[i:i + 2, 0], y[i:i + 2], color=colour, linestyle="-" if stable else "--",
                    label=f"branch {b}" if i == 0 else None)
        if len(d) == 1:
            ax.plot(d[:, 0], y, "o", color=colour, label=f"branch {b}")

    summary_path = os.path.join(args.directory, "summary.json")
    special = []
    if os.path.exists(summary_path):
        with open(summary_path) as f:
            special = (json.load(f).get("branches") or {}).get("special_points") or []
    labelled = 0
    for p in special:
        d = data.get(p["branch"])
        if d is None or len(d) == 0:
            continue
        x = p["parameter"]
        # On the branch: the value at the nearest stretch that contains the parameter.
        y = reference(d[:, :2], 1)(numpy.array([x]))[0] - shift(numpy.array([x]))[0]
        if not p.get("located", True):
            # An index change not located (no branch switched onto there): a tick at the
            # middle of the step it is in.
            ax.plot([x], [y], "|", color="grey", markersize=8)
            continue
        marker = "^" if p["type"] == "fold" else "o"
        ax.plot([x], [y], marker, color="black", markerfacecolor="none", markersize=8)
        label = f"{p['type']} {x:.4g}"
        if p.get("wavenumber"):
            label += f", n = {p['wavenumber']:g}"
        # Labels of nearby points stacked downwards, not overlaid.
        ax.annotate(label, (x, y), textcoords="offset points", xytext=(6, 6 - 12 * labelled),
                    fontsize=8)
        labelled += 1

    ax.set_xlabel(parameter)
    ax.set_ylabel(LABEL[quantity])
    ax.set_title(f"{os.path.basename(os.path.normpath(args.directory))}: solid stable, "
                 "dashed unstable", fontsize=10)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    output = vtu.save(figure, args.directory, args.output, "bifurcation_diagram.png", dpi=120)
    print(f"{output}: {len(branches)} branch(es), {len(special)} special point(s)")


if __name__ == "__main__":
    main()
