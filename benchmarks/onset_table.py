#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-2.1-or-later
"""The onset of ripples on the paper's annuli (SPEC 4b): the onset table.

For each electrode width l0 (the prm files prm/paper/annulus-l0-L0.prm), each
gravity (3.6e-4 and 0) and two meshes, follows the axisymmetric state in tau_n
(kappa 0.6, so tau_t follows) from --start up by pseudo-arclength continuation
until the index first changes, and reads from the run summary
(output/benchmark-onset-.../summary.json) the located tau_n_c (and the bracket
the index changes in), the critical mode's full-circle wavenumber and
wavelength (circumference at r0 + l0/2 over the wavenumber). The meshes: the
prm file's element sizes ("coarse") and all in-plane sizes times 2/3 with three
elements across the fringe band ("fine"), both with no global refinement. The
fine mesh's branch starts at 0.95 times the coarse mesh's onset (its bracket's
lower end), the coarse one at --start, or at half of it (repeatedly) where the
state there is already unstable.
Writes a Markdown table to benchmarks/results/onset_table.md (and stdout),
with the relative difference in tau_n_c between the meshes; each run's log is
kept as benchmarks/results/onset-L0-gG-MESH.log, its result in
benchmarks/results/onset_runs.json (--reuse takes those instead of running
again).

    python3 benchmarks/onset_table.py [--widths 20 40 53 80 120] [--gravities 3.6e-4 0]
        [--meshes coarse fine] [--ranks 2] [--start 0.4] [--maximum 1.5] [--maximum-step 10]
        [--reuse]
"""
import argparse
import fcntl
import json
import os
import re

import buckle_runs

ROOT = buckle_runs.ROOT
START = 0.4  # the default tau_n the branches start from
START_GRAVITY0 = 1e-4  # the same for rho_g = 0 (the flat sheet bulges near 1e-3)
RUNS = os.path.join(buckle_runs.RESULTS, "onset_runs.json")
SIZES = ("Element size in active region", "Element size inside", "Element size at clamp")


def mesh_settings(prm_text, mesh):
    """The Annulus entries of @p mesh for the prm file @p prm_text."""
    if mesh == "coarse":
        return []
    settings = []
    for entry in SIZES:
        value = float(re.search(rf"set {entry}\s*=\s*([0-9.eE+-]+)", prm_text).group(1))
        settings.append(f"Annulus/{entry}={value * 2 / 3:.10g}")
    return settings + ["Annulus/Elements across fringe band=3"]


def run(width, gravity, mesh, start, maximum, maximum_step, ranks, executable, probe=False):
    """The onset from tau_n = @p start; with @p probe only the state there and its index."""
    case = f"annulus-l0-{width}"
    prm = os.path.join(ROOT, "prm", "paper", case + ".prm")
    with open(prm) as f:
        prm_text = f.read()
    name = f"onset-{width}-g{gravity:g}-{mesh}" + ("-probe" if probe else "")
    output = f"output/benchmark-{name}"
    settings = [f"Loads/Gravity={gravity}", f"Loads/Normal traction={start}",
                "Discretisation/Global refinements=0", "Deflation/Enabled=false",
                "Stability/Eigenvalues=1", "Branches/Enabled=true", "Branches/Parameter=tau_n",
                "Branches/Step=2", f"Branches/Maximum step={maximum_step}",
                f"Branches/Maximum={maximum}",
                "Branches/Maximum points=80", "Branches/Stop at first bifurcation=true",
                "Branches/Switch branches=false"] + mesh_settings(prm_text, mesh)
    if gravity == 0:
        # The flat sheet bulges first (axisymmetrically): onto the bulged branch (one half,
        # the other is its mirror image), and the ripples' onset is its first bifurcation.
        settings += ["Branches/Switch branches=true", "Branches/Switched halves=one",
                     "Branches/Maximum branches=2", "Branches/Switch amplitude=1"]
    if probe:
        settings += ["Branches/Enabled=false", "Stability/Enabled=true"]
    text = (f"include {prm}\nset Output directory = {output}\n" + buckle_runs.NO_SELECTION
            + buckle_runs.overrides(settings))
    log_path = os.path.join(buckle_runs.RESULTS, name + ".log")
    status, _, elapsed = buckle_runs.run(text, ranks, executable, log_path,
                                         output_directory=output)
    r = result_of(output, status, elapsed, maximum, bulged=gravity == 0 and not probe)
    r["ranks"] = ranks
    return r


