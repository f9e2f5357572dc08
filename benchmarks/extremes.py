#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-2.1-or-later
"""The extremes study (issue 5): run every case of prm/extremes/ and tabulate.

Each case is a parameter file prm/extremes/NAME.prm, generated from one of two
small bases (the paper's 3 kV disc on its coarse mesh, and a small buckling
annulus without gravity for the deflation cases) with a few entries changed;
`--write-prm` regenerates the files from the table CASES below. The study runs
each file with a private copy of build/buckle on one rank, keeps its log in
benchmarks/results/extremes/NAME.log, and writes a Markdown table to
benchmarks/results/extremes.md (and stdout): converged or not, Newton
iterations and load steps, energy, central deflection, DoFs, wall time and
what the program said (exit status and its last error line), the numbers read
from the run summary the program writes (output/extremes/NAME/summary.json,
also written when a run fails to converge), followed by the
checks the issue asks for (zero load, linear response to tiny loads, one
versus several load steps, the largest load that converges, mesh
sensitivity).

    python3 benchmarks/extremes.py [--cases NAME ...] [--write-prm]
                                   [--timeout 900] [--executable build/buckle]

The load ladder (cases load-x*) runs in order of increasing load and stops
after the first rung that fails; the failing run reports the largest load
factor it reached. --from-logs rebuilds the table from the kept logs (parsing
them: they predate summary.json).
"""
import argparse
import os
import re
import subprocess
import sys
import time

import buckle_runs

ROOT = buckle_runs.ROOT
PRM_DIR = os.path.join(ROOT, "prm", "extremes")
LOG_DIR = os.path.join(ROOT, "benchmarks", "results", "extremes")


def output_directory(name):
    """A case's `Output directory` (the bases' output/extremes/NAME)."""
    return os.path.join("output", "extremes", name)


# The paper's 3 kV fit case on the coarse mesh of prm/disc.prm's former default
# (10 D0 over the electrode, 40 D0 at the clamp), no VTU.
DISC = {
    "": {"Scene": "disc", "Output directory": "output/extremes/NAME"},
    "Material": {"c1": "1", "c2": "1"},
    "Loads": {"Gravity": "3.6e-4", "Normal traction": "0.18", "Tangential traction": "",
              "Fringing strength": "0.6", "Fringe width": "13.333333333333334"},
    "Disc": {"Diameter": "666.6666666666667", "Electrode diameter": "266.6666666666667",
             "Domain": "quarter", "Element size in active region": "10",
             "Element size at clamp": "40", "Elements across fringe band": "2",
             "Layers through thickness": "1"},
    "Discretisation": {"Polynomial degree": "2", "Global refinements": "0"},
    "Load stepping": {},
    "Newton": {},
    "Linear solver": {"Type": "direct"},
    "Output": {"Write VTU": "false"},
}

# tests/test_tools.h buckling_annulus(): a small annulus without gravity whose
# flat first solution is unstable; one deflation shift, a short sweep.
ANNULUS = {
    "": {"Scene": "annulus", "Output directory": "output/extremes/NAME"},
    "Loads": {"Gravity": "0", "Normal traction": "0.4", "Fringing strength": "0.6",
              "Fringe width": "4"},
    "Annulus": {"Diameter": "120", "Electrode outer radius": "40", "Electrode width": "20",
                "Element size in active region": "4", "Element size inside": "8",
                "Element size at clamp": "10"},
    "Discretisation": {"Global refinements": "0"},
    "Output": {"Write VTU": "false"},
    "Deflation": {"Enabled": "true", "Maximum iterations": "40", "Time limit": "60",
                  "Maximum solutions": "4"},
}

PAPER_LOADS = {"Gravity": 3.6e-4, "Normal traction": 0.18}


def scaled_loads(factor):
    """The paper's 3 kV loads times @p factor (kappa and s0 kept)."""
    return {f"Loads/{k}": f"{v * factor:.6g}" for k, v in PAPER_LOADS.items()}


