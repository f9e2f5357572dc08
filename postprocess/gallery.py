#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-2.1-or-later
"""A gallery of the solutions of a run, as one PNG.

Reads OUTPUT_DIRECTORY/solutions.csv and the solutions' PVTU files and draws,
for each solution (lowest energy first), the mid-surface deflection u_z over
the reference domain in colour (one colour scale per panel), titled with its
id, energy Pi, ripple count (annulus, strip) and index (unstable directions;
"stable" for 0). The minimum-energy solution is marked.

    python3 postprocess/gallery.py OUTPUT_DIRECTORY [--output FILE.png] [--columns 4]
        [--max 16] [--name solution]

Needs numpy and matplotlib (Debian: python3-matplotlib).
"""
import argparse
import math
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.tri as mtri  # noqa: E402
import numpy  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import vtu  # noqa: E402


def mid_surface(points, displacement):
    """(x, y, u_z) at the points of the layer nearest the mid-surface (the reference thickness
    is the z-range of the points), one value per in-plane position."""
    z = points[:, 2]
    middle = 0.5 * (z.min() + z.max())
    layers = numpy.unique(numpy.round(z, 9))
    layer = layers[numpy.argmin(numpy.abs(layers - middle))]
    on = numpy.abs(z - layer) <= 1e-6 * max(1.0, abs(layer))
    xy = numpy.round(points[on, :2], 9)
    _, first = numpy.unique(xy, axis=0, return_index=True)  # shared vertices once
    keep = numpy.flatnonzero(on)[first]
    return points[keep, 0], points[keep, 1], displacement[keep, 2]


def title(row):
    details = []
    if isinstance(row.get("ripples"), float):
        details.append(f"{row['ripples']:g} ripples")
    index = row.get("index")
    if isinstance(index, float) and index >= 0:
        details.append("stable" if index == 0 else f"index {index:g}")
    if row.get("minimum_energy") == 1.0:
        details.append("minimum")
    return f"#{int(row['id'])}  Pi = {row['energy']:.4f}\n" + ", ".join(details)


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("directory", help="the run's output directory")
    parser.add_argument("--output", help="PNG file (default: DIRECTORY/gallery.png)")
    parser.add_argument("--columns", type=int, default=4)
    parser.add_argument("--max", type=int, default=16, help="most solutions drawn")
    parser.add_argument("--name", default="solution", help="the VTU files' stem")
    args = parser.parse_args()

    rows = vtu.read_csv(os.path.join(args.directory, "solutions.csv"))
    files = vtu.solution_files(args.directory, args.name)
    rows = sorted((r for r in rows if int(r["id"]) in files),
                  key=lambda r: r["energy"] if isinstance(r["energy"], float) else math.inf)
    rows = rows[:args.max]
    if not rows:
        sys.exit(f"{args.directory}: no solutions with VTU files")
    columns = min(args.columns, len(rows))
    lines = math.ceil(len(rows) / columns)
    figure, axes = plt.subplots(lines, columns, figsize=(3.4 * columns, 3.4 * lines),
                                squeeze=False)
    for ax in axes.flat:
        ax.set_axis_off()
    for ax, row in zip(axes.flat, rows):
        points, data = vtu.read_pvtu(files[int(row["id"])])
        x, y, uz = mid_surface(points, data["displacement"])
        triangulation = mtri.Triangulation(x, y)
        shade = ax.tricontourf(triangulation, uz, levels=32, cmap="viridis")
        figure.colorbar(shade, ax=ax, shrink=0.8, label="u_z / D0")
        ax.set_aspect("equal")
        ax.set_title(title(row), fontsize=9)
    output = vtu.save(figure, args.directory, args.output, "gallery.png")
    print(f"{output}: {len(rows)} solution(s)")


if __name__ == "__main__":
    main()