def result_of(output, status, elapsed, maximum, bulged=False):
    """The onset a run found, from its summary.json in @p output; with @p bulged that on the
    branch switched onto at the first bifurcation (the flat sheet's bulge, kept as 'flat')."""
    s = buckle_runs.read_summary(output)
    result = {"elapsed": elapsed, "maximum": maximum, "measured": buckle_runs.stamp()}
    if status != 0 or not buckle_runs.completed(s):
        result["failed"] = status if status != 0 else (s or {}).get("exit_reason", "no summary")
        return result
    result["dofs"] = s.get("dofs")
    result["start_index"] = buckle_runs.first_solution(s).get("index")
    points = [p for p in (s.get("branches") or {}).get("special_points", [])
              if p["type"] == "bifurcation"]
    if bulged and points and points[0].get("wavenumber", 0) == 0:
        # The flat sheet's axisymmetric bulge; the ripples' onset is on the bulged branch.
        result["flat"] = points[0]
        points = [p for p in points if p["branch"] == 1]
        if not points:
            result["bulge_without_onset"] = True
    if points:
        result.update(points[0])
    return result


def row(width, gravity, mesh, r, reference):
    head = f"| {width} | {gravity:g} | {mesh} |"
    if "failed" in r:
        return head + f" failed ({r['failed']}) after {r['elapsed']:.0f} s | | | | | |"
    if "parameter" not in r:
        why = (f"unstable at the start (index {r['start_index']})" if r.get("start_index")
               else f"bulges at {r['flat']['parameter']:.4g}; the bulge stable up to tau_n "
                    f"{r['maximum']:g}" if r.get("bulge_without_onset")
               else f"stable up to tau_n {r['maximum']:g}")
        return head + f" {r['dofs']} | {why} | | | | {r['elapsed']:.0f} ({r.get('ranks', 2)}) |"
    change = ""
    if reference is not r and reference and "parameter" in reference:
        change = f" ({100 * (r['parameter'] / reference['parameter'] - 1):+.2f} %)"
    if r["start"] != r["requested_start"]:
        change += f" (from {r['start']:g})"
    if "flat" in r:
        change += f" (on the bulge the flat sheet takes at {r['flat']['parameter']:.4g})"
    # The wavenumber 0: an axisymmetric mode (the flat sheet's bulge without gravity).
    wave = (f"{r['wavenumber']:g} | {r['wavelength']:.1f}" if r["wavenumber"] > 0
            else "0 (axisymmetric) | -")
    return (head + f" {r['dofs']} | {r['parameter']:.4g}{change} | "
            f"[{r['parameter_low']:.4g}, {r['parameter_high']:.4g}] | {wave} | "
            f"{r['elapsed']:.0f} ({r.get('ranks', 2)}) |")


