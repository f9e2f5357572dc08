# SPDX-License-Identifier: LGPL-2.1-or-later
"""What the benchmark scripts share: running the program, reading its summary.json, writing a report.

Each script imports this module (it lives beside them) and runs the Release
build of buckle on a parameter file made of an `include` of a prm file plus a
few overridden entries. The numbers come from the run summary the program
writes, OUTPUT_DIRECTORY/summary.json (read_summary() and the accessors
below); the log (stdout) is kept as the record, and parse_log() reads the
logs kept from before summary.json existed.
"""
import json
import os
import platform
import re
import shutil
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
RESULTS = os.path.join(ROOT, "benchmarks", "results")
EXECUTABLE = os.path.join(ROOT, "build", "buckle")


SUMMARY = "summary.json"


# --- summary.json: what the scripts read from a run -------------------------------------------
#
# The program writes OUTPUT_DIRECTORY/summary.json (the prm entry `Output directory`, relative
# to the repository root) at the end of every run, also when it fails to converge; an input
# error exits before writing it. Non-finite numbers are null (None here).

def summary_path(output_directory):
    """Where a run with @p output_directory (relative to ROOT, or absolute) writes summary.json."""
    return os.path.join(ROOT, output_directory, SUMMARY)


def remove_summary(output_directory):
    """Remove a stale summary.json of an earlier run, so that it is never read for this one."""
    try:
        os.remove(summary_path(output_directory))
    except FileNotFoundError:
        pass


def read_summary(output_directory):
    """The parsed summary.json of the run with @p output_directory, or None if it is missing."""
    path = summary_path(output_directory)
    try:
        with open(path) as f:
            return json.load(f)
    except FileNotFoundError:
        return None
    except ValueError as e:  # cut short (it is written atomically, so this should not happen)
        sys.stderr.write(f"{path}: not valid JSON ({e})\n")
        return None


def completed(s):
    """True if summary @p s is of a run that completed (not failed, not missing)."""
    return s is not None and s.get("exit_reason") == "completed"


def first_solution(s):
    """The first solution of summary @p s (the load path's, finished on the final mesh), or {}."""
    return s.get("solution") or {}


def results(s):
    """The results of summary @p s under the names the scripts use (None where missing)."""
    first = first_solution(s)
    return {
        "dofs": s.get("dofs") or None,  # 0 until the final mesh is solved (a failed run)
        "newton": s.get("newton_iterations"),
        "newton_fine": s.get("final_mesh_newton_iterations"),
        "wall": s.get("wall_time"),
        "memory": s.get("peak_memory_per_rank_mib"),
        "energy": first.get("energy"),
        "deflection": first.get("central_deflection"),
        "residual": first.get("residual"),
        "load_steps": s.get("load_steps"),
        "solver": s.get("linear_solver"),  # names the back end
    }


def newton_steps(mesh):
    """(linear its, step s, solve s, assembly s) of each Newton step of a meshes[] entry of a
    summary (assembly: of the Jacobian at the new state)."""
    return [(st["linear_iterations"], st["seconds"], st["solve_seconds"], st["assembly_seconds"])
            for st in mesh.get("newton_steps", [])]


def step_split(mesh):
    """(set-up s, rest of the solve s, assembly s, line search s) of each Newton step of a
    meshes[] entry: the AMG set-up or factorisation, the Krylov iterations or substitutions,
    the Jacobian at the new state, the line search's other evaluations (0 where a summary
    written before these were recorded lacks them)."""
    return [(st.get("setup_seconds", 0.0), st["solve_seconds"] - st.get("setup_seconds", 0.0),
             st["assembly_seconds"], st.get("line_search_seconds", 0.0))
            for st in mesh.get("newton_steps", [])]


def final_mesh(s):
    """The meshes[] entry of summary @p s with the first solution's last Newton steps: the
    final mesh of the nested iteration or of the axisymmetric start ({} if only the load
    path's mesh, whose steps are not listed, was solved)."""
    meshes = s.get("meshes") or []
    return meshes[-1] if meshes and meshes[-1].get("newton_steps") else {}


