#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-2.1-or-later
"""The picture scripts on a real run: the cantilever of
prm/verification/column-buckling.prm followed through its bifurcation with
both switched halves. Checks that postprocess/vtu.py reads the solution's VTU
pieces (the largest |u_z| over the points equals solutions.csv's maximum
deflection to single precision), that bifurcation_diagram.py and gallery.py
write their PNG files, and that the diagram's branches are the three the run
followed; that voltage_series.py draws a small disc's voltage series; and that
gallery.py --full-disc unfolds a sector run (the small annulus on the sector
pi/4) into the whole disc: 8 copies, every point of the sector in each.

    python3 tests/postprocess_pictures.py BUCKLE_EXECUTABLE WORK_DIRECTORY
"""
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "postprocess"))
import vtu  # noqa: E402


# A small disc (that of the C++ tests' small_disc()) with a voltage series.
SMALL_DISC_VOLTAGES = """set Scene = disc
set Output directory = {output}
subsection Loads
  set Gravity           = 0.01
  set Normal traction   = 0.1
  set Fringing strength = 0.6
  set Fringe width      = 4
end
subsection Disc
  set Diameter                      = 60
  set Electrode diameter            = 24
  set Element size in active region = 4
  set Element size at clamp         = 8
end
subsection Discretisation
  set Global refinements = 0
end
subsection Output
  set Write VTU = false
end
subsection Voltage
  set Voltages = 0, 2, 3, 4
end
"""


def voltage_series(executable, work):
    """voltage_series.py on a small disc's series: one panel a voltage in its PNG."""
    output = os.path.join(work, "voltages")
    prm = os.path.join(work, "voltages.prm")
    with open(prm, "w") as f:
        f.write(SMALL_DISC_VOLTAGES.format(output=output))
    subprocess.run([executable, prm], check=True, cwd=work, stdout=subprocess.DEVNULL)
    rows = vtu.read_csv(os.path.join(output, "voltage_series.csv"))
    print("voltage series: " + ", ".join(f"V {r['voltage']:g} tau_n {r['tau_n']:.4g}"
                                        for r in rows))
    out = subprocess.run([sys.executable, os.path.join(ROOT, "postprocess", "voltage_series.py"),
                          output], check=True, capture_output=True, text=True).stdout
    print(out.strip().replace(output + "/", ""))
    path = os.path.join(output, "voltage_series.png")
    failures = []
    if len(rows) != 4:
        failures.append(f"voltage_series.csv has {len(rows)} rows, not 4")
    if not os.path.exists(path) or os.path.getsize(path) < 1000:
        failures.append("voltage_series.png missing or empty")
    return failures


SMALL_ANNULUS_SECTOR = """set Scene = annulus
set Output directory = {output}
subsection Loads
  set Gravity           = 0
  set Normal traction   = 0.4
  set Fringing strength = 0.6
  set Fringe width      = 4
end
subsection Annulus
  set Diameter                      = 120
  set Electrode outer radius        = 40
  set Electrode width               = 20
  set Element size in active region = 4
  set Element size inside           = 8
  set Element size at clamp         = 10
  set Domain                        = sector
  set Symmetry order                = 4
end
subsection Discretisation
  set Global refinements = 0
end
subsection Deflation
  set Start from unstable modes = 2
end
"""


def full_disc(executable, work):
    """gallery.py --full-disc --relative-to 0 on a sector run; the failures."""
    output = os.path.join(work, "sector")
    prm = os.path.join(work, "sector.prm")
    with open(prm, "w") as f:
        f.write(SMALL_ANNULUS_SECTOR.format(output=output))
    subprocess.run([executable, prm], check=True, cwd=work, stdout=subprocess.DEVNULL)
    sys.path.insert(0, os.path.join(ROOT, "postprocess"))
    import gallery
    points, data = vtu.read_pvtu(vtu.solution_files(output)[0])
    x, y, uz = gallery.mid_surface(points, data["displacement"])
    X, Y, UZ = gallery.unfold(x, y, uz, gallery.mirror_order(output))
    on_faces = sum(1 for a, b in zip(x, y) if abs(b) < 1e-6 or abs(a - b) < 1e-6)
    inside = len(x) - on_faces
    # 8 copies; a point on a mirror face is shared by two of them, the centre by all.
    print(f"sector: {len(x)} mid-surface points ({on_faces} on its faces), disc: {len(X)}")
    failures = []
    if not 8 * inside <= len(X) <= 8 * inside + 4 * on_faces:
        failures.append(f"the unfolded disc has {len(X)} points, not about 8 x {inside}")
    out = subprocess.run([sys.executable, os.path.join(ROOT, "postprocess", "gallery.py"),
                          output, "--full-disc", "--relative-to", "0"],
                         check=True, capture_output=True, text=True).stdout
    print(out.strip().replace(output + "/", ""))
    path = os.path.join(output, "gallery.png")
    if not os.path.exists(path) or os.path.getsize(path) < 1000:
        failures.append("the full-disc gallery.png missing or empty")
    return failures


def main():
    executable, work = sys.argv[1], sys.argv[2]
    os.makedirs(work, exist_ok=True)
    output = os.path.join(work, "out")
    prm = os.path.join(work, "column.prm")
    with open(prm, "w") as f:
        f.write(f"include {ROOT}/prm/verification/column-buckling.prm\n"
                f"set Output directory = {output}\n"
                "subsection Branches\n  set Stop at first bifurcation = false\n"
                "  set Switch branches = true\n  set Maximum branches = 3\n"
                "  set Maximum = 2.2\nend\n")
    subprocess.run([executable, prm], check=True, cwd=work, stdout=subprocess.DEVNULL)

    failures = []
    rows = vtu.read_csv(os.path.join(output, "solutions.csv"))
    files = vtu.solution_files(output)
    points, data = vtu.read_pvtu(files[0])
    largest = abs(data["displacement"][:, 2]).max()
    expected = abs(rows[0]["max_deflection"])
    print(f"VTU points {len(points)}, largest |u_z| {largest:.6g}, solutions.csv {expected:.6g}")
    if not abs(largest - expected) <= 1e-5 * max(expected, 1e-12) + 1e-7:
        failures.append("the VTU's u_z differs from solutions.csv")

    python = sys.executable
    for script, name in (("bifurcation_diagram.py", "bifurcation_diagram.png"),
                         ("gallery.py", "gallery.png")):
        out = subprocess.run([python, os.path.join(ROOT, "postprocess", script), output],
                             check=True, capture_output=True, text=True).stdout
        print(out.strip().replace(output + "/", ""))
        path = os.path.join(output, name)
        if not os.path.exists(path) or os.path.getsize(path) < 1000:
            failures.append(f"{name} missing or empty")
        if script == "bifurcation_diagram.py" and "3 branch(es)" not in out:
            failures.append("the diagram does not show the three branches")
    failures += voltage_series(executable, work)
    failures += full_disc(executable, work)
    for f in failures:
        print("FAILED:", f)
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
