// SPDX-License-Identifier: LGPL-2.1-or-later
#include <buckle/core/parameter_tools.h>
#include <buckle/solvers/linear_solver.h>

#include <deal.II/base/timer.h>
#include <deal.II/base/utilities.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/solver_gmres.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>

namespace buckle
{
  using namespace dealii;

  /** The defaults: those the entries declare. */
  LinearSolver::Parameters::Parameters()
  {
    ParameterTools::take_defaults(*this);
  }

  void
  LinearSolver::Parameters::add_parameters(ParameterHandler &prm)
  {
    ParameterTools::Section section(prm, "Linear solver");
    section.add("Type",
                type,
                "automatic",
                Patterns::Selection("automatic|direct|iterative|matrix-free"),
                "'direct': sparse LU of the whole Jacobian (robust, memory grows "
                "fast); 'iterative': FGMRES with a block preconditioner (AMG with "
                "rigid-body and plate-bending modes on the displacement block, "
                "pressure mass matrix for the Schur complement). 'matrix-free': "
                "FGMRES on the Jacobian's product without a matrix (sum "
                "factorisation), the block preconditioner with one geometric "
                "multigrid V-cycle for the displacement block; no Jacobian is "
                "assembled (the memory of the matrix and its AMG saved), for "
                "polynomial degree 2 on quarter, half or full domains or sectors "
                "pi/2, Trilinos back end only; where FGMRES needs more than "
                "'Automatic iteration limit' iterations, the direct solver for the "
                "rest of the mesh. 'automatic': "
                "chosen for each mesh, the direct solver where the mesh has one "
                "element layer through the sheet's thickness (there FGMRES needs "
                "many times the iterations) or fewer DoFs than 'Automatic "
                "crossover', elsewhere the matrix-free one where it can run (else "
                "the iterative one); and if FGMRES then fails "
                "to converge within 'Automatic iteration limit' (or its "
                "preconditioner cannot be built), the direct solver from that "
                "Newton step on, for the rest of that mesh. The log names the "
                "choice and its reason for each mesh, and any switch.");
    section.add("Automatic crossover",
                automatic_crossover,
                "80000",
                Patterns::Integer(0),
                "'Type' = automatic: meshes with fewer DoFs than this get the "
                "direct solver (a factorisation costs less than building the AMG "
                "or the multigrid there).");
    section.add("Automatic iteration limit",
                automatic_iteration_limit,
                "150",
                Patterns::Integer(1),
                "'Type' = automatic, where it chose FGMRES, and 'Type' "
                "= matrix-free: a Newton "
                "step's FGMRES stops after this many iterations (or 'Maximum "
                "iterations' if fewer) and the direct solver takes over for the rest "
                "of the mesh. On stable states of the sheets FGMRES needs 15-60; on "
                "an unstable state (an indefinite displacement block, which the AMG "
                "does not approximate) it can need hundreds, growing from step to "
                "step, where a factorisation costs a few of them.");
    section.add("Direct solver",
                direct_solver,
                "MUMPS LDL^T",
                Patterns::Selection("MUMPS LDL^T|Amesos_Mumps|Amesos_Klu|Amesos_Lapack"),
                "The direct solver of the Trilinos back end: 'MUMPS LDL^T' copies the "
                "(symmetric) Jacobian into PETSc and factorises it by MUMPS's LDL^T, "
                "about half the work and memory of an LU factorisation; the Amesos "
                "packages factorise it by LU. The PETSc back end always uses MUMPS's "
                "LDL^T.");
    section.add("MUMPS ordering",
                mumps_ordering,
                "metis",
                Patterns::Selection("auto|metis|scotch|amd|pord"),
                "Fill-reducing ordering of MUMPS (its ICNTL(7)), in both back ends; "
                "the other Amesos solvers ignore it.");
    section.add("Direct solver on coarse meshes",
                direct_on_coarse_meshes,
                "true",
                Patterns::Bool(),
                "With nested iteration and 'Type' = iterative or matrix-free, follow "
                "the load path "
                "on the coarse mesh with the direct solver (the flat, thin sheet is "
                "too ill-conditioned for the iterative solver there); 'Type' applies "
                "on the finer meshes. 'automatic' chooses on every mesh itself.");
    section.add("Relative tolerance",
                relative_tolerance,
                "1e-3",
                Patterns::Double(0.0, 1.0),
                "Iterative solver: stop when the residual has dropped by this factor "
                "(an inexact Newton step; Newton's own tolerance decides convergence). "
                "With 'Newton/Adaptive linear tolerance' the step predicted to be "
                "the last of a Newton solve is solved tighter.");
    section.add("Maximum iterations",
                max_iterations,
                "1000",
                Patterns::Integer(1),
                "Iterative solver: iteration limit per Newton step.");
    section.add("Krylov restart",
                krylov_restart,
                "200",
                Patterns::Integer(1),
                "Iterative solver: FGMRES restart length.");
    add_amg_parameters(section);
    add_diagnostic_parameters(section);
    add_multigrid_parameters(section);
  }

