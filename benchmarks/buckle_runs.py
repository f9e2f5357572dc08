"""What the benchmark scripts share: running the program, reading its log, writing a report.

Each script imports this module (it lives beside them) and runs the Release
build of buckle on a parameter file made of an `include` of a prm file plus a
few overridden entries.
"""
import os
import platform
import re
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
RESULTS = os.path.join(ROOT, "benchmarks", "results")
EXECUTABLE = os.path.join(ROOT, "build", "buckle")


def grab(log, pattern, cast=float):
    """The first group of @p pattern in @p log, cast, or None."""
    m = re.search(pattern, log)
    return cast(m.group(1)) if m else None


def summary(log):
    """The results block and the first lines of a run's log."""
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


NEWTON_LINE = re.compile(r"^\s*Newton\s+\d+\s.*linear its\s+(\d+).*\s([0-9.]+) s "
                         r"\(solve ([0-9.]+), assembly ([0-9.]+) x (\d+)\)")


def final_mesh_steps(log):
    """Newton steps after the last refinement: (linear its, step s, solve s, assembly s) each."""
    part = log.split("Newton at full load on mesh level")[-1]
    steps = []
    for line in part.splitlines():
        m = NEWTON_LINE.match(line)
        if m:
            steps.append((int(m.group(1)), float(m.group(2)), float(m.group(3)),
                          float(m.group(4))))
    return steps


def overrides(settings):
    """prm text for "subsection path/entry=value" items (the scripts' --set)."""
    text = ""
    for setting in settings:
        path, value = setting.split("=", 1)
        *sections, entry = path.split("/")
        text += "".join(f"subsection {s}\n" for s in sections)
        text += f"  set {entry} = {value}\n" + "end\n" * len(sections)
    return text


def run(prm_text, ranks, executable=EXECUTABLE, log_path=None, timeout=None):
    """Run the program on @p prm_text with mpirun; (status, stdout + stderr, elapsed s)."""
    with tempfile.NamedTemporaryFile("w", suffix=".prm", delete=False) as f:
        f.write(prm_text)
        name = f.name
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    command = ["mpirun", "-np", str(ranks), "--oversubscribe", executable, name]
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