def final_mesh_steps(s):
    """newton_steps() of final_mesh(s)."""
    return newton_steps(final_mesh(s))


def refined_meshes(s):
    """{level: (DoFs, newton_steps())} of each refined mesh of the nested iteration of
    summary @p s that has Newton steps (the first solution's, at full load)."""
    return {m["level"]: (m["dofs"], newton_steps(m)) for m in (s.get("meshes") or [])[1:]
            if m.get("newton_steps")}


def search(s):
    """The "search" object of summary @p s ({} when neither deflation nor continuation ran)."""
    return s.get("search") or {}


def deflated_solves(s):
    """The deflated solves of summary @p s: dicts with shift, iterations, residual, outcome,
    seconds, replayed (also the ones replayed from a checkpoint, as the log lists them)."""
    return search(s).get("deflated_solves") or []


def solutions_by_energy(s):
    """The solutions of summary @p s, lowest energy first (as the log's table; a null energy
    last)."""
    return sorted(s.get("solutions") or [],
                  key=lambda x: (x.get("energy") is None, x.get("energy") or 0.0))


def minimum_solution(s):
    """The solution of summary @p s marked as the one of minimum energy, or None."""
    return next((x for x in s.get("solutions") or [] if x.get("minimum_energy")), None)


def failed_load_steps(s):
    """The load_path entries of summary @p s that did not converge (retried with a smaller
    load, or the one the run stopped at)."""
    return [x for x in s.get("load_path") or [] if not x.get("converged")]


def largest_converged_load(s):
    """The largest load factor of a converged load step of summary @p s (0 if none)."""
    return max((x["load"] for x in s.get("load_path") or [] if x.get("converged")),
               default=0.0)


def newton_attempts(s):
    """Newton iterations attempted in the run of summary @p s: those of every attempted load
    step plus every Newton step listed on the refined meshes."""
    return (sum(x.get("newton_iterations") or 0 for x in s.get("load_path") or [])
            + sum(len(m.get("newton_steps") or []) for m in s.get("meshes") or []))


# --- the log: only for logs kept from before summary.json (the scripts' --from-logs) ------------

def grab(log, pattern, cast=float):
    """The first group of @p pattern in @p log, cast, or None."""
    m = re.search(pattern, log)
    return cast(m.group(1)) if m else None


def parse_log(log):
    """results() read from a log's results block and first lines instead of summary.json: for
    the logs kept from before the program wrote summary.json (--from-logs)."""
    return {
        "dofs": grab(log, r"DoFs\s+=\s+(\d+)", int),
        "newton": grab(log, r"Newton iterations\s+=\s+(\d+)", int),
        "newton_fine": grab(log, r"\(final mesh (\d+)\)", int),
        "wall": grab(log, r"wall time\s+=\s+([0-9.eE+-]+) s"),
        "memory": grab(log, r"peak memory per rank\s+=\s+([0-9.eE+-]+) MiB"),
        "energy": grab(log, r"energy Pi\s+=\s+([0-9.eE+-]+)"),
        "deflection": grab(log, r"central deflection\s+=\s+([0-9.eE+-]+)"),
        "residual": grab(log, r"final residual\s+=\s+([0-9.eE+-]+)"),
        "load_steps": grab(log, r"reached full load in (\d+) load steps", int),
        "solver": grab(log, r"linear solver: (.*)", str),  # names the back end
    }


# The annulus files prm/paper/annulus-l0-W.prm run a wavenumber selection as shipped; the
# scripts that take their geometry and loads for a run of their own switch it off.
NO_SELECTION = "subsection Wavenumber selection\n  set Enabled = false\nend\n"


def overrides(settings):
    """prm text for "subsection path/entry=value" items (the scripts' --set)."""
    text = ""
    for setting in settings:
        path, value = setting.split("=", 1)
        *sections, entry = path.split("/")
        text += "".join(f"subsection {s}\n" for s in sections)
        text += f"  set {entry} = {value}\n" + "end\n" * len(sections)
    return text