  void
  LinearSolver::Parameters::add_multigrid_parameters(ParameterTools::Section &section)
  {
    section.add("Automatic matrix-free",
                automatic_matrix_free,
                "true",
                Patterns::Bool(),
                "'Type' = automatic, above 'Automatic crossover' on meshes of two "
                "or more element layers: true takes the matrix-free solver where it "
                "can run (polynomial degree 2, a refined mesh, coordinate-aligned "
                "mirror planes, Trilinos) and the iterative one elsewhere; false "
                "always the iterative one.");
    section.add("Multigrid smoother",
                multigrid_smoother,
                "column Jacobi",
                Patterns::Selection("column Jacobi|point Jacobi"),
                "'Type' = matrix-free: what the Chebyshev smoother on each level of "
                "the displacement multigrid is built around. 'column Jacobi': the "
                "level operator's blocks of the DoFs that share a point of the "
                "mid-plane (every node through the thickness, all three "
                "components), inverted exactly: the strong couplings through a thin "
                "sheet's flat elements solved in one step. 'point Jacobi': its "
                "diagonal (no blocks to store, about three times the iterations on "
                "flat elements).");
    section.add("Multigrid smoother degree",
                multigrid_smoother_degree,
                "4",
                Patterns::Integer(1),
                "'Type' = matrix-free: the degree of the Chebyshev polynomial that "
                "smooths on each level of the displacement multigrid, before and "
                "after the coarse-grid correction: the number "
                "of operator products per smoothing step. Higher: fewer FGMRES "
                "iterations, each dearer.");
    section.add("Multigrid smoothing range",
                multigrid_smoothing_range,
                "15",
                Patterns::Double(1.0),
                "'Type' = matrix-free: the Chebyshev smoother damps the eigenvalues "
                "of the preconditioned level operator in [lambda_max / this, "
                "lambda_max] (lambda_max estimated by CG on each level); the rest is "
                "left to the coarser levels.");
  }

  void
  LinearSolver::Parameters::add_diagnostic_parameters(ParameterTools::Section &section)
  {
    section.add("Displacement block solve",
                displacement_block_solve,
                "AMG cycle",
                Patterns::Selection("AMG cycle|inner CG"),
                "Iterative solver: how the block preconditioner applies the inverse "
                "of the displacement block A. 'AMG cycle': one cycle of the AMG. "
                "'inner CG': CG preconditioned by the AMG, to a relative 1e-8, i.e. "
                "the exact inverse: many times slower, for diagnosing where FGMRES's "
                "iterations come from (doc/findings/solver-diagnosis.md).");
    section.add("Schur complement",
                schur_complement,
                "pressure mass",
                Patterns::Selection("pressure mass|exact"),
                "Iterative solver: how the block preconditioner applies the inverse "
                "of the Schur complement S = -B A^-1 B^T. 'pressure mass': -mu M_p^-1 "
                "(an inner CG on the pressure mass matrix). 'exact': S itself, by an "
                "inner FGMRES to a relative 1e-8 (preconditioned by the pressure "
                "mass) whose every iteration solves A by CG and the AMG to 1e-10: "
                "the block preconditioner's ideal, for diagnosis only (one to two "
                "orders of magnitude slower).");
  }

