#pragma once

#include <buckle/problem.h>

#include <deal.II/base/parameter_handler.h>

#include <memory>
#include <string>
#include <vector>

namespace buckle
{
  /**
   * Solves the Newton systems J dx = b of one Problem: either a sparse direct
   * factorisation (MUMPS by default) of the Jacobian, or FGMRES with a block
   * upper-triangular preconditioner: one AMG V-cycle (with the six
   * rigid-body modes as near-null space) for the displacement block and
   * -mu M_p^{-1} for the Schur complement. What is common to both back ends
   * is in linear_solver.cc; the direct solver and the AMG of each back end in
   * linear_solver_trilinos.cc (Amesos, ML) and linear_solver_petsc.cc
   * (MUMPS, GAMG), of which CMake compiles the one it selected.
   */
  class LinearSolver
  {
  public:
    struct Parameters
    {
      std::string  type                    = "direct";
      std::string  direct_solver           = "Amesos_Mumps";
      std::string  mumps_ordering          = "metis";
      double       relative_tolerance      = 1e-3;
      unsigned int max_iterations          = 1000;
      unsigned int krylov_restart          = 200;
      unsigned int smoother_sweeps         = 2;
      double       aggregation_threshold   = 1e-4;
      bool         direct_on_coarse_meshes = true;

      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm);

      bool
      is_direct() const
      {
        return type == "direct";
      }

      /** MUMPS's ICNTL(7) for the 'MUMPS ordering'. */
      int
      mumps_icntl_7() const;

      /** The solver and the back end, for the log. */
      std::string
      description() const;
    };

    /**
     * Whether the solver with @p parameters works on Problem's monolithic
     * Jacobian (else on its block Jacobian).
     */
    static bool
    uses_monolithic_jacobian(const Parameters &parameters);

    LinearSolver(const Parameters &parameters, Problem &problem, double shear_modulus);
    ~LinearSolver();

    /**
     * Prepare for a new matrix (after assembly). For the iterative solver,
     * builds the AMG hierarchy; for the direct solver, factorises.
     */
    void
    prepare();

    /** Solve J x = b with the last prepared Jacobian; returns iterations. */
    unsigned int
    solve(const BlockVector &b, BlockVector &x);

    /** Forget everything that depends on the mesh (call before it changes). */
    void
    reset();

  private:
    /**
     * The translations and rotations at the locally owned displacement DoFs:
     * mode k of owned row i (in the displacement block's order) at
     * [k * n_owned + i].
     */
    std::vector<double>
    rigid_body_modes() const;

    // Defined by the back end.
    struct BackEnd;
    struct BackEndDeleter
    {
      void
      operator()(BackEnd *back_end) const;
    };
    void
    prepare_direct();
    void
    solve_direct(const BlockVector &b, BlockVector &x);
    void
    prepare_amg();
    void
    apply_amg(LA::MPI::Vector &dst, const LA::MPI::Vector &src) const;

    const Parameters parameters;
    Problem         &problem;
    double           shear_modulus;

    std::unique_ptr<BackEnd, BackEndDeleter>     back_end;
    std::unique_ptr<LA::MPI::PreconditionJacobi> mass_jacobi;
  };
} // namespace buckle
