#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-2.1-or-later
"""Plot midline profiles written by buckle (profile-NNNN.csv), mirrored
across the symmetry axis as in the paper's figures, optionally against
measured points.

    python3 postprocess/plot_profile.py output/disc/profile-0000.csv \
        [--data measured.csv] [--mirror] [--output profile.png]

A measured file has two columns (x, deflection) in the same units (D0) with
an optional header line.
"""
import argparse
import csv

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_profile(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    x = [float(r["x"]) for r in rows]
    z = [float(r["z"]) - 0.5 for r in rows]  # mid-surface deflection u_z
    return x, z


def read_data(path):
    xs, zs = [], []
    with open(path) as f:
        for row in csv.reader(f):
            try:
                xs.append(float(row[0]))
                zs.append(float(row[1]))
            except (ValueError, IndexError):
                continue
    return xs, zs


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("profiles", nargs="+")
    parser.add_argument("--data", help="measured profile (x, deflection)")
    parser.add_argument("--mirror", action="store_true",
                        help="mirror the profile across x = 0 (quarter/half discs)")
    parser.add_argument("--output", default="profile.png")
    args = parser.parse_args()

    fig, ax = plt.subplots(figsize=(7, 3.5))
    for path in args.profiles:
        x, z = read_profile(path)
        if args.mirror:
            x = [-v for v in reversed(x)] + x
            z = list(reversed(z)) + z
        ax.plot(x, z, label=path)
    if args.data:
        xd, zd = read_data(args.data)
        ax.plot(xd, zd, "r+", label="measured")
    ax.set_xlabel("x / D0 (deformed mid-surface)")
    ax.set_ylabel("deflection u_z / D0")
    ax.legend(fontsize="small")
    fig.tight_layout()
    fig.savefig(args.output, dpi=150)
    print("wrote", args.output)


if __name__ == "__main__":
    main()