  void
  LinearSolver::Parameters::add_amg_parameters(ParameterTools::Section &section)
  {
    section.add("AMG smoother",
                smoother,
                "Chebyshev",
                Patterns::Selection("Chebyshev|symmetric Gauss-Seidel"),
                "Iterative solver: the smoother on every AMG level but the coarsest. "
                "'Chebyshev': a polynomial in the point-Jacobi scaled operator, the "
                "cheapest per iteration. 'symmetric Gauss-Seidel': forward and "
                "backward sweeps over each rank's rows (ML's; PETSc's SOR with local "
                "symmetric sweeps). ML's Chebyshev takes the operator's largest "
                "eigenvalue from the estimate that also damps its prolongators, and "
                "on some sheets with several element layers it then needs many more "
                "iterations than Gauss-Seidel, while on the paper's disc each "
                "Gauss-Seidel iteration costs about three times as much and a Newton "
                "step takes longer (measurements: doc/findings/disc-solvers.md).");
    section.add("AMG smoother sweeps",
                smoother_sweeps,
                "2",
                Patterns::Integer(1),
                "Iterative solver: smoother sweeps per AMG level, before and after "
                "the coarse correction (symmetric Gauss-Seidel: forward-backward "
                "sweep pairs; Chebyshev: the polynomial's degree in ML, PETSc's "
                "Chebyshev iterations).");
    section.add("AMG aggregation threshold",
                aggregation_threshold,
                "1e-4",
                Patterns::Double(0.0, 1.0),
                "Iterative solver: the AMG's threshold for dropping weak couplings "
                "when aggregating (ML's 'aggregation: threshold', or GAMG's "
                "threshold).");
    section.add("AMG reuse factor",
                amg_reuse_factor,
                "3",
                Patterns::Double(0.0, 100.0),
                "Iterative solver: for a new Jacobian on the same mesh, keep the AMG "
                "hierarchy built for an earlier one while the last FGMRES solve "
                "converged within this factor times the iterations it took right "
                "after the hierarchy was built (at least 10); otherwise build it "
                "anew. Newton's Jacobians change little from step to step, and "
                "building the hierarchy costs more than the solve. 0: build it for "
                "every Jacobian. The log's linear iterations of a step count both "
                "solves when the kept hierarchy was given up (the second goes on "
                "from the first one's iterate).");
    section.add("AMG bending modes",
                bending_modes,
                "true",
                Patterns::Bool(),
                "Iterative solver: add the three constant-curvature bending modes "
                "of the sheet (about the mid-plane of the mesh's thickness) to the six "
                "rigid-body modes of the AMG's near-null space. Thin sheets bend far "
                "more easily than they stretch; without these modes the coarse "
                "levels cannot represent bending and FGMRES needs ~10x more "
                "iterations (both back ends).");
    section.add("AMG coordinate aggregation threshold",
                coordinate_aggregation,
                "0.02",
                Patterns::Double(0.0, 1.0),
                "Iterative solver, with ML (either back end): aggregate the AMG's nodes on "
                "the graph of the distance Laplacian of their coordinates (ML's "
                "'aggregation: aux'), dropping couplings weaker than this fraction, "
                "so that on the flat elements of a thin sheet nodes are aggregated "
                "through the thickness first; 0: aggregate on the matrix graph, "
                "whose Q2 couplings make aggregates of ~60 nodes and a two-level "
                "method. GAMG ignores it.");
    section.add("AMG column aggregation",
                column_aggregation,
                "true",
                Patterns::Bool(),
                "Iterative solver, with ML: the AMG's first coarsening makes each "
                "through-thickness column of nodes (the nodes that share their "
                "in-plane position) one aggregate, for two or more Q2 element layers "
                "(one layer's 3 nodes hold no more unknowns than the 9 modes); the "
                "coarser levels aggregate as 'AMG coordinate aggregation threshold' "
                "says. ML's own aggregation takes only a node's neighbours, which is "
                "a whole column for one or two Q2 layers but two or more aggregates "
                "per column for more layers, and then FGMRES needs several times the "
                "iterations. Trilinos: through ML's user aggregation; PETSc (PCML "
                "cannot take user aggregates): a two-level PCMG whose first level "
                "this program builds (unsmoothed column prolongator, the smoother of "
                "'AMG smoother' on the fine level), with ML on the coarse operator.");
    section.add("PETSc AMG",
                petsc_amg,
                "ML",
                Patterns::Selection("ML|GAMG"),
                "Iterative solver, PETSc back end: the AMG of the displacement "
                "block. 'ML': Trilinos ML through PETSc (PCML; PETSc must be built "
                "with it, as Debian's is), set up as in the Trilinos back end with "
                "the coordinate aggregation. 'GAMG': PETSc's own smoothed "
                "aggregation, which aggregates on the matrix graph only; on thin "
                "sheets it needs 5-25x the FGMRES iterations of ML. The Trilinos "
                "back end ignores it.");
  }