def aspect(diameter):
    """The paper's disc scaled to @p diameter: electrode 0.4 D, s0 = D/50, the mesh
    in proportion but at most 20 D0 in the active region."""
    s = diameter / 666.6666666666667
    return {"Disc/Diameter": f"{diameter:g}", "Disc/Electrode diameter": f"{0.4 * diameter:.10g}",
            "Loads/Fringe width": f"{13.333333333333334 * s:.10g}",
            "Disc/Element size in active region": f"{min(10 * s, 20):.4g}",
            "Disc/Element size at clamp": f"{40 * s:.4g}"}


# name, group, description, base, settings (subsection/entry: value)
CASES = [
    ("reference", "reference", "paper's 3 kV disc, coarse mesh", DISC, {}),
    ("zero-load", "zero", "all loads 0", DISC,
     {"Loads/Gravity": "0", "Loads/Normal traction": "0", "Loads/Fringing strength": "",
      "Loads/Fringe width": ""}),
    ("tiny-1e-7", "tiny", "loads x 1e-7, one step", DISC,
     {**scaled_loads(1e-7), "Load stepping/First load": "1"}),
    ("tiny-5e-8", "tiny", "loads x 5e-8, one step", DISC,
     {**scaled_loads(5e-8), "Load stepping/First load": "1"}),
    ("tiny-1e-6", "tiny", "loads x 1e-6, one step", DISC,
     {**scaled_loads(1e-6), "Load stepping/First load": "1"}),
    ("tiny-5e-7", "tiny", "loads x 5e-7, one step", DISC,
     {**scaled_loads(5e-7), "Load stepping/First load": "1"}),
    ("kappa-0", "kappa", "kappa = 0 (no fringing traction)", DISC,
     {"Loads/Fringing strength": "0"}),
    ("kappa-1.2", "kappa", "kappa = 1.2", DISC, {"Loads/Fringing strength": "1.2"}),
    ("kappa-2", "kappa", "kappa = 2", DISC, {"Loads/Fringing strength": "2"}),
    ("c2-0", "material", "c2 = 0 (neo-Hookean)", DISC, {"Material/c2": "0"}),
    ("c2-5", "material", "c2 = 5 c1", DISC, {"Material/c2": "5"}),
    ("aspect-100", "aspect", "diameter 100 D0", DISC, aspect(100)),
    ("aspect-333", "aspect", "diameter 333 D0", DISC, aspect(333.3333333333333)),
    ("aspect-1000", "aspect", "diameter 1000 D0", DISC, aspect(1000)),
    ("aspect-2000", "aspect", "diameter 2000 D0", DISC, aspect(2000)),
    ("mesh-a5-c20", "mesh", "h 5 D0 (active), 20 D0 (clamp)", DISC,
     {"Disc/Element size in active region": "5", "Disc/Element size at clamp": "20"}),
    ("mesh-a10-c20", "mesh", "h 10 / 20 D0", DISC,
     {"Disc/Element size in active region": "10", "Disc/Element size at clamp": "20"}),
    ("mesh-a20-c20", "mesh", "h 20 / 20 D0", DISC,
     {"Disc/Element size in active region": "20", "Disc/Element size at clamp": "20"}),
    ("steps-one-1e-5", "steps", "loads x 1e-5, one load step", DISC,
     {**scaled_loads(1e-5), "Load stepping/First load": "1"}),
    ("steps-path-1e-5", "steps", "loads x 1e-5, default path", DISC, scaled_loads(1e-5)),
    ("steps-one-1e-3", "steps", "loads x 1e-3, first step at full load", DISC,
     {**scaled_loads(1e-3), "Load stepping/First load": "1"}),
    ("steps-path-1e-3", "steps", "loads x 1e-3, default path", DISC, scaled_loads(1e-3)),
    ("steps-fine-1e-3", "steps", "loads x 1e-3, growth 2, no predictor", DISC,
     {**scaled_loads(1e-3), "Load stepping/Initial growth factor": "2",
      "Load stepping/Maximum growth factor": "2", "Load stepping/Predictor": "none"}),
    ("steps-one-full", "steps", "full load, one step, no retry", DISC,
     {"Load stepping/First load": "1", "Load stepping/Minimum growth factor": "5"}),
    ("steps-fine-full", "steps", "full load, growth <= 2", DISC,
     {"Load stepping/Initial growth factor": "2", "Load stepping/Maximum growth factor": "2"}),
]
for factor in (2, 4, 8, 16, 32, 64, 128):
    # VTU on: a failing rung writes its last converged state, which must be finite.
    CASES.append((f"load-x{factor}", "ladder", f"loads x {factor}", DISC,
                  {**scaled_loads(factor), "Output/Write VTU": "true"}))