def keep(key, r):
    """Add run @p r under @p key to RUNS, merged with what is there now (several instances of
    this script, each on its own rows, may run at once)."""
    with open(RUNS + ".lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        kept = {}
        if os.path.exists(RUNS):
            with open(RUNS) as f:
                kept = json.load(f)
        kept[json.dumps(list(key))] = r
        with open(RUNS + ".part", "w") as f:
            json.dump(kept, f, indent=1)
        os.replace(RUNS + ".part", RUNS)


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--widths", nargs="+", default=["20", "40", "53", "80", "120"])
    parser.add_argument("--gravities", nargs="+", type=float, default=[3.6e-4, 0.0])
    parser.add_argument("--meshes", nargs="+", default=["coarse", "fine"])
    parser.add_argument("--ranks", type=int, default=2)
    parser.add_argument("--start", type=float, default=START,
                        help="tau_n of the axisymmetric state the branch starts from")
    parser.add_argument("--start-gravity0", type=float, default=START_GRAVITY0,
                        help="the same without gravity (the flat state buckles at lower loads)")
    parser.add_argument("--maximum", type=float, default=1.5,
                        help="the largest tau_n followed to (a width stable up to it is "
                             "reported so)")
    parser.add_argument("--maximum-step", type=float, default=10,
                        help="the largest arclength step (Branches/Maximum step; 10 is a "
                             "change of up to 0.1 in tau_n)")
    parser.add_argument("--reuse", action="store_true",
                        help="take the runs kept in benchmarks/results/onset_runs.json")
    parser.add_argument("--executable", default=buckle_runs.EXECUTABLE)
    parser.add_argument("--output", default=os.path.join(buckle_runs.RESULTS, "onset_table.md"))
    args = parser.parse_args()

    # A private copy, so that rebuilding during a long benchmark changes nothing.
    executable = buckle_runs.private_copy(args.executable)
    lines = [
        f"Onset of the annuli ({buckle_runs.stamp()}), kappa 0.6, "
        f"the axisymmetric branch followed in tau_n from {args.start:g} (with rho_g 0 from "
        f"{args.start_gravity0:g}); command "
        f"`{buckle_runs.command_line()}`. tau_n_c: the crossing of the eigenvalue that changes "
        "sign, interpolated in the bracket where the index changes; the percentage is against "
        "the coarse mesh; 'from' names a lower start where the state at --start was already "
        "unstable. Without gravity the flat sheet first bulges axisymmetrically (its onset "
        "is named), and the ripples' onset is the first bifurcation on the bulged branch. "
        "The fine mesh starts at 0.95 times the coarse onset. Each run's date, commit "
        "and machine: benchmarks/results/onset_runs.json; the wall time is followed by the MPI "
        "ranks of the run.",
        "",
        "| l0 | rho_g | mesh | DoFs | tau_n_c | bracket | wavenumber | wavelength | wall [s] (ranks) |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    # Each run's result is kept in RUNS (JSON) as it ends; --reuse takes the kept ones instead
    # of running them again (a table built over several sittings).
    kept = {}
    if args.reuse and os.path.exists(RUNS):
        with open(RUNS) as f:
            kept = {tuple(json.loads(k)): v for k, v in json.load(f).items()}
    results = {}
    # Gravity by gravity, the coarse meshes first (the cheaper half of each comes in first).
    for gravity in args.gravities:
        for mesh in args.meshes:
            for width in args.widths:
                key = (width, gravity, mesh)
                if key in kept and "failed" not in kept[key]:
                    results[key] = kept[key]
                    continue
                print(f"running l0 {width}, rho_g {gravity:g}, {mesh} mesh ...", flush=True)
                requested = args.start if gravity != 0 else args.start_gravity0
                start = requested
                coarse = results.get((width, gravity, "coarse"), {})
                if mesh != "coarse" and "parameter_low" in coarse:
                    # Near the coarse mesh's onset: the path there is the same (without
                    # gravity, the flat sheet's bulging: the load path stays flat).
                    low = coarse["flat"]["parameter_low"] if "flat" in coarse \
                        else coarse["parameter_low"]
                    start = float(f"{0.95 * low:.4g}")
                while mesh == "coarse":
                    # Unstable already at the start: from half the load, down to 1/32 of it
                    # (a probe, the state and its index only, decides).
                    p = run(width, gravity, mesh, start, args.maximum, args.maximum_step,
                            args.ranks, executable, probe=True)
                    if not p.get("start_index") or start < requested / 20:
                        break
                    start /= 2
                    print(f"  unstable at the start (index {p['start_index']}): again from "
                          f"tau_n {start:g}", flush=True)
                r = run(width, gravity, mesh, start, args.maximum, args.maximum_step,
                        args.ranks, executable)
                r["start"], r["requested_start"] = start, requested
                if mesh != "coarse":
                    r["requested_start"] = start  # noted in the header
                results[key] = r
                keep(key, r)
                report(args, lines, results)
    report(args, lines, results)  # also when every row was kept (--reuse)


def report(args, lines, results):
    """The table of the rows in @p results so far, written to --output."""
    rows = [row(w, g, m, results[w, g, m], results.get((w, g, "coarse")))
            for g in args.gravities for w in args.widths for m in args.meshes
            if (w, g, m) in results]
    buckle_runs.write_report(args.output, "\n".join(lines + rows) + "\n")

if __name__ == "__main__":
    main()