  int
  LinearSolver::Parameters::mumps_icntl_7() const
  {
    const std::map<std::string, int> ordering = {
      {"auto", 7}, {"metis", 5}, {"scotch", 3}, {"amd", 0}, {"pord", 4}};
    return ordering.at(mumps_ordering);
  }

  LinearSolver::Parameters::Choice
  LinearSolver::Parameters::choose(const types::global_dof_index n_dofs,
                                   const unsigned int            layers,
                                   const bool                    matrix_free_possible) const
  {
    Choice choice{*this, ""};
    if (type != "automatic")
      {
        choice.reason = "as 'Linear solver/Type' says";
        if (is_matrix_free())
          {
            choice.parameters.fall_back_to_direct = true;
            choice.reason += "; the direct solver if FGMRES needs more than " +
                             std::to_string(choice.parameters.iteration_limit()) + " iterations";
          }
        return choice;
      }
    if (layers == 1)
      {
        choice.parameters.type = "direct";
        choice.reason          = "one element layer through the thickness";
      }
    else if (n_dofs < automatic_crossover)
      {
        choice.parameters.type = "direct";
        choice.reason          = std::to_string(n_dofs) + " DoFs, below 'Automatic crossover' (" +
                        std::to_string(automatic_crossover) + ")";
      }
    else
      {
        // The diagnostic entries are the iterative solver's.
        const bool matrix_free = automatic_matrix_free && matrix_free_possible &&
                                 displacement_block_solve == "AMG cycle" &&
                                 schur_complement == "pressure mass";
        choice.parameters.type                = matrix_free ? "matrix-free" : "iterative";
        choice.parameters.fall_back_to_direct = true;
        choice.reason                         = std::to_string(n_dofs) + " DoFs" +
                        (layers > 0 ? ", " + std::to_string(layers) + " element layers" : "") +
                        "; the direct solver if FGMRES needs more than " +
                        std::to_string(choice.parameters.iteration_limit()) + " iterations";
      }
    return choice;
  }

  LinearSolver::LinearSolver(const Parameters   &parameters,
                             Problem            &problem,
                             const MooneyRivlin &material)
    : parameters(parameters)
    , problem(problem)
    , material(material)
    , shear_modulus(material.shear_modulus())
    , relative_tolerance(parameters.relative_tolerance)
  {
    AssertThrow(parameters.type == "direct" || parameters.type == "iterative" ||
                  parameters.is_matrix_free(),
                ExcMessage("LinearSolver needs 'direct', 'iterative' or 'matrix-free': "
                           "choose() first"));
  }