# Prestretch (issue 33): a stretch a round-off above 1 (the unstretched disc's numbers), and
# large ones: the prestress stiffens the sheet, the thinned sheet feels the loads per
# reference area as given.
for stretch in ("1.000000000001", "2", "3", "4"):
    CASES.append((f"prestretch-{stretch if len(stretch) < 5 else '1+1e-12'}", "prestretch",
                  f"lambda_p = {stretch}", DISC, {"Prestretch/Stretch": stretch}))
for alpha, q in (("1", "1"), ("1", "4"), ("1e-2", "1.5"), ("1e-4", "1"), ("1e-4", "1.5"),
                 ("1e-4", "2"), ("1e-4", "3"), ("1e-4", "4")):
    CASES.append((f"deflation-a{alpha}-q{q}", "deflation", f"alpha = {alpha}, q = {q}",
                  ANNULUS, {"Deflation/Initial shift": alpha, "Deflation/Minimum shift": alpha,
                            "Deflation/Power": q}))
# The remedy for the enormous first deflated steps at small alpha and large q:
# the trust region (Maximum step, in D0 with the normalised L2 norm).
for alpha, q in (("1e-4", "4"), ("1e-4", "1.5")):
    CASES.append((f"deflation-a{alpha}-q{q}-step1", "deflation",
                  f"alpha = {alpha}, q = {q}, step <= 1 D0", ANNULUS,
                  {"Deflation/Initial shift": alpha, "Deflation/Minimum shift": alpha,
                   "Deflation/Power": q, "Deflation/Maximum step": "1"}))


def render(name, description, base, settings):
    sections = {k: dict(v) for k, v in base.items()}
    for path, value in settings.items():
        section, entry = path.rsplit("/", 1)
        sections.setdefault(section, {})[entry] = value
    lines = [f"# Extremes study (benchmarks/extremes.py), case '{name}': {description}.",
             "# Generated by `python3 benchmarks/extremes.py --write-prm`."]
    for entry, value in sections[""].items():
        lines.append(f"set {entry} = {value.replace('NAME', name)}")
    for section, entries in sections.items():
        if section == "" or not entries:
            continue
        lines += ["", f"subsection {section}"]
        width = max(len(e) for e in entries)
        lines += [f"  set {e:<{width}} = {v}".rstrip() for e, v in entries.items()]
        lines.append("end")
    return "\n".join(lines) + "\n"