def private_copy(executable=EXECUTABLE):
    """A copy of @p executable and the library beside it in a new folder, so that rebuilding
    during a long benchmark changes nothing; run() finds the copied library first."""
    folder = tempfile.mkdtemp()
    shutil.copy2(executable, folder)
    library = os.path.join(os.path.dirname(executable), "libbuckle_lib.so")
    if os.path.exists(library):
        shutil.copy2(library, folder)
    return os.path.join(folder, os.path.basename(executable))


def add_executable_arguments(parser):
    """--executables (several builds to compare in one go) and --labels (their names)."""
    parser.add_argument("--executables", nargs="+", default=[EXECUTABLE])
    parser.add_argument("--labels", nargs="+", help="one name per executable (default exe0, ...)")


def labelled_copies(parser, args):
    """(labels, private copies) of the executables of add_executable_arguments()."""
    labels = args.labels or [f"exe{k}" for k in range(len(args.executables))]
    if len(labels) != len(args.executables):
        parser.error("--labels needs one label per executable")
    return labels, [private_copy(e) for e in args.executables]


def named_executables(labels, executables):
    """'label: path, ...' for a report's first line."""
    return ", ".join(f"{l}: {os.path.relpath(e, ROOT)}" for l, e in zip(labels, executables))


def run(prm_text, ranks, executable=EXECUTABLE, log_path=None, timeout=None,
        output_directory=None, bind=True):
    """Run the program on @p prm_text with mpirun; (status, stdout + stderr, elapsed s).

    With @p bind False the ranks are not bound to cores: for runs side by side, which mpirun
    would otherwise each bind to the first cores.

    Give the run's `Output directory` as @p output_directory to remove a stale summary.json
    there first; then read_summary(output_directory) reads this run's.
    """
    if output_directory is not None:
        remove_summary(output_directory)
    with tempfile.NamedTemporaryFile("w", suffix=".prm", delete=False) as f:
        f.write(prm_text)
        name = f.name
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    # The library beside the executable first (a private_copy(); the build's otherwise).
    env["LD_LIBRARY_PATH"] = os.pathsep.join(
        [os.path.dirname(os.path.abspath(executable))]
        + [p for p in [os.environ.get("LD_LIBRARY_PATH")] if p])
    command = (["mpirun", "-np", str(ranks), "--oversubscribe"]
               + ([] if bind else ["--bind-to", "none"]) + [executable, name])
    start = time.time()
    try:
        out = subprocess.run(command, cwd=ROOT, env=env, capture_output=True, text=True,
                             timeout=timeout)
        status, log = out.returncode, out.stdout + out.stderr
    except subprocess.TimeoutExpired as e:
        status = "timeout"
        log = (e.stdout or b"").decode() + (e.stderr or b"").decode()
    elapsed = time.time() - start
    os.unlink(name)
    if log_path:
        os.makedirs(os.path.dirname(log_path), exist_ok=True)
        with open(log_path, "w") as f:
            f.write(log)
    if status != 0:
        sys.stderr.write(log[-3000:])
    return status, log, elapsed


def machine():
    """One phrase naming this machine."""
    return f"{os.cpu_count()} cores ({platform.processor() or platform.machine()})"


def commit():
    """The repository's commit (short hash, "+ changes" when the work tree differs)."""
    try:
        head = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=ROOT,
                              capture_output=True, text=True).stdout.strip()
        dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"],
                               cwd=ROOT, capture_output=True, text=True).stdout.strip()
        return head + (" + changes" if dirty else "")
    except OSError:
        return "unknown"


def stamp():
    """Date, commit and machine of a report, as one phrase."""
    return f"{time.strftime('%Y-%m-%d')}, commit {commit()}, {machine()}"


def command_line():
    """The command that is running, as a user would type it."""
    script = os.path.relpath(os.path.abspath(sys.argv[0]), ROOT)
    return " ".join(["python3", script] + sys.argv[1:])


def write_report(path, text):
    """Write @p text to @p path (creating its folder) and print it."""
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(text)
    print(text)