  LinearSolver::~LinearSolver() = default;

  void
  LinearSolver::reset()
  {
    back_end.reset();
    mass_jacobi.reset();
    multigrid.reset();
    matrix_free_jacobian.reset();
    linearisation_state = BlockVector();
  }

  void
  LinearSolver::set_state(const BlockVector &ghosted_state)
  {
    if (parameters.is_matrix_free())
      linearisation_state = ghosted_state;
  }

  void
  LinearSolver::prepare_matrix_free()
  {
    AssertThrow(linearisation_state.n_blocks() > 0,
                ExcMessage("'matrix-free' needs set_state() before prepare()"));
    if (!matrix_free_jacobian)
      {
        matrix_free_jacobian =
          std::make_unique<MatrixFreeJacobian>(problem,
                                               material,
                                               MatrixFreeJacobian::TangentStorage::recomputed);
        matrix_free_jacobian->reinit();
        DisplacementMultigrid::Parameters mg;
        mg.relaxation      = parameters.multigrid_smoother == "point Jacobi" ?
                               DisplacementMultigrid::Relaxation::point_jacobi :
                               DisplacementMultigrid::Relaxation::column_jacobi;
        mg.smoother_degree = parameters.multigrid_smoother_degree;
        mg.smoothing_range = parameters.multigrid_smoothing_range;
        multigrid =
          std::make_unique<DisplacementMultigrid>(problem, material, *matrix_free_jacobian, mg);
        multigrid->reinit();
      }
    matrix_free_jacobian->set_state(linearisation_state);
    multigrid->set_state(linearisation_state);
  }

  LinearSolver::NearNullSpace
  LinearSolver::near_null_space() const
  {
    const IndexSet &owned   = problem.owned_partitioning[Problem::u_block];
    const auto      n_owned = owned.n_elements();

    std::map<types::global_dof_index, Point<3>> support;
    DoFTools::map_dofs_to_support_points(problem.mapping, problem.dof_handler, support);

    // the mid-plane: half way through the sheet's thickness
    double z_min = std::numeric_limits<double>::max(), z_max = -z_min;
    for (const auto &[i, X] : support)
      {
        z_min = std::min(z_min, X[2]);
        z_max = std::max(z_max, X[2]);
      }
    z_min                 = Utilities::MPI::min(z_min, problem.comm);
    z_max                 = Utilities::MPI::max(z_max, problem.comm);
    const double z_middle = 0.5 * (z_min + z_max);

    NearNullSpace space;
    space.dimension = parameters.bending_modes ? 9 : 6;
    space.modes.assign(space.dimension * n_owned, 0.0);
    for (auto &c : space.node_coordinates)
      c.resize(n_owned / 3);
    for (unsigned int d = 0; d < 3; ++d)
      {
        ComponentMask mask(4, false);
        mask.set(d, true);
        const IndexSet dofs = DoFTools::extract_dofs(problem.dof_handler, mask);
        for (const auto i : dofs)
          {
            Assert(owned.is_element(i), ExcInternalError());
            const auto      local = owned.index_within_set(i);
            const Point<3> &X     = support.at(i);
            // Q2: the three components of each node are consecutive (ML's
            // 'PDE equations'); inside edges and faces of Q3 and Q4 they are not.
            if (local % 3 == d)
              space.node_coordinates[d][local / 3] = X[d];
            else
              space.node_by_node = false;

            space.modes[d * n_owned + local] = 1.0;
            // rotations about x, y, z: omega x X
            const double rotation[3][3] = {{0, -X[2], X[1]}, {X[2], 0, -X[0]}, {-X[1], X[0], 0}};
            for (unsigned int r = 0; r < 3; ++r)
              space.modes[(3 + r) * n_owned + local] = rotation[r][d];
            if (parameters.bending_modes)
              {
                const double x = X[0], y = X[1], z = X[2] - z_middle;
                const double bending[3][3] = {{-z * x, 0, 0.5 * x * x},
                                              {-z * y, -z * x, x * y},
                                              {0, -z * y, 0.5 * y * y}};
                for (unsigned int r = 0; r < 3; ++r)
                  space.modes[(6 + r) * n_owned + local] = bending[r][d];
              }
          }
      }
    space.node_by_node = Utilities::MPI::min(space.node_by_node ? 1 : 0, problem.comm) == 1;

    // Columns: nodes with the same (x, y), to a tolerance far below any
    // in-plane node distance.
    if (space.node_by_node)
      {
        const double                         tolerance = 1e-6 * (z_max - z_min);
        std::map<std::pair<long, long>, int> column_of;
        space.node_column.assign(n_owned / 3, -1);
        int free_nodes = 0;
        for (unsigned int k = 0; k < n_owned / 3; ++k)
          {
            bool free = false;
            for (unsigned int d = 0; d < 3; ++d)
              free = free || !problem.constraints.is_constrained(owned.nth_index_in_set(3 * k + d));
            if (!free)
              continue;
            ++free_nodes;
            const std::pair<long, long> key(std::lround(space.node_coordinates[0][k] / tolerance),
                                            std::lround(space.node_coordinates[1][k] / tolerance));
            const auto [it, is_new] = column_of.emplace(key, space.n_columns);
            if (is_new)
              ++space.n_columns;
            space.node_column[k] = it->second;
          }
        // One Q2 layer (3 nodes, 9 unknowns) with the 9 modes would not coarsen.
        space.columns_coarsen =
          Utilities::MPI::sum(static_cast<int>(space.dimension) * space.n_columns, problem.comm) <
          3 * Utilities::MPI::sum(free_nodes, problem.comm);
      }
    return space;
  }

