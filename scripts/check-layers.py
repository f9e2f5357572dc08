#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-2.1-or-later
"""Check the include graph's layers (doc/architecture.md): a file in folder X of
source/ or include/buckle/ may include buckle headers only from X and the
folders before it in LAYERS; scenes/ and mesh_generators/ sit just above core.
Prints each include that points upwards; exit status 1 if there is one.

    scripts/check-layers.py
"""
import glob
import os
import re
import sys

LAYERS = ["core", "records", "mesh_generators", "scenes", "fe", "solvers", "level", "stability", "output",
          "search", "branches", "studies", "run", "axisymmetric", "three_d", "app", "main"]
RANK = {name: i for i, name in enumerate(LAYERS)}


def folder_of(path):
    """The layer of a file: its folder below source/ or include/buckle/, or its top folder."""
    parts = path.split(os.sep)
    if parts[0] == "source":
        return "main" if len(parts) == 2 else parts[1]
    if parts[0] == "include":
        return parts[2]
    return parts[0]


def main():
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    os.chdir(root)
    files = sorted(glob.glob("source/**/*.cc", recursive=True) + glob.glob("include/buckle/*/*.h") +
                   glob.glob("scenes/*.cc") + glob.glob("mesh_generators/*.cc"))
    upward = []
    for path in files:
        layer = folder_of(path)
        for n, line in enumerate(open(path), 1):
            m = re.match(r'#include <buckle/(\w+)/', line)
            if m and RANK[m.group(1)] > RANK[layer]:
                upward.append(f"{path}:{n}: {layer} includes {m.group(1)}: {line.strip()}")
    print(f"layers: {len(files)} files, {len(upward)} includes pointing upwards")
    for u in upward:
        print("  " + u)
    return 1 if upward else 0


if __name__ == "__main__":
    sys.exit(main())
