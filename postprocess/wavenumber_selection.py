#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-2.1-or-later
"""The energy of every wavenumber of a wavenumber selection, as PNG.

Reads OUTPUT_DIRECTORY/wavenumbers.csv (one row a k: 'Wavenumber selection/Enabled') and
draws the energy gain Pi_k - Pi_axisymmetric of the full disc against the ripple wavelength
(filled: stable on its sector, open: unstable there), the selected k marked, and beneath it
each k's onset load (the sector's first bifurcation of the axisymmetric branch). Rows whose
branch did not reach the load are listed in the title's note.

    python3 postprocess/wavenumber_selection.py OUTPUT_DIRECTORY [--output FILE.png]

Needs matplotlib (Debian: python3-matplotlib).
"""
import argparse
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import vtu  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("directory")
    parser.add_argument("--output", help="default: OUTPUT_DIRECTORY/wavenumbers.png")
    args = parser.parse_args()
    rows = vtu.read_csv(os.path.join(args.directory, "wavenumbers.csv"))
    if not rows:
        raise SystemExit("wavenumbers.csv has no rows (no onset below the load?)")
    crossed = [r for r in rows if r["status"] == "crossed"]
    fig, (top, bottom) = plt.subplots(2, 1, sharex=True, figsize=(6.4, 5.6),
                                      gridspec_kw={"height_ratios": [2, 1]})
    line = sorted(crossed, key=lambda r: r["wavelength"])
    top.plot([r["wavelength"] for r in line], [r["gain"] for r in line], "-", color="C0", lw=0.8)
    for r in crossed:
        stable = r["index"] == 0
        top.plot(r["wavelength"], r["gain"], "o", color="C0",
                 mfc="C0" if stable else "none")
        top.annotate(f"{int(r['k'])}", (r["wavelength"], r["gain"]), textcoords="offset points",
                     xytext=(0, 6), ha="center", fontsize=7)
    best = [r for r in crossed if r["selected"] == 1]
    for r in best:
        top.plot(r["wavelength"], r["gain"], "*", ms=16, color="C3",
                 label=f"selected: k = {int(r['k'])}, wavelength {r['wavelength']:.1f}")
    top.set_ylabel("Pi_k - Pi_axisymmetric (full disc)")
    missing = [str(int(r["k"])) for r in rows if r["status"] != "crossed"]
    note = f" (no state at the load: k = {', '.join(missing)})" if missing else ""
    top.set_title("energy of each wavenumber at the load" + note, fontsize=9)
    if best:
        top.legend(fontsize=8)
    top.grid(alpha=0.3)
    with_onset = [r for r in rows if r["onset_tau_n"]]
    bottom.plot([r["wavelength"] for r in with_onset], [r["onset_tau_n"] for r in with_onset],
                "s-", color="C2", ms=4)
    bottom.set_xlabel("ripple wavelength (D0)")
    bottom.set_ylabel("onset tau_n")
    bottom.grid(alpha=0.3)
    fig.tight_layout()
    output = args.output or os.path.join(args.directory, "wavenumbers.png")
    fig.savefig(output, dpi=120)
    print(f"wrote {output}")


if __name__ == "__main__":
    main()
