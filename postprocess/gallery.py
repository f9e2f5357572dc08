#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-2.1-or-later
"""A gallery of the solutions of a run, as one PNG.

Reads OUTPUT_DIRECTORY/solutions.csv and the solutions' PVTU files and draws,
for each solution (lowest energy first), the mid-surface deflection u_z over
the reference domain in colour (one colour scale per panel), titled with its
id, energy Pi, ripple count (annulus, strip) and index (unstable directions;
"stable" for 0). The minimum-energy solution is marked. With --full-disc a run on a
quarter, a half or a sector pi/k of a disc or annulus (summary.json's domain) is drawn on
the whole disc: the domain and its mirror images, as the mirror conditions extend it.

    python3 postprocess/gallery.py OUTPUT_DIRECTORY [--output FILE.png] [--columns 4]
        [--max 16] [--name solution] [--full-disc] [--relative-to ID]

--relative-to ID draws u_z minus solution ID's u_z (the same mesh), e.g. a rippled state
minus the axisymmetric one (id 0): the ripples without the sag.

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


def mirror_order(directory):
    """k of the run's domain (the sector pi/k; quarter 2, half 1), from summary.json."""
    import json
    with open(os.path.join(directory, "summary.json")) as f:
        domain = json.load(f).get("domain", "")
    if domain.startswith("sector pi/"):
        return int(domain.split("/")[1])
    orders = {"quarter": 2, "half": 1}
    if domain not in orders:
        sys.exit(f"{directory}: --full-disc needs a quarter, half or sector run, not '{domain}'")
    return orders[domain]


def unfold(x, y, uz, k):
    """The field on the sector 0 <= theta <= pi/k extended to the whole disc by reflection
    across its faces: 2k copies, every other one mirrored."""
    r, theta = numpy.hypot(x, y), numpy.arctan2(y, x)
    angle = numpy.pi / k
    xs, ys = [], []
    for j in range(2 * k):
        t = j * angle + (theta if j % 2 == 0 else angle - theta)
        xs.append(r * numpy.cos(t))
        ys.append(r * numpy.sin(t))
    x, y = numpy.concatenate(xs), numpy.concatenate(ys)
    uz = numpy.tile(uz, 2 * k)
    # Points on a mirror face come twice: keep one.
    _, keep = numpy.unique(numpy.round(numpy.c_[x, y], 6), axis=0, return_index=True)
    return x[keep], y[keep], uz[keep]


def title(row, copies=1):
    """The panel's title; @p copies: domains in the drawn disc (ripples are counted on all)."""
    details = []
    if isinstance(row.get("ripples"), float):
        details.append(f"{row['ripples'] * copies:g} ripples")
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
    parser.add_argument("--full-disc", action="store_true",
                        help="draw a quarter, half or sector run on the whole disc")
    parser.add_argument("--relative-to", type=int, help="subtract this solution's u_z")
    args = parser.parse_args()
    k = mirror_order(args.directory) if args.full_disc else None

    rows = vtu.read_csv(os.path.join(args.directory, "solutions.csv"))
    files = vtu.solution_files(args.directory, args.name)
    rows = sorted((r for r in rows if int(r["id"]) in files),
                  key=lambda r: r["energy"] if isinstance(r["energy"], float) else math.inf)
    if args.relative_to is not None:
        if args.relative_to not in files:
            sys.exit(f"{args.directory}: no VTU files of solution {args.relative_to}")
        rows = [r for r in rows if int(r["id"]) != args.relative_to]
        base_points, base_data = vtu.read_pvtu(files[args.relative_to])
        base = mid_surface(base_points, base_data["displacement"])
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
        if args.relative_to is not None:
            if len(x) != len(base[0]) or not (numpy.allclose(x, base[0]) and
                                              numpy.allclose(y, base[1])):
                sys.exit(f"--relative-to {args.relative_to}: solution {int(row['id'])} is on "
                         "another mesh")
            uz = uz - base[2]
        if k:
            x, y, uz = unfold(x, y, uz, k)
        triangulation = mtri.Triangulation(x, y)
        shade = ax.tricontourf(triangulation, uz, levels=32, cmap="viridis")
        label = "u_z / D0" if args.relative_to is None else f"u_z - u_z(#{args.relative_to}) / D0"
        figure.colorbar(shade, ax=ax, shrink=0.8, label=label)
        ax.set_aspect("equal")
        ax.set_title(title(row, 2 * k if k else 1), fontsize=9)
    output = vtu.save(figure, args.directory, args.output, "gallery.png")
    print(f"{output}: {len(rows)} solution(s)")


if __name__ == "__main__":
    main()
