// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

#include <buckle/core/material.h>
#include <buckle/core/parameter_tools.h>
#include <buckle/fe/problem.h>
#include <buckle/solvers/displacement_multigrid.h>
#include <buckle/solvers/matrix_free_operator.h>

#include <deal.II/base/parameter_handler.h>

#include <algorithm>
#include <array>
#include <memory>
#include <string>
#include <vector>

namespace buckle
{
  /**
   * Solves the Newton systems J dx = b of one Problem: either a sparse direct
   * factorisation (MUMPS by default) of the Jacobian, or FGMRES with a block
   * upper-triangular preconditioner: one AMG V-cycle (its near-null space the
   * six rigid-body and three plate-bending modes) for the displacement block and
   * -mu M_p^{-1} for the Schur complement; or ('matrix-free') FGMRES on the
   * MatrixFreeJacobian, linearised by set_state(), with the same block
   * preconditioner around one DisplacementMultigrid V-cycle, no Jacobian
   * assembled. What is common to both back ends
   * is in linear_solver.cc; the direct solver and the AMG of each back end in
   * linear_solver_trilinos.cc (Amesos, ML) and linear_solver_petsc.cc
   * (MUMPS, ML through PCML or GAMG), of which CMake compiles the one it selected.
   */
  class LinearSolver
  {
  public:
    struct Parameters
    {
      Parameters();

      std::string  type;
      unsigned int automatic_crossover;
      unsigned int automatic_iteration_limit;
      bool         automatic_matrix_free;
      /** Set by choose(): on a failed FGMRES solve, switch to the direct solver. */
      bool         fall_back_to_direct = false;
      std::string  direct_solver;
      std::string  mumps_ordering;
      double       relative_tolerance;
      unsigned int max_iterations;
      unsigned int krylov_restart;
      std::string  smoother;
      unsigned int smoother_sweeps;
      double       aggregation_threshold;
      bool         bending_modes;
      double       amg_reuse_factor;
      double       coordinate_aggregation;
      bool         column_aggregation;
      std::string  petsc_amg;
      bool         direct_on_coarse_meshes;
      std::string  displacement_block_solve;
      std::string  schur_complement;
      std::string  multigrid_smoother;
      unsigned int multigrid_smoother_degree;
      double       multigrid_smoothing_range;
      /** Declare this component's entries, each bound to its member (ParameterTools::Section). */
      void
      add_parameters(dealii::ParameterHandler &prm);
      /** The entries of the iterative solver's algebraic multigrid (Trilinos ML, PETSc). */
      void
      add_amg_parameters(ParameterTools::Section &section);
      /** The entries that replace parts of the block preconditioner by exact solves. */
      void
      add_diagnostic_parameters(ParameterTools::Section &section);
      /** The entries of the matrix-free solver's geometric multigrid. */
      void
      add_multigrid_parameters(ParameterTools::Section &section);

      /**
       * The FGMRES iteration limit of a Newton step: 'Maximum iterations',
       * or with the direct solver to fall back to, 'Automatic iteration limit'
       * if lower.
       */
      unsigned int
      iteration_limit() const
      {
        return fall_back_to_direct ? std::min(max_iterations, automatic_iteration_limit) :
                                     max_iterations;
      }

      /** After choose(): whether the direct solver is the one. */
      bool
      is_direct() const
      {
        return type == "direct";
      }

      /** After choose(): whether the matrix-free FGMRES is the one (no Jacobian assembled). */
      bool
      is_matrix_free() const
      {
        return type == "matrix-free";
      }

      /** The solver for one mesh, and why: what choose() returns. */
      struct Choice;

      /**
       * The solver for a mesh with @p n_dofs DoFs and @p layers element
       * layers through the sheet's thickness (0: not a sheet). 'direct' and
       * 'iterative' are taken as they are, 'matrix-free' with the fall-back
       * to the direct solver; 'automatic' is the direct solver
       * on one element layer (where FGMRES with the AMG converges poorly) and
       * below 'Automatic crossover' DoFs, else the matrix-free solver where
       * @p matrix_free_possible (DisplacementMultigrid::supports()) and the
       * iterative one elsewhere, either with a fall-back to the direct one.
       */
      Choice
      choose(dealii::types::global_dof_index n_dofs,
             unsigned int                    layers,
             bool                            matrix_free_possible = false) const;

      /** MUMPS's ICNTL(7) for the 'MUMPS ordering'. */
      int
      mumps_icntl_7() const;

      /** The solver and the back end, for the log. */
      std::string
      description() const;
    };

    /**
     * Whether the last solve() converged (the direct solver always does, or
     * throws).
     */
    bool
    converged() const
    {
      return parameters.is_direct() || last_solve_converged;
    }

    /**
     * Whether the solver with @p parameters works on Problem's monolithic
     * Jacobian (else on its block Jacobian).
     */
    static bool
    uses_monolithic_jacobian(const Parameters &parameters);