  void
  LinearSolver::prepare()
  {
    Timer timer;
    if (parameters.is_direct())
      {
        prepare_direct();
        setup_seconds_total += timer.wall_time();
        return;
      }
    if (parameters.is_matrix_free())
      {
        prepare_matrix_free();
        amg_is_fresh = true; // the multigrid is for this state
      }
    else
      {
        // Keep the hierarchy of an earlier Jacobian while it still works (see
        // solve()).
        const bool reuse = back_end && parameters.amg_reuse_factor > 0 && last_solve_converged;
        if (!reuse)
          prepare_amg();
        amg_is_fresh = !reuse;
      }
    setup_seconds_total += timer.wall_time();
    // The matrix-free solver's pressure mass can be rebuilt on the same mesh
    // (ElasticitySystem::assemble_jacobian_matrix()).
    if (!mass_jacobi || parameters.is_matrix_free())
      {
        mass_jacobi = std::make_unique<LA::MPI::PreconditionJacobi>();
        mass_jacobi->initialize(problem.pressure_mass.block(1, 1));
      }
  }

  namespace
  {
    /** A function as an operator with vmult(), for deal.II's solvers. */
    struct OperatorFunction
    {
      std::function<void(LA::MPI::Vector &, const LA::MPI::Vector &)> apply;

      void
      vmult(LA::MPI::Vector &dst, const LA::MPI::Vector &src) const
      {
        apply(dst, src);
      }
    };

    /**
     * Upper block-triangular preconditioner [[A, B^T], [0, S]]^{-1}: A^{-1}
     * one AMG cycle (or, 'Displacement block solve' = inner CG, CG with it to
     * 1e-8) and S^{-1} ~ -mu M_p^{-1} (inner CG on M_p; or, 'Schur
     * complement' = exact, S = -B A^{-1} B^T itself by an inner FGMRES).
     */
    class BlockPreconditioner
    {
    public:
      using AMG = std::function<void(LA::MPI::Vector &, const LA::MPI::Vector &)>;