def parse(stdout, stderr):
    """What from_summary() reads, from a kept log: --from-logs only, for the logs from before
    summary.json (the output directories may hold a later run's summary)."""
    def grab(pattern, text=stdout, cast=float):
        m = re.search(pattern, text)
        return cast(m.group(1)) if m else None

    result = {
        "dofs": grab(r"DoFs\s+=\s+(\d+)", cast=int),
        "newton": grab(r"Newton iterations\s+=\s+(\d+)", cast=int),
        "load_steps": grab(r"reached full load in (\d+) load steps", cast=int),
        "energy": grab(r"energy Pi\s+=\s+(\S+)"),
        "deflection": grab(r"central deflection\s+=\s+(\S+)"),
        "wall": grab(r"wall time\s+=\s+([0-9.eE+-]+) s"),
        "largest_load": grab(r"largest load factor that converged is (\S+)", stderr),
        "attempted_steps": len(re.findall(r"^\s+load step\s+\d+: load factor", stdout, re.M)),
        "newton_attempted": len(re.findall(r"^\s+Newton\s+\d+\s+\|R\|", stdout, re.M)),
    }
    solves = re.findall(r"deflation: alpha \S+, (\d+) iterations", stdout)
    result["solves"] = len(solves)
    result["deflated_iterations"] = sum(int(s) for s in solves)
    result["new"] = len(re.findall(r"new solution \d+", stdout))
    result["equivalent"] = len(re.findall(r"equivalent to solution", stdout))
    minimum = re.search(r"^\s+\*\s*\d+\s+(-?[0-9.]+)\s+(-?[0-9.]+)\s+(-?[0-9.]+)", stdout, re.M)
    if minimum:
        result["min_energy"] = float(minimum.group(1))
        result["min_deflection"] = float(minimum.group(2))
        result["min_ripples"] = float(minimum.group(3))
    failed = [l for l in stdout.splitlines() if re.match(r"^\s+load step \d+ .*failed:", l)]
    result["retried"] = len(failed)
    result["last_step_failure"] = failed[-1].strip() if failed else ""
    return result


def last_step_failure(stdout):
    """The log's line of the last failed load step, e.g. "load step 4 (load factor 1.3e-01)
    failed: diverging ...": summary.json has the failed steps but not why they failed, so this
    one line still comes from the log."""
    failed = [l for l in stdout.splitlines() if re.match(r"^\s+load step \d+ .*failed:", l)]
    return failed[-1].strip() if failed else ""


def from_summary(s, stdout):
    """The results of a run from its summary.json @p s (None: all missing), under parse()'s
    names; only last_step_failure (a text) is taken from its log @p stdout."""
    if s is None:
        s = {}
    r = buckle_runs.results(s)
    solves = buckle_runs.deflated_solves(s)
    load_path = s.get("load_path") or []
    result = {
        "dofs": r["dofs"],
        "newton": r["newton"],
        # the log's "reached full load in N load steps" line: only once the path got there
        "load_steps": r["load_steps"] if r["load_steps"] else None,
        "energy": r["energy"],
        "deflection": r["deflection"],
        "wall": r["wall"],
        "largest_load": buckle_runs.largest_converged_load(s) if load_path else None,
        "attempted_steps": len(load_path),
        "newton_attempted": buckle_runs.newton_attempts(s),
        "solves": len(solves),
        "deflated_iterations": sum(x["iterations"] for x in solves),
        "new": max(len(s.get("solutions") or []) - 1, 0),
        "equivalent": buckle_runs.search(s).get("equivalent", 0),
        "retried": len(buckle_runs.failed_load_steps(s)),
        "last_step_failure": last_step_failure(stdout),
    }
    minimum = buckle_runs.minimum_solution(s)
    if minimum:
        result["min_energy"] = minimum.get("energy")
        result["min_deflection"] = minimum.get("central_deflection")
        result["min_ripples"] = minimum.get("ripples")
    return result


def run(name, executable, timeout):
    prm = os.path.join(PRM_DIR, name + ".prm")
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    buckle_runs.remove_summary(output_directory(name))
    start = time.time()
    try:
        out = subprocess.run([executable, prm], cwd=ROOT, env=env, capture_output=True,
                             text=True, timeout=timeout)
        status, stdout, stderr = out.returncode, out.stdout, out.stderr
    except subprocess.TimeoutExpired as e:
        status = "timeout"
        stdout = e.stdout.decode() if isinstance(e.stdout, bytes) else (e.stdout or "")
        stderr = e.stderr.decode() if isinstance(e.stderr, bytes) else (e.stderr or "")
    elapsed = time.time() - start
    with open(os.path.join(LOG_DIR, name + ".log"), "w") as f:
        f.write(stdout + f"\n--- stderr ---\n{stderr}--- exit status {status} after "
                f"{elapsed:.1f} s ---\n")
    result = from_summary(buckle_runs.read_summary(output_directory(name)), stdout)
    return summarise(name, result, stderr, status, elapsed)


