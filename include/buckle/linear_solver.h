#pragma once

#include <buckle/problem.h>

#include <deal.II/base/parameter_handler.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_solver.h>

#include <memory>
#include <string>

class Epetra_MultiVector;
class Epetra_LinearProblem;
class Amesos_BaseSolver;

namespace buckle
{
  /**
   * Solves the Newton systems J dx = b of one Problem: either a sparse direct
   * factorisation (Trilinos Amesos, MUMPS by default) of the monolithic
   * Jacobian, or FGMRES with a block upper-triangular preconditioner: one
   * AMG V-cycle (with the six rigid-body modes as near-null space) for the
   * displacement block and -mu M_p^{-1} for the Schur complement.
   */
  class LinearSolver
  {
  public:
    struct Parameters
    {
      std::string  type               = "direct";
      std::string  direct_solver      = "Amesos_Mumps";
      std::string  mumps_ordering     = "metis";
      double       relative_tolerance = 1e-3;
      unsigned int max_iterations     = 1000;
      unsigned int krylov_restart     = 200;
      unsigned int smoother_sweeps    = 2;
      double       aggregation_threshold = 1e-4;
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
    };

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
    void
    build_rigid_body_modes();

    const Parameters  parameters;
    Problem &         problem;
    double            shear_modulus;

    // Direct solver: the analysis (ordering, symbolic factorisation) is kept
    // while the sparsity pattern stays; each Jacobian is factorised anew.
    std::unique_ptr<Epetra_LinearProblem>               direct_problem;
    std::unique_ptr<Amesos_BaseSolver>                  direct;
    std::unique_ptr<LA::PreconditionAMG>                amg;
    std::unique_ptr<LA::PreconditionJacobi>             mass_jacobi;
    std::unique_ptr<Epetra_MultiVector>                 rigid_body_modes;
  };
} // namespace buckle