      /**
       * @p amg applies A^{-1} approximately; @p coupling, B^T (empty: the
       * Jacobian's block (0, 1)). The exact modes need the assembled @p jacobian.
       */
      BlockPreconditioner(const LinearSolver::Parameters    &parameters,
                          const LA::MPI::BlockSparseMatrix  &jacobian,
                          const LA::MPI::SparseMatrix       &mass,
                          const AMG                         &amg,
                          const LA::MPI::PreconditionJacobi &mass_jacobi,
                          const double                       shear_modulus,
                          const AMG                         &coupling = AMG())
        : exact_displacement_block(parameters.displacement_block_solve == "inner CG" &&
                                   !parameters.is_matrix_free())
        , exact_schur_complement(parameters.schur_complement == "exact" &&
                                 !parameters.is_matrix_free())
        , jacobian(jacobian)
        , mass(mass)
        , amg(amg)
        , coupling(coupling)
        , mass_jacobi(mass_jacobi)
        , shear_modulus(shear_modulus)
      {}

      void
      vmult(BlockVector &dst, const BlockVector &src) const
      {
        if (exact_schur_complement)
          solve_schur_complement(dst.block(1), src.block(1), src.block(0));
        else
          solve_scaled_mass(dst.block(1), src.block(1));
        // displacement: A y_u = r_u - B^T y_p
        LA::MPI::Vector rhs(src.block(0));
        LA::MPI::Vector tmp(src.block(0));
        if (coupling)
          coupling(tmp, dst.block(1));
        else
          jacobian.block(0, 1).vmult(tmp, dst.block(1));
        rhs -= tmp;
        if (exact_displacement_block)
          solve_displacement_block(dst.block(0), rhs, 1e-8);
        else
          amg(dst.block(0), rhs);
      }

    private:
      /** S y = r with S ~ -M_p / mu. */
      void
      solve_scaled_mass(LA::MPI::Vector &y, const LA::MPI::Vector &r) const
      {
        SolverControl             control(200, 1e-3 * r.l2_norm());
        SolverCG<LA::MPI::Vector> cg(control);
        y = 0;
        try
          {
            cg.solve(mass, y, r, mass_jacobi);
          }
        catch (const SolverControl::NoConvergence &)
          {}
        y *= -shear_modulus;
      }

      /** A y = r by CG with the AMG, to @p relative. */
      void
      solve_displacement_block(LA::MPI::Vector       &y,
                               const LA::MPI::Vector &r,
                               const double           relative) const
      {
        SolverControl             control(2000, relative * r.l2_norm());
        SolverCG<LA::MPI::Vector> cg(control);
        const OperatorFunction    preconditioner{amg};
        y = 0;
        cg.solve(jacobian.block(0, 0), y, r, preconditioner);
      }

      /**
       * S y = r with the exact S = -B A^{-1} B^T (B the Jacobian's block
       * (1, 0)); @p displacement gives the layout of the u block.
       */
      void
      solve_schur_complement(LA::MPI::Vector       &y,
                             const LA::MPI::Vector &r,
                             const LA::MPI::Vector &displacement) const
      {
        LA::MPI::Vector        u(displacement);
        LA::MPI::Vector        z(displacement);
        const OperatorFunction negative_schur{[&](LA::MPI::Vector &out, const LA::MPI::Vector &in) {
          jacobian.block(0, 1).vmult(u, in);
          solve_displacement_block(z, u, 1e-10);
          jacobian.block(1, 0).vmult(out, z);
        }};
        const OperatorFunction scaled_mass{[&](LA::MPI::Vector &out, const LA::MPI::Vector &in) {
          solve_scaled_mass(out, in);
          out *= -1.0;
        }};
        SolverControl          control(500, 1e-8 * r.l2_norm());
        SolverFGMRES<LA::MPI::Vector> fgmres(control);
        y = 0;
        fgmres.solve(negative_schur, y, r, scaled_mass);
        y *= -1.0;
      }