def summarise(name, result, stderr, status, elapsed):
    """@p result plus the exit status, time and what the program said: the last line of its
    stderr (a text, and also there when no summary.json was written: an input error, a crash,
    the timeout)."""
    result.update(status=status, elapsed=elapsed,
                  said=(stderr.strip().splitlines() or [""])[-1])
    result["output_clean"] = output_is_clean(os.path.join(ROOT, output_directory(name)))
    return result


def from_log(name):
    """The result of an earlier run, read back from its log (--from-logs)."""
    with open(os.path.join(LOG_DIR, name + ".log")) as f:
        text = f.read()
    stdout, _, rest = text.partition("\n--- stderr ---\n")
    m = re.search(r"--- exit status (\S+) after ([0-9.]+) s ---", rest)
    stderr = rest[:m.start()] if m else rest
    status = (int(m.group(1)) if m.group(1).isdigit() else m.group(1)) if m else None
    return summarise(name, parse(stdout, stderr), stderr, status,
                     float(m.group(2)) if m else 0.0)


NON_FINITE = re.compile(r"(?<![A-Za-z])(nan|inf|infinity)(?![A-Za-z])", re.I)


def output_is_clean(directory):
    """True if no text file the run wrote holds a NaN or inf (the VTU pieces hold
    compressed binary data; the program checks those before writing them). summary.json is
    not scanned: it writes non-finite numbers as null, repeats what the CSV files hold, and its
    exit_reason is a message, free text."""
    if not os.path.isdir(directory):
        return True
    for dirpath, _, files in os.walk(directory):
        for name in files:
            if name in ("parameters.prm", buckle_runs.SUMMARY) or name.endswith(".vtu"):
                continue
            with open(os.path.join(dirpath, name), errors="replace") as f:
                if NON_FINITE.search(f.read()):
                    return False
    return True


def fmt(x, digits=7):
    if x is None:
        return ""
    return "0" if x == 0 else f"{x:.{digits}g}"


def row(name, description, r):
    if r is None:
        return f"| {name} | {description} | not run (a smaller load failed) | | | | | | |"
    deflation = name.startswith("deflation")
    status = r["status"]
    if deflation:
        converged = f"{1 + r['new']} solution(s)" if status == 0 else "no"
        its = f"{r['solves']} solves / {r['deflated_iterations']} deflated its"
        energy, deflection = r.get("min_energy"), r.get("min_deflection")
    else:
        converged = "yes" if status == 0 else "no"
        if status == 0:
            its = f"{r['newton']} ({r['load_steps']} steps)"
        else:
            its = f"{r['newton_attempted']} ({r['attempted_steps']} steps tried)"
        energy, deflection = r["energy"], r["deflection"]
    said = f"status {status}"
    if status == 0 and r["retried"]:
        said += f"; {r['retried']} load step(s) failed and retried with a smaller load"
    if status != 0 and r["said"]:
        said += ": " + r["said"].replace("|", "\\|")
    elif deflation and status == 0:
        said += f"; minimum has {fmt(r.get('min_ripples'), 3)} ripples"
        if r["equivalent"]:
            said += f", {r['equivalent']} mirror image(s) recognised"
    if not r["output_clean"]:
        said += " **(NaN/inf in output!)**"
    wall = fmt(r["wall"] if r["wall"] is not None else r["elapsed"], 3)
    return (f"| {name} | {description} | {converged} | {its} | {fmt(energy, 9)} | "
            f"{fmt(deflection, 7)} | {fmt(r['dofs'])} | {wall} | {said} |")


