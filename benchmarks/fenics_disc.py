#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-2.1-or-later
"""The default disc (prm/disc.prm) solved with legacy FEniCS, as a reference for buckle.

A plain dolfin 2019 script (Debian's python3-dolfin) for the same problem as
`build/buckle prm/disc.prm`: the quarter of a clamped incompressible
Mooney-Rivlin disc (diameter 666 2/3, thickness 1, c1 = c2 = 1) with a
circular electrode (diameter 266 2/3) on both faces, under the dead loads of
SPEC 1 (gravity -rho_g e_z; tau_n into the sheet on the electrode; tau_t along
the in-plane outward normal, e_r, in a band of width s0 = kappa tau_n / tau_t
centred on the electrode edge), symmetry planes x = 0 (u_x = 0) and y = 0
(u_y = 0), the outer cylinder clamped. Mixed displacement-pressure
formulation, Taylor-Hood P2-P1 on tetrahedra, the Newton system solved by
PETSc's LU with MUMPS.

The mesh has buckle's vertex lattice: the in-plane plan of buckle's coarse
mesh (PolarSheet: a square core blended into rings, the electrode edge and
the fringe band's edges on rings, geometric growth to the clamp) is rebuilt
here from the same entries and refined --refinements times (new ring radii
halfway, new points halfway in angle as on buckle's cylindrical manifold), its
quadrilaterals are cut into two triangles along the shorter diagonal and the
triangles extruded into prisms (2^refinements layers through the thickness),
each cut into three tetrahedra (diagonals from the lower-numbered vertex,
which keeps the faces conforming). P2-P1 on this mesh has exactly as many
DoFs as buckle's Q2-Q1 on its own: 99,162 (94,335 u + 4,827 p) by default.
The outer circle is a polygon through buckle's vertices; the loaded regions
are whole faces, classified by their centroid's radius.

The load path is the plain continuation a FEniCS user writes: all loads times
a factor taken from a fixed increasing list (--loads), Newton's method with
the full step from the last converged state, and, when a step fails (no
convergence in --max-iterations, a non-finite residual or one growing 1e4
times over the step's first), a retry from the last converged state at the
geometric mean of the two loads. The whole path runs on the one mesh. Newton
converges when the residual norm is below --atol or --rtol times the norm of
the external force (buckle's criteria). Each Newton iteration is timed
(assembly of the residual and the Jacobian, the LU solve), as is the whole
run. Prints and, with --json, writes (on rank 0) the DoFs, the load path,
each Newton iteration, the energy Pi = strain energy - work of the loads (of
the quarter, as buckle reports it) and its parts, the central deflection
(u_z at the mid-surface on the axis), the largest deflection and the timings.

    mpirun -np N /usr/bin/python3 benchmarks/fenics_disc.py [--json FILE.json]
        [--element-size 14.142135623730951] [--clamp-size 14.142135623730951]
        [--refinements 1] [--loads 1e-8 1e-7 ...] [--mesh-only]

(with Open MPI as root: OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1).
For a quick run use a coarse mesh, e.g. --element-size 40 --clamp-size 40
--refinements 0.
"""
import argparse
import json
import math
import os
import resource
import time

import numpy as np

import dolfin as df

# Boundary markers of the facets.
SYMMETRY_X, SYMMETRY_Y, CLAMP = 1, 2, 5
BOTTOM, TOP = 30, 40  # + region: 0 passive, 1 electrode, 2 electrode and band, 3 band outside
PASSIVE, ACTIVE, ACTIVE_BAND, PASSIVE_BAND = 0, 1, 2, 3

DEFAULTS = {  # prm/disc.prm
    "diameter": 666.6666666666667,
    "electrode_diameter": 266.6666666666667,
    "element_size": 14.142135623730951,
    "clamp_size": 14.142135623730951,
    "growth_ratio": 1.25,
    "band_elements": 2,
    "layers": 1,
    "refinements": 1,
    "c1": 1.0,
    "c2": 1.0,
    "gravity": 3.6e-4,
    "tau_n": 0.18,
    "tau_t": 8.1e-3,
    "kappa": 0.6,
}
LOADS = [1e-8, 1e-7, 1e-6, 1e-5, 1e-4, 1e-3, 1e-2, 0.1, 1.0]