      const bool                         exact_displacement_block;
      const bool                         exact_schur_complement;
      const LA::MPI::BlockSparseMatrix  &jacobian;
      const LA::MPI::SparseMatrix       &mass;
      const AMG                         &amg;
      const AMG                          coupling;
      const LA::MPI::PreconditionJacobi &mass_jacobi;
      const double                       shear_modulus;
    };
  } // namespace

  unsigned int
  LinearSolver::solve(const BlockVector &b, BlockVector &x)
  {
    if (parameters.is_direct())
      {
        solve_direct(b, x);
        problem.constraints.distribute(x);
        return 1;
      }

    const double                   target = relative_tolerance * b.l2_norm();
    const bool                     mf     = parameters.is_matrix_free();
    const BlockPreconditioner::AMG amg    = [this, mf](LA::MPI::Vector       &dst,
                                                    const LA::MPI::Vector &src) {
      if (mf)
        multigrid->vmult(dst, src);
      else
        apply_amg(dst, src);
    };
    const BlockPreconditioner::AMG coupling =
      mf ? BlockPreconditioner::AMG([this](LA::MPI::Vector &dst, const LA::MPI::Vector &src) {
        matrix_free_jacobian->vmult_pressure_coupling(dst, src);
      }) :
           BlockPreconditioner::AMG();
    const BlockPreconditioner preconditioner(parameters,
                                             problem.block_jacobian,
                                             problem.pressure_mass.block(1, 1),
                                             amg,
                                             *mass_jacobi,
                                             shear_modulus,
                                             coupling);
    // FGMRES with at most max_iterations, from the current x; whether it
    // converged (x is then the last iterate either way).
    unsigned int iterations = 0;
    x                       = 0;
    const auto fgmres       = [&](const unsigned int max_iterations) {
      SolverControl             control(max_iterations, target);
      SolverFGMRES<BlockVector> solver(
        control, SolverFGMRES<BlockVector>::AdditionalData(parameters.krylov_restart));
      bool converged = true;
      try
        {
          if (mf)
            solver.solve(*matrix_free_jacobian, x, b, preconditioner);
          else
            solver.solve(problem.block_jacobian, x, b, preconditioner);
        }
      catch (const SolverControl::NoConvergence &)
        {
          converged = false;
        }
      iterations += control.last_step();
      return converged;
    };

    bool converged = false;
    if (!amg_is_fresh)
      {
        // A kept hierarchy gets the iterations a fresh one needed, times the
        // reuse factor (and times the ratio of the digits asked for, when
        // the tolerance is now tighter); then it is built anew for this
        // Jacobian, and FGMRES goes on from where the kept one left x.
        const double digits = relative_tolerance < fresh_tolerance && fresh_tolerance < 1 ?
                                std::log(relative_tolerance) / std::log(fresh_tolerance) :
                                1.0;
        const double limit =
          std::max(1.0, parameters.amg_reuse_factor * digits * std::max(fresh_iterations, 10u));
        converged =
          fgmres(std::min(static_cast<unsigned int>(limit), parameters.iteration_limit()));
        if (!converged)
          {
            Timer timer;
            prepare_amg();
            amg_is_fresh = true;
            setup_seconds_total += timer.wall_time();
          }
      }
    if (!converged)
      {
        // Newton's line search judges an inexact direction. The reference
        // for keeping this hierarchy: its iterations, or where it went on from
        // a kept one's iterate, at least the reference of that one.
        const unsigned int before = iterations;
        if (!std::isfinite(x.l2_norm()))
          x = 0;
        converged        = fgmres(parameters.iteration_limit());
        fresh_iterations = std::max(iterations - before, before > 0 ? fresh_iterations : 0u);
        fresh_tolerance  = relative_tolerance;
      }
    last_solve_converged = converged;
    problem.constraints.distribute(x);
    return iterations;
  }
} // namespace buckle