    LinearSolver(const Parameters &parameters, Problem &problem, const MooneyRivlin &material);
    ~LinearSolver();

    /**
     * 'matrix-free': the state at which prepare() linearises the Jacobian's
     * product and the multigrid (where the Jacobian would otherwise be
     * assembled: an evaluation no solve follows costs nothing); prepare()
     * builds both on the current mesh first if reset() dropped them. Other
     * types: nothing.
     */
    void
    set_state(const BlockVector &ghosted_state);

    /**
     * Prepare for a new matrix (after assembly). For the iterative solver,
     * builds the AMG hierarchy, or keeps the one of an earlier Jacobian
     * ('AMG reuse factor': solve() builds it anew if FGMRES then needs
     * more than that factor times the iterations the hierarchy took when it
     * was built); for the direct solver, factorises.
     */
    void
    prepare();

    /** Solve J x = b with the last prepared Jacobian; returns iterations. */
    unsigned int
    solve(const BlockVector &b, BlockVector &x);

    /**
     * The relative tolerance of the iterative solves from now on (Newton's
     * forcing term); 'Relative tolerance' until set. The direct solver
     * ignores it.
     */
    void
    set_relative_tolerance(double relative)
    {
      relative_tolerance = relative;
    }

    /** Forget everything that depends on the mesh (call before it changes). */
    void
    reset();

    /**
     * Wall time of all AMG set-ups and numeric factorisations so far (the
     * PETSc back end's MUMPS factorises inside its first solve with a new
     * matrix, which counts as solve time).
     */
    double
    setup_seconds() const
    {
      return setup_seconds_total;
    }

  private:
    /**
     * The near-null space of the displacement block for the AMG, at the
     * locally owned displacement DoFs: mode k of owned row i (in the
     * displacement block's order) at modes[k * n_owned + i]. The six
     * translations and rotations, and with 'AMG bending modes' the three
     * constant-curvature bending modes of a sheet about its mid-plane,
     *   w = x^2/2, x y, y^2/2  with  u_x = -z' w_x, u_y = -z' w_y
     * (z' the height above the mid-plane): a thin sheet bends at an energy
     * (thickness / element size)^2 below that of stretching, which
     * aggregates made of rigid pieces cannot represent. Also the support
     * point of each owned node (every third row), for aggregation by
     * coordinates, valid if the displacement block is numbered node by node
     * (Q2; not Q3, Q4). And the through-thickness column of each owned
     * node: nodes of one column share their in-plane coordinates x, y (the
     * meshes are extruded flat sheets); columns are numbered from 0 on each
     * rank, and a node whose three components are all constrained is in
     * none (-1); whether the columns coarsen, i.e. hold more unknowns than
     * the near-null space has modes (on all ranks together).
     */
    struct NearNullSpace
    {
      unsigned int                       dimension    = 0;
      bool                               node_by_node = true;
      std::vector<double>                modes;
      std::array<std::vector<double>, 3> node_coordinates;
      std::vector<int>                   node_column;
      int                                n_columns       = 0;
      bool                               columns_coarsen = false;
    };
    NearNullSpace
    near_null_space() const;

    // Defined by the back end.
    struct BackEnd;
    struct BackEndDeleter
    {
      void
      operator()(BackEnd *back_end) const;
    };
    void
    prepare_direct();
    /** 'matrix-free': build (if reset) and linearise operator and multigrid at the set state. */
    void
    prepare_matrix_free();
    void
    solve_direct(const BlockVector &b, BlockVector &x);
    void
    prepare_amg();
    void
    apply_amg(LA::MPI::Vector &dst, const LA::MPI::Vector &src) const;

    const Parameters    parameters;
    Problem            &problem;
    const MooneyRivlin &material;
    double              shear_modulus;
    double              relative_tolerance; // of the next solves

    std::unique_ptr<BackEnd, BackEndDeleter>     back_end;
    std::unique_ptr<LA::MPI::PreconditionJacobi> mass_jacobi;
    // 'matrix-free': the Jacobian's product and the displacement multigrid.
    std::unique_ptr<MatrixFreeJacobian>    matrix_free_jacobian;
    std::unique_ptr<DisplacementMultigrid> multigrid;
    /** 'matrix-free': the state of the last set_state(), for prepare(). */
    BlockVector linearisation_state;

    // For 'AMG reuse factor': whether the hierarchy was built for the
    // current Jacobian, the FGMRES iterations with it when it was (and to
    // which tolerance), and whether the last solve converged.
    double       setup_seconds_total  = 0;
    bool         amg_is_fresh         = false;
    unsigned int fresh_iterations     = 0;
    double       fresh_tolerance      = 0;
    bool         last_solve_converged = false;
  };

  /** The linear solver chosen for one mesh, and the reason, for the log and summary. */
  struct LinearSolver::Parameters::Choice
  {
    Parameters  parameters;
    std::string reason;
  };
} // namespace buckle