def checks(results):
    lines = []
    g = results.get

    def ok(flag):
        return "PASS" if flag else "FAIL"

    z = g("zero-load")
    if z and z["status"] == 0:
        exact = z["newton"] == 0 and z["energy"] == 0 and abs(z["deflection"]) == 0
        lines.append(f"- zero load: {z['newton']} Newton iterations, Pi = {z['energy']:g}, "
                     f"central deflection {z['deflection']:g}: {ok(exact)}")
    for big, small, scale in (("tiny-1e-7", "tiny-5e-8", "1e-7"), ("tiny-1e-6", "tiny-5e-7",
                                                                   "1e-6")):
        a, b = g(big), g(small)
        if a and b and a["status"] == 0 and b["status"] == 0 and b["deflection"]:
            ratio = a["deflection"] / b["deflection"]
            err = abs(ratio / 2 - 1)
            lines.append(f"- linear response at loads x {scale}: deflection "
                         f"{a['deflection']:.6g} / {b['deflection']:.6g} = {ratio:.7f}, "
                         f"relative departure from 2 {err:.1e} (limit 1e-3): {ok(err < 1e-3)}; "
                         f"energy ratio {a['energy'] / b['energy']:.5f} (4 if quadratic)")
    for label, names in (("loads x 1e-5", ("steps-one-1e-5", "steps-path-1e-5")),
                         ("loads x 1e-3", ("steps-one-1e-3", "steps-path-1e-3",
                                           "steps-fine-1e-3")),
                         ("full load", ("reference", "steps-fine-full", "steps-one-full"))):
        done = [(n, g(n)) for n in names if g(n) and g(n)["status"] == 0]
        if len(done) >= 2:
            e0, w0 = done[0][1]["energy"], done[0][1]["deflection"]
            spread_e = max(abs(r["energy"] - e0) for _, r in done) / abs(e0)
            spread_w = max(abs(r["deflection"] - w0) for _, r in done) / abs(w0)
            lines.append(f"- {label}, {' / '.join(n for n, _ in done)} "
                         f"({' / '.join(str(r['load_steps']) for _, r in done)} load steps): "
                         f"energies agree to {spread_e:.1e}, central deflections to "
                         f"{spread_w:.1e} (relative): {ok(spread_e < 1e-6 and spread_w < 1e-6)}")
        failed = [n for n in names if g(n) and g(n)["status"] != 0]
        for n in failed:
            lines.append(f"- {label}, {n} did not converge (status {g(n)['status']})")
    ladder = [(n, d, r) for n, d, r in results.get("__ladder__", [])]
    converged = [1.0] if g("reference") and g("reference")["status"] == 0 else []
    for n, _, r in ladder:
        if r is None:
            continue
        factor = float(n.split("x")[1])
        if r["status"] == 0:
            converged.append(factor)
        else:
            reached = (r["largest_load"] or 0) * factor
            lines.append(f"- load ladder: the largest rung that converged is loads x "
                         f"{max(converged) if converged else 0:g}; at x {factor:g} the load path "
                         f"stopped at load factor {r['largest_load'] or 0:g} of it, i.e. loads x "
                         f"{reached:.4g} (gravity {reached * 3.6e-4:.4g}, tau_n "
                         f"{reached * 0.18:.4g}) is the largest load that converged")
            if r["last_step_failure"]:
                lines.append(f"  (last failed load step: `{r['last_step_failure']}`)")
            break
    else:
        if converged:
            lines.append(f"- load ladder: every rung converged, up to loads x {max(converged):g}")
    mesh = [(n, g(n)) for n in ("mesh-a5-c20", "mesh-a10-c20", "mesh-a20-c20", "reference")
            if g(n) and g(n)["status"] == 0]
    if mesh and mesh[0][0] == "mesh-a5-c20":
        e0, w0 = mesh[0][1]["energy"], mesh[0][1]["deflection"]
        parts = [f"{n} {(r['energy'] - e0) / abs(e0):+.2%} / {(r['deflection'] - w0) / abs(w0):+.2%}"
                 for n, r in mesh[1:]]
        lines.append("- in-plane element size, energy / central deflection relative to "
                     "mesh-a5-c20: " + ", ".join(parts))
    clean = all(r["output_clean"] for k, r in results.items() if not k.startswith("__") and r)
    lines.append(f"- no NaN or inf in any output file of any case: {ok(clean)}")
    return lines


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--cases", nargs="+", help="run only these cases")
    parser.add_argument("--write-prm", action="store_true",
                        help="(re)generate prm/extremes/*.prm from CASES and exit")
    parser.add_argument("--timeout", type=float, default=900, help="per case [s]")
    parser.add_argument("--from-logs", action="store_true",
                        help="do not run: rebuild the table from the logs of the last run")
    parser.add_argument("--executable", default=os.path.join(ROOT, "build", "buckle"))
    parser.add_argument("--output", default=os.path.join(ROOT, "benchmarks", "results",
                                                         "extremes.md"))
    args = parser.parse_args()

    if args.write_prm:
        os.makedirs(PRM_DIR, exist_ok=True)
        for name, _, description, base, settings in CASES:
            with open(os.path.join(PRM_DIR, name + ".prm"), "w") as f:
                f.write(render(name, description, base, settings))
        print(f"wrote {len(CASES)} files to {os.path.relpath(PRM_DIR, ROOT)}/")
        return

    selected = [c for c in CASES if not args.cases or c[0] in args.cases]
    missing = [c[0] for c in selected if not os.path.exists(os.path.join(PRM_DIR, c[0] + ".prm"))]
    if missing:
        sys.exit(f"missing prm/extremes/{missing[0]}.prm: run with --write-prm first")

    # A private copy, so that rebuilding during the study changes nothing.
    executable = buckle_runs.private_copy(args.executable)
    os.makedirs(LOG_DIR, exist_ok=True)
    load_before = os.getloadavg()

    results, ladder, ladder_failed = {}, [], False
    start = time.time()
    for name, group, description, _, _ in selected:
        if group == "ladder" and ladder_failed:
            results[name] = None
            ladder.append((name, description, None))
            continue
        if args.from_logs:
            r = from_log(name)
        else:
            print(f"running {name} ...", flush=True)
            r = run(name, executable, args.timeout)
        results[name] = r
        if group == "ladder":
            ladder.append((name, description, r))
            ladder_failed = ladder_failed or r["status"] != 0
    results["__ladder__"] = ladder
    total = time.time() - start
    if args.from_logs:
        total = sum(r["elapsed"] for k, r in results.items() if not k.startswith("__") and r)
        when = "table rebuilt from the logs of the last run"
    else:
        when = (f"load average (1/5/15 min) {' '.join(f'{x:.2f}' for x in load_before)} "
                f"before, {' '.join(f'{x:.2f}' for x in os.getloadavg())} after")

    lines = [
        f"Extremes study on {buckle_runs.machine()}, "
        f"{time.strftime('%Y-%m-%d %H:%M')}, one MPI rank per case, direct solver, coarse "
        f"meshes; {total:.0f} s in all; {when} (a shared machine: wall "
        f"times are indicative). Command `{buckle_runs.command_line()}`; cases in "
        "`prm/extremes/`, logs in `benchmarks/results/extremes/`.",
        "",
        "| case | what | converged | Newton its (load steps) | energy Pi | central deflection "
        "| DoFs | wall [s] | what the program said |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for name, _, description, _, _ in selected:
        lines.append(row(name, description, results[name]))
    lines += ["", "Checks:", ""] + checks(results)
    buckle_runs.write_report(args.output, "\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
