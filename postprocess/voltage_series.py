#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-2.1-or-later
"""Plot a voltage series in the style of the paper's voltage figure: one panel
per voltage, the deflection of the mid-surface along the midline mirrored
across the axis, titled with the voltage and its tau_n, with measured points
overlaid where given.

    python3 postprocess/voltage_series.py output/disc-voltages \
        [--data 0=measured-0kV.csv 3=measured-3kV.csv] [--output voltage_series.png]

Reads voltage_series.csv (one row a voltage) and profile-voltage-NNNN.csv
(the row's profile) from the run's output directory. A measured file has two
columns (position along the diameter, deflection) in D0 with an optional
header line; --data names it after its voltage (as in the series' list).
"""
import argparse
import csv
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from plot_profile import read_data, read_profile  # noqa: E402


def read_series(directory):
    """The rows of voltage_series.csv, each with its profile file's path."""
    with open(os.path.join(directory, "voltage_series.csv")) as f:
        rows = list(csv.DictReader(f))
    for k, row in enumerate(rows):
        row["profile"] = os.path.join(directory, f"profile-voltage-{k:04d}.csv")
    return rows


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("directory", help="the run's output directory")
    parser.add_argument("--data", nargs="*", default=[],
                        help="measured profiles as VOLTAGE=FILE")
    parser.add_argument("--output", help="the PNG (default: DIRECTORY/voltage_series.png)")
    args = parser.parse_args()

    rows = read_series(args.directory)
    measured = {}
    for item in args.data:
        voltage, _, path = item.partition("=")
        measured[float(voltage)] = path
    columns = min(3, len(rows))
    lines = math.ceil(len(rows) / columns)
    fig, axes = plt.subplots(lines, columns, figsize=(4.2 * columns, 2.6 * lines),
                             squeeze=False, sharex=True, sharey=True)
    for ax, row in zip(axes.flat, rows):
        x, z = read_profile(row["profile"])
        ax.plot([-v for v in reversed(x)] + x, list(reversed(z)) + z, "b-", label="buckle")
        voltage = float(row["voltage"])
        if voltage in measured:
            xd, zd = read_data(measured[voltage])
            ax.plot(xd, zd, "r+", label="measured")
            ax.legend(fontsize="small")
        ax.set_title(f"V = {voltage:g}: tau_n = {float(row['tau_n']):.4g}, "
                     f"D = {float(row['thickness']):.4f}", fontsize="small")
        ax.axhline(0, color="0.8", lw=0.5)
    for ax in axes.flat[len(rows):]:
        ax.set_visible(False)
    for ax in axes[-1]:
        ax.set_xlabel("x / D0")
    for ax in axes[:, 0]:
        ax.set_ylabel("u_z / D0")
    fig.tight_layout()
    output = args.output or os.path.join(args.directory, "voltage_series.png")
    fig.savefig(output, dpi=150)
    print("wrote", output)


if __name__ == "__main__":
    main()