def log(comm, *text):
    """Print on rank 0."""
    if df.MPI.rank(comm) == 0:
        print(*text, flush=True)


# --- the mesh ------------------------------------------------------------------------------------

def c_round(x):
    """std::round: halves away from zero."""
    return int(math.floor(x + 0.5))


def ring_plan(args, s0):
    """buckle's DiscScene::plan_rings and PolarSheet for these entries: (n_angular, core side,
    transition rings, ring radii from the first circle to the clamp)."""
    radius, electrode = 0.5 * args.diameter, 0.5 * args.electrode_diameter
    h_a = args.element_size
    band_lo = electrode - 0.5 * s0
    band_hi = band_lo + s0
    first_circle = band_lo if s0 > 0 else max(electrode - h_a, 0.5 * electrode)
    arc_cells = math.ceil(0.5 * math.pi * electrode / h_a)
    n_angular = max(2, 2 * ((arc_cells + 1) // 2))
    core_side = 0.6 * first_circle
    n_transition = max(1, c_round((first_circle - core_side) / h_a))

    radii = [first_circle]

    def add_uniform(to, n):
        start = radii[-1]
        radii.extend(start + (to - start) * k / n for k in range(1, n + 1))

    def last_size():
        return radii[-1] - radii[-2] if len(radii) > 1 else radii[-1]

    if s0 > 0:  # Grading::add_band
        for stop in (electrode, band_hi):
            if stop > radii[-1] + 1e-12 * max(1.0, abs(band_hi)):
                add_uniform(stop, max(1, c_round(args.band_elements * (stop - radii[-1]) / s0)))
    else:  # Grading::add_sized
        add_uniform(electrode, max(1, math.ceil((electrode - radii[-1]) / h_a - 1e-9)))

    # Grading::grow_to: geometric growth to the clamp, scaled to end on it.
    start, h, x, sizes = radii[-1], min(h_a, last_size()), radii[-1], []
    while x < radius - 1e-9 * radius:
        h = min(h * args.growth_ratio, args.clamp_size)
        sizes.append(h)
        x += h
    if len(sizes) > 1 and x - radius > 0.5 * sizes[-1]:
        x -= sizes.pop()
    scale = (radius - start) / (x - start)
    for s in sizes:
        radii.append(radii[-1] + s * scale)
    radii[-1] = radius
    return n_angular, core_side, n_transition, radii


def plane_lattice(args, s0):
    """The in-plane vertices (array N x 2) and quadrilaterals (rows v0 v1 v2 v3 in deal.II's
    lexicographic order) of buckle's mesh after --refinements global refinements."""
    n_angular, a, n_transition, radii = ring_plan(args, s0)
    f = 2 ** args.refinements
    nc, na = (n_angular // 2) * f, n_angular * f
    fine_radii = [radii[0]]
    for r0, r1 in zip(radii[:-1], radii[1:]):
        fine_radii.extend(r0 + (r1 - r0) * k / f for k in range(1, f + 1))

    points = [(i * a / nc, j * a / nc) for j in range(nc + 1) for i in range(nc + 1)]
    quads = []
    core = lambda i, j: i + (nc + 1) * j
    for j in range(nc):
        for i in range(nc):
            quads.append((core(i, j), core(i + 1, j), core(i, j + 1), core(i + 1, j + 1)))
    previous = [core(nc, m) if m <= nc else core(2 * nc - m, nc) for m in range(na + 1)]
    square = [np.array(points[v]) for v in previous]
    theta = [0.5 * math.pi * m / na for m in range(na + 1)]
    circle = lambda r, m: np.array([r * math.cos(theta[m]), r * math.sin(theta[m])])

    def add_ring(position):
        nonlocal previous
        ring = list(range(len(points), len(points) + na + 1))
        points.extend(tuple(position(m)) for m in range(na + 1))
        quads.extend((previous[m], ring[m], previous[m + 1], ring[m + 1]) for m in range(na))
        previous = ring

    n_blend = n_transition * f
    for k in range(1, n_blend + 1):
        t = k / n_blend
        add_ring(lambda m: (1 - t) * square[m] + t * circle(fine_radii[0], m))
    for r in fine_radii[1:]:
        add_ring(lambda m: circle(r, m))
    points = np.array(points)
    points[np.abs(points) < 1e-12 * args.diameter] = 0.0  # exact symmetry planes
    return points, np.array(quads, dtype=np.int64)


def tetrahedra(points, quads, n_layers):
    """Vertices (N (n_layers + 1) x 3) and tetrahedra of the sheet 0 <= z <= 1: each quad cut
    into two triangles (shorter diagonal), each triangle extruded into n_layers prisms, each
    prism cut into three tetrahedra with the diagonal of every side face from its
    lower-numbered vertex below to the higher one above."""
    nv = len(points)
    triangles = []
    for v0, v1, v2, v3 in quads:
        if (np.linalg.norm(points[v0] - points[v3])
                <= np.linalg.norm(points[v1] - points[v2])):
            triangles += [(v0, v1, v3), (v0, v3, v2)]
        else:
            triangles += [(v0, v1, v2), (v1, v3, v2)]
    vertices = np.vstack([np.column_stack([points, np.full(nv, l / n_layers)])
                          for l in range(n_layers + 1)])
    cells = []
    for tri in triangles:
        a, b, c = sorted(tri)
        for l in range(n_layers):
            A, B, C = (l * nv + a, l * nv + b, l * nv + c)
            A1, B1, C1 = (A + nv, B + nv, C + nv)
            cells += [(A, B, C, C1), (A, B, B1, C1), (A, A1, B1, C1)]
    return vertices, np.array(cells, dtype=np.int64)


def build_mesh(comm, args, s0):
    """The tetrahedral mesh, built on rank 0 and distributed (dolfin's partitioner)."""
    mesh = df.Mesh(comm)
    if df.MPI.rank(comm) == 0:
        points, quads = plane_lattice(args, s0)
        vertices, cells = tetrahedra(points, quads, args.layers * 2 ** args.refinements)
        editor = df.MeshEditor()
        editor.open(mesh, "tetrahedron", 3, 3)
        editor.init_vertices_global(len(vertices), len(vertices))
        for i, x in enumerate(vertices):
            editor.add_vertex(i, x)
        editor.init_cells_global(len(cells), len(cells))
        for i, c in enumerate(cells):
            editor.add_cell(i, c)
        editor.close()
    if df.MPI.size(comm) > 1:
        df.cpp.mesh.MeshPartitioning.build_distributed_mesh(mesh)
    return mesh


def facet_markers(mesh, args, s0):
    """Boundary markers: symmetry planes, clamp, and the bottom and top faces by load region
    (the region of a face is that of its centroid)."""
    mesh.init(2, 3)  # for Facet.exterior(), also across ranks
    markers = df.MeshFunction("size_t", mesh, 2, 0)
    tol = 1e-8 * args.diameter
    electrode = 0.5 * args.electrode_diameter
    for facet in df.facets(mesh):
        if not facet.exterior():
            continue
        c = facet.midpoint()
        x, y, z = c.x(), c.y(), c.z()
        if abs(z) < 1e-8 or abs(z - 1.0) < 1e-8:
            r = math.hypot(x, y)
            band = s0 > 0 and abs(r - electrode) <= 0.5 * s0
            region = ((ACTIVE_BAND if band else ACTIVE) if r < electrode
                      else (PASSIVE_BAND if band else PASSIVE))
            markers[facet] = (TOP if z > 0.5 else BOTTOM) + region
        elif abs(x) < tol:
            markers[facet] = SYMMETRY_X
        elif abs(y) < tol:
            markers[facet] = SYMMETRY_Y
        else:
            markers[facet] = CLAMP
    return markers


# --- the problem ---------------------------------------------------------------------------------

class Disc:
    """Spaces, forms and boundary conditions of the mixed problem on @p mesh."""

    def __init__(self, mesh, markers, args):
        self.mesh = mesh
        P2 = df.VectorElement("Lagrange", mesh.ufl_cell(), 2)
        P1 = df.FiniteElement("Lagrange", mesh.ufl_cell(), 1)
        self.W = df.FunctionSpace(mesh, df.MixedElement([P2, P1]))
        self.w = df.Function(self.W)
        self.load = df.Constant(0.0)
        self.p0 = 2 * args.c1 + 4 * args.c2  # the stress-free flat state's pressure

        w, v, dw = self.w, df.TestFunction(self.W), df.TrialFunction(self.W)
        u, p = df.split(w)
        c1, c2 = df.Constant(args.c1), df.Constant(args.c2)
        F = df.Identity(3) + df.grad(u)
        C = F.T * F
        I1 = df.tr(C)
        I2 = 0.5 * (I1 ** 2 - df.tr(C * C))
        J = df.det(F)
        strain = c1 * (I1 - 3) + c2 * (I2 - 3)

        metadata = {"quadrature_degree": args.quadrature_degree}
        dx = df.dx(domain=mesh, metadata=metadata)
        ds = df.ds(domain=mesh, subdomain_data=markers, metadata=metadata)
        x = df.SpatialCoordinate(mesh)
        e_r = df.as_vector((x[0], x[1], 0)) / df.sqrt(x[0] ** 2 + x[1] ** 2)
        tau_n, tau_t = df.Constant(args.tau_n), df.Constant(args.tau_t)
        body = df.as_vector((0, 0, -args.gravity))

        # Dead loads: gravity; on the electrode -tau_n e_z on the top face, +tau_n e_z on the
        # bottom one; tau_t e_r in the band on both faces.
        gravity_work = df.dot(body, u) * dx
        traction_work = (-tau_n * u[2] * ds((TOP + ACTIVE, TOP + ACTIVE_BAND))
                         + tau_n * u[2] * ds((BOTTOM + ACTIVE, BOTTOM + ACTIVE_BAND)))
        if args.tau_t != 0:
            traction_work += tau_t * df.dot(e_r, u) * ds(
                (TOP + ACTIVE_BAND, TOP + PASSIVE_BAND,
                 BOTTOM + ACTIVE_BAND, BOTTOM + PASSIVE_BAND))
        lagrangian = ((strain - p * (J - 1)) * dx
                      - self.load * (gravity_work + traction_work))
        residual = df.derivative(lagrangian, w, v)
        parameters = {"optimize": True, "cpp_optimize": True}
        # Compiled once here (cached by FFC), assembled in the Newton loop.
        self.residual = df.Form(residual, form_compiler_parameters=parameters)
        self.jacobian = df.Form(df.derivative(residual, w, dw),
                                form_compiler_parameters=parameters)
        self.force = df.Form(df.derivative(gravity_work + traction_work, w, v),
                             form_compiler_parameters=parameters)
        self.energy_forms = {
            "strain": df.Form(strain * dx, form_compiler_parameters=parameters),
            "gravity": df.Form(gravity_work, form_compiler_parameters=parameters),
            "traction": df.Form(traction_work, form_compiler_parameters=parameters),
        }

        V = self.W.sub(0)
        zero = df.Constant((0.0, 0.0, 0.0))
        self.bcs = [df.DirichletBC(V, zero, markers, CLAMP),
                    df.DirichletBC(V.sub(0), df.Constant(0.0), markers, SYMMETRY_X),
                    df.DirichletBC(V.sub(1), df.Constant(0.0), markers, SYMMETRY_Y)]
        self.w.interpolate(df.Constant((0.0, 0.0, 0.0, self.p0)))

    def force_norm(self):
        """Norm of the external force vector at load factor 1 (constrained entries zero)."""
        f = df.assemble(self.force)
        for bc in self.bcs:
            bc.apply(f)
        return f.norm("l2")

    def energy(self):
        """Pi and its parts at the current load factor (parts as buckle reports them)."""
        e = {k: df.assemble(f) for k, f in self.energy_forms.items()}
        load = float(self.load)
        parts = {"strain_energy": e["strain"], "gravity_potential": -load * e["gravity"],
                 "traction_potential": -load * e["traction"]}
        parts["energy"] = sum(parts.values())
        return parts

    def deflections(self):
        """(u_z at the mid-surface point on the axis, the u_z of largest magnitude)."""
        comm = self.mesh.mpi_comm()
        point = df.Point(0.0, 0.0, 0.5)
        tree = self.mesh.bounding_box_tree()
        value = math.inf
        if tree.compute_first_entity_collision(point) < self.mesh.num_cells():
            value = self.w(point)[2]
        central = df.MPI.min(comm, value)
        uz = self.w.split(deepcopy=True)[0].sub(2, deepcopy=True).vector()
        low, high = uz.min(), uz.max()
        return central, (low if -low >= high else high)


def newton(disc, solver, A, b, dx, force_norm, args, steps):
    """Newton's method with the full step at the current load; appends each iteration's
    timings to @p steps. Returns (converged, iterations, final residual)."""
    comm = disc.mesh.mpi_comm()
    tolerance = max(args.atol, args.rtol * float(disc.load) * force_norm)
    first = None
    for iteration in range(args.max_iterations + 1):
        start = time.perf_counter()
        df.assemble(disc.residual, tensor=b)
        for bc in disc.bcs:
            bc.apply(b)
        residual = b.norm("l2")
        residual_seconds = time.perf_counter() - start
        if first is None:
            first = residual
        if not math.isfinite(residual) or residual > 1e4 * max(first, tolerance):
            log(comm, f"      diverging: |R| {residual:.3e}")
            return False, iteration, residual
        if residual <= tolerance:
            return True, iteration, residual
        if iteration == args.max_iterations:
            break
        df.assemble(disc.jacobian, tensor=A)
        for bc in disc.bcs:
            bc.apply(A)
        assembly = time.perf_counter() - start
        solver.solve(A, dx, b)
        disc.w.vector().axpy(-1.0, dx)
        seconds = time.perf_counter() - start
        steps.append({"load": float(disc.load), "iteration": iteration + 1,
                      "residual": residual, "assembly_seconds": assembly,
                      "residual_seconds": residual_seconds,
                      "solve_seconds": seconds - assembly, "seconds": seconds})
        log(comm, f"      Newton {iteration + 1:3d}  |R| {residual:.3e}  {seconds:.2f} s "
                  f"(assembly {assembly:.2f}, solve {seconds - assembly:.2f})")
    return False, args.max_iterations, residual


def solve_path(disc, args):
    """The continuation over --loads; (load path entries, Newton steps)."""
    comm = disc.mesh.mpi_comm()
    solver = df.PETScLUSolver(comm, "mumps")
    A, b, dx = df.PETScMatrix(comm), df.PETScVector(comm), df.PETScVector(comm)
    force_norm = disc.force_norm()
    path, steps = [], []
    converged_state = disc.w.vector().copy()
    last = 0.0
    todo = list(args.loads)
    while todo:
        load = todo[0]
        disc.load.assign(load)
        log(comm, f"  load step {len(path) + 1:3d}: load factor {load:.4e}")
        start = time.perf_counter()
        ok, iterations, residual = newton(disc, solver, A, b, dx, force_norm, args, steps)
        path.append({"load": load, "converged": ok, "newton_iterations": iterations,
                     "residual": residual, "seconds": time.perf_counter() - start})
        if ok:
            todo.pop(0)
            last = load
            converged_state = disc.w.vector().copy()
            continue
        disc.w.vector().set_local(converged_state.get_local())
        disc.w.vector().apply("insert")
        retry = math.sqrt(last * load) if last > 0 else 0.1 * load
        if sum(1 for x in path if not x["converged"]) > args.max_retries:
            log(comm, f"  load step failed at {load:.4e}; giving up")
            disc.load.assign(last)
            break
        log(comm, f"    failed; retrying from {last:.4e} with {retry:.4e}")
        todo.insert(0, retry)
    return path, steps


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--json", help="write the results here (rank 0)")
    for key, value in DEFAULTS.items():
        parser.add_argument("--" + key.replace("_", "-"), type=type(value), default=value)
    parser.add_argument("--quadrature-degree", type=int, default=4)
    parser.add_argument("--loads", type=float, nargs="+", default=LOADS,
                        help="the load factors of the continuation, increasing, ending at 1")
    parser.add_argument("--max-iterations", type=int, default=30)
    parser.add_argument("--max-retries", type=int, default=10,
                        help="failed load steps allowed in all")
    parser.add_argument("--atol", type=float, default=1e-10)
    parser.add_argument("--rtol", type=float, default=1e-8)
    parser.add_argument("--mesh-only", action="store_true",
                        help="build the mesh and the spaces, print the DoFs and stop")
    args = parser.parse_args()
    wall_start = time.perf_counter()
    df.set_log_level(df.LogLevel.WARNING)
    comm = df.MPI.comm_world
    ranks = df.MPI.size(comm)
    s0 = args.kappa * args.tau_n / args.tau_t if args.tau_t > 0 else 0.0

    log(comm, f"fenics_disc: dolfin {df.__version__} on {ranks} MPI rank(s)")
    log(comm, f"  loads: tau_n = {args.tau_n}, tau_t = {args.tau_t}, kappa = {args.kappa}, "
              f"s0 = {s0:.6g}, rho_g = {args.gravity}; c1 = {args.c1}, c2 = {args.c2}")
    start = time.perf_counter()
    mesh = build_mesh(comm, args, s0)
    markers = facet_markers(mesh, args, s0)
    mesh_seconds = time.perf_counter() - start
    start = time.perf_counter()
    disc = Disc(mesh, markers, args)
    setup_seconds = time.perf_counter() - start
    n_p = disc.W.sub(1).dim()
    dofs = disc.W.dim()
    cells = df.MPI.sum(comm, mesh.num_cells())
    log(comm, f"  mesh: {int(cells)} tetrahedra, {mesh.num_entities_global(0)} vertices, "
              f"{args.refinements} refinement(s), {args.layers * 2 ** args.refinements} "
              f"layer(s) ({mesh_seconds:.2f} s)")
    log(comm, f"  P2-P1: {dofs} DoFs ({dofs - n_p} u + {n_p} p); forms ready in "
              f"{setup_seconds:.2f} s")
    result = {"ranks": ranks, "dolfin": df.__version__, "dofs": dofs, "dofs_u": dofs - n_p,
              "dofs_p": n_p, "cells": int(cells), "arguments": vars(args)}
    if args.mesh_only:
        if args.json and df.MPI.rank(comm) == 0:
            with open(args.json, "w") as f:
                json.dump(result, f, indent=1)
        return

    log(comm, "Load path (full Newton steps, MUMPS):")
    path, steps = solve_path(disc, args)
    energy = disc.energy()
    central, largest = disc.deflections()
    wall = time.perf_counter() - wall_start
    memory = df.MPI.max(comm, resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0)
    reached = path[-1]["converged"] and path[-1]["load"] == args.loads[-1]
    n_newton = len(steps)
    mean = sum(s["seconds"] for s in steps) / n_newton if n_newton else None
    result.update(energy)
    result.update({
        "completed": reached, "load": float(disc.load), "central_deflection": central,
        "max_deflection": largest, "newton_iterations": n_newton,
        "load_steps": sum(1 for x in path if x["converged"]), "load_path": path,
        "newton_steps": steps, "mean_newton_seconds": mean,
        "mean_assembly_seconds": (sum(s["assembly_seconds"] for s in steps) / n_newton
                                  if n_newton else None),
        "mean_solve_seconds": (sum(s["solve_seconds"] for s in steps) / n_newton
                               if n_newton else None),
        "mesh_seconds": mesh_seconds, "setup_seconds": setup_seconds, "wall_time": wall,
        "peak_memory_per_rank_mib": memory,
    })
    log(comm, "Results:" + ("" if reached else f"  (NOT at full load: {float(disc.load):g})"))
    log(comm, f"  energy Pi               = {energy['energy']:.10g}")
    log(comm, f"    strain energy         = {energy['strain_energy']:.10g}")
    log(comm, f"    gravity potential     = {energy['gravity_potential']:.10g}")
    log(comm, f"    traction potential    = {energy['traction_potential']:.10g}")
    log(comm, f"  central deflection      = {central:.10g}")
    log(comm, f"  max deflection          = {largest:.10g}")
    log(comm, f"  load steps              = {result['load_steps']} "
              f"({len(path) - result['load_steps']} failed)")
    log(comm, f"  Newton iterations       = {n_newton}")
    if n_newton:
        log(comm, f"  mean Newton iteration   = {mean:.3f} s (assembly "
                  f"{result['mean_assembly_seconds']:.3f}, solve "
                  f"{result['mean_solve_seconds']:.3f})")
    log(comm, f"  DoFs                    = {dofs}")
    log(comm, f"  peak memory per rank    = {memory:.0f} MiB")
    log(comm, f"  wall time               = {wall:.2f} s")
    if args.json and df.MPI.rank(comm) == 0:
        os.makedirs(os.path.dirname(os.path.abspath(args.json)), exist_ok=True)
        with open(args.json, "w") as f:
            json.dump(result, f, indent=1)


if __name__ == "__main__":
    main()
