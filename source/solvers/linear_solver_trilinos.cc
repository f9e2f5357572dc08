// SPDX-License-Identifier: LGPL-2.1-or-later
// The Trilinos half of LinearSolver: MUMPS's LDL^T through PETSc (or Amesos)
// for the direct solver, ML for the AMG of the displacement block.
#include <buckle/core/parameter_tools.h>
#include <buckle/solvers/linear_solver.h>
#include <buckle/solvers/petsc_matrix_copy.h>

#include <petscksp.h>

#include <Amesos.h>
#include <Amesos_BaseSolver.h>
#include <Epetra_LinearProblem.h>
#include <Teuchos_ParameterList.hpp>

#include <algorithm>
#include <string>

// ML's hook for user-defined aggregates, with the C linkage of the library
// (ml_agg_user.h gives it C++ linkage where ML_CPP is defined).
typedef struct ML_Operator_Struct ML_Operator;
extern "C"
{
  int
  ML_SetUserPartitions(
    int (*user)(ML_Operator *, char *, double, double *, double *, double *, int *, int *));
  int
  ML_SetUserLabel(char *(*user)());
}

namespace buckle
{
  using namespace dealii;

  namespace
  {
    // The columns ML's 'user' aggregation of the finest level takes (ML
    // calls a plain function: set just around the hierarchy's set-up).
    const std::vector<int> *user_aggregates   = nullptr;
    int                     n_user_aggregates = 0;
    int                     n_user_nonzeros   = 0; // of the node graph, for ML's statistics

    int
    column_aggregates(ML_Operator *,
                      char *boundary_nodes,
                      double,
                      double *,
                      double *,
                      double *,
                      int *partitions,
                      int *local_nonzeros)
    {
      Assert(user_aggregates, ExcInternalError());
      std::copy(user_aggregates->begin(), user_aggregates->end(), partitions);
      for (std::size_t k = 0; k < user_aggregates->size(); ++k)
        boundary_nodes[k] = (*user_aggregates)[k] < 0 ? 'T' : 'F';
      *local_nonzeros = n_user_nonzeros;
      return n_user_aggregates;
    }

    char *
    column_aggregates_label()
    {
      static char label[] = "Column aggregation";
      return label;
    }
  } // namespace

  struct LinearSolver::BackEnd
  {
    ~BackEnd()
    {
      KSPDestroy(&ldlt); // before the matrix it factorises
      VecDestroy(&rhs);
      VecDestroy(&solution);
    }

    // Direct solver: the analysis (ordering, symbolic factorisation) is kept
    // while the sparsity pattern stays; each Jacobian is factorised anew.
    // 'MUMPS LDL^T': the Jacobian copied into PETSc (in place after the first
    // copy) and factorised by MUMPS's LDL^T through a PETSc KSP; Amesos: LU.
    std::unique_ptr<ContiguousNumbering>  numbering;
    PetscMatrixCopy                       jacobian;
    KSP                                   ldlt     = nullptr;
    Vec                                   rhs      = nullptr;
    Vec                                   solution = nullptr;
    std::unique_ptr<Epetra_LinearProblem> direct_problem;
    std::unique_ptr<Amesos_BaseSolver>    direct;

    /**
     * Copy the Jacobian into the PETSc matrix (the first time: build it
     * and the KSP) and factorise it by MUMPS's LDL^T.
     */
    void
    factorise_ldlt(const Problem &problem, const int icntl_7)
    {
      const auto visit = [&](const auto &f) { for_each_jacobian_entry(problem, *numbering, f); };
      if (!ldlt)
        {
          numbering             = std::make_unique<ContiguousNumbering>(problem);
          const std::size_t nnz = problem.use_monolithic_matrix ?
                                    problem.monolithic_jacobian.n_nonzero_elements() :
                                    problem.block_jacobian.n_nonzero_elements();
          jacobian.build(*numbering,
                         nnz / Utilities::MPI::n_mpi_processes(problem.comm),
                         visit,
                         true);
          const Mat A = jacobian.matrix();
          check_petsc(KSPCreate(problem.comm, &ldlt));
          check_petsc(KSPSetType(ldlt, KSPPREONLY));
          check_petsc(KSPSetOperators(ldlt, A, A));
          PC pc;
          check_petsc(KSPGetPC(ldlt, &pc));
          check_petsc(PCSetType(pc, PCCHOLESKY));
          check_petsc(PCFactorSetMatSolverType(pc, MATSOLVERMUMPS));
          check_petsc(PCFactorSetUpMatSolverType(pc));
          Mat F;
          check_petsc(PCFactorGetMatrix(pc, &F));
          check_petsc(MatMumpsSetIcntl(F, 7, icntl_7));
          check_petsc(MatCreateVecs(A, &solution, &rhs));
        }
      else
        {
          jacobian.update(visit);
          // New values: factorise in KSPSetUp (not in the next solve).
          check_petsc(KSPSetOperators(ldlt, jacobian.matrix(), jacobian.matrix()));
        }
      // A singular or non-finite Jacobian is a failure of the iteration
      // (status 1), not of the program.
      PC pc;
      check_petsc(KSPGetPC(ldlt, &pc));
      PCFailedReason failed = PC_NOERROR;
      if (KSPSetUp(ldlt) != 0 || PCGetFailedReason(pc, &failed) != 0 || failed != PC_NOERROR)
        throw ConvergenceFailure("the direct solver's LDL^T factorisation (MUMPS) failed "
                                 "(singular or non-finite Jacobian?)");
    }

    /** Solve with the factorisation of factorise_ldlt(). */
    void
    solve_ldlt(const Problem &problem, const BlockVector &b, BlockVector &x)
    {
      PetscScalar *values;
      check_petsc(VecGetArray(rhs, &values));
      std::size_t k = 0;
      for (const auto i : problem.owned_dofs)
        values[k++] = b(i);
      check_petsc(VecRestoreArray(rhs, &values));
      check_petsc(KSPSolve(ldlt, rhs, solution));
      KSPConvergedReason reason;
      check_petsc(KSPGetConvergedReason(ldlt, &reason));
      if (reason < 0)
        throw ConvergenceFailure("the direct solve (MUMPS LDL^T) failed");
      const PetscScalar *result;
      check_petsc(VecGetArrayRead(solution, &result));
      k = 0;
      for (const auto i : problem.owned_dofs)
        x(i) = result[k++];
      check_petsc(VecRestoreArrayRead(solution, &result));
      x.compress(VectorOperation::insert);
    }

    NearNullSpace near_null_space; // ML keeps pointers into it: declared before amg
    std::unique_ptr<TrilinosWrappers::PreconditionAMG> amg;
  };

  std::string
  LinearSolver::Parameters::description() const
  {
    const std::string direct =
      direct_solver == "MUMPS LDL^T" ? "MUMPS LDL^T through PETSc" : direct_solver;
    if (type == "automatic")
      return "automatic (Trilinos: " + direct + " or FGMRES + ML AMG/Schur, chosen for each mesh)";
    if (is_matrix_free())
      return type + " (FGMRES + geometric multigrid/Schur, no Jacobian assembled)";
    return is_direct() ? type + " (Trilinos back end, " + direct + ")" :
                         type + " (Trilinos: FGMRES + ML AMG/Schur)";
  }

  bool
  LinearSolver::uses_monolithic_jacobian(const Parameters &parameters)
  {
    return parameters.is_direct();
  }

  void
  LinearSolver::prepare_direct()
  {
    if (parameters.direct_solver == "MUMPS LDL^T")
      {
        if (!back_end)
          back_end.reset(new BackEnd());
        back_end->factorise_ldlt(problem, parameters.mumps_icntl_7());
        return;
      }
    if (!back_end)
      {
        back_end.reset(new BackEnd());
        auto &matrix =
          const_cast<Epetra_CrsMatrix &>(problem.monolithic_jacobian.trilinos_matrix());
        back_end->direct_problem = std::make_unique<Epetra_LinearProblem>();
        back_end->direct_problem->SetOperator(&matrix);
        Amesos factory;
        back_end->direct.reset(factory.Create(parameters.direct_solver, *back_end->direct_problem));
        AssertThrow(back_end->direct, ExcMessage(parameters.direct_solver + " is not available"));
        Teuchos::ParameterList list;
        list.sublist("mumps").set("ICNTL(7)", parameters.mumps_icntl_7());
        back_end->direct->SetParameters(list);
        AssertThrow(back_end->direct->SymbolicFactorization() == 0,
                    ExcMessage("symbolic factorisation failed"));
      }
    // A singular or non-finite Jacobian is a failure of the iteration
    // (status 1), not of the program.
    if (back_end->direct->NumericFactorization() != 0)
      throw ConvergenceFailure("the direct solver's numeric factorisation failed "
                               "(singular or non-finite Jacobian?)");
  }

  void
  LinearSolver::solve_direct(const BlockVector &b, BlockVector &x)
  {
    if (back_end->ldlt)
      {
        back_end->solve_ldlt(problem, b, x);
        return;
      }
    LA::MPI::Vector rhs(problem.owned_dofs, problem.comm);
    LA::MPI::Vector solution(problem.owned_dofs, problem.comm);
    for (const auto i : problem.owned_dofs)
      rhs[i] = b(i);
    rhs.compress(VectorOperation::insert);
    back_end->direct_problem->SetLHS(&solution.trilinos_vector());
    back_end->direct_problem->SetRHS(const_cast<Epetra_FEVector *>(&rhs.trilinos_vector()));
    if (back_end->direct->Solve() != 0)
      throw ConvergenceFailure("the direct solve failed");
    for (const auto i : problem.owned_dofs)
      x(i) = solution[i];
    x.compress(VectorOperation::insert);
  }

  void
  LinearSolver::prepare_amg()
  {
    if (!back_end)
      {
        back_end.reset(new BackEnd());
        back_end->near_null_space = near_null_space();
      }
    const LA::MPI::SparseMatrix                      &A = problem.block_jacobian.block(0, 0);
    TrilinosWrappers::PreconditionAMG::AdditionalData data;
    data.elliptic              = true;
    data.higher_order_elements = true;
    data.smoother_sweeps       = parameters.smoother_sweeps;
    data.smoother_type         = parameters.smoother.c_str(); // ML's names
    data.aggregation_threshold = parameters.aggregation_threshold;
    Teuchos::ParameterList              list;
    std::unique_ptr<Epetra_MultiVector> unused_modes;
    data.set_parameters(list, unused_modes, A);
    list.set("PDE equations", 3);
    list.set("null space: type", "pre-computed");
    NearNullSpace &space = back_end->near_null_space;
    list.set("null space: dimension", static_cast<int>(space.dimension));
    list.set("null space: vectors", space.modes.data());
    if (parameters.coordinate_aggregation > 0 && space.node_by_node)
      {
        list.set("aggregation: aux: enable", true);
        list.set("aggregation: aux: threshold", parameters.coordinate_aggregation);
        list.set("x-coordinates", space.node_coordinates[0].data());
        list.set("y-coordinates", space.node_coordinates[1].data());
        list.set("z-coordinates", space.node_coordinates[2].data());
      }
    // Whole through-thickness columns as the first level's aggregates, where
    // they coarsen.
    const bool columns = parameters.column_aggregation && space.columns_coarsen;
    if (columns)
      {
        // ML's user aggregation takes 'PDE equations' for the nodes only
        // when the finest level has the highest number (ml_agg_user.c).
        list.set("increasing or decreasing", "decreasing");
        const int finest = list.get("max levels", 10) - 1;
        list.set("aggregation: type (level " + std::to_string(finest) + ")", "user");
        ML_SetUserPartitions(column_aggregates);
        ML_SetUserLabel(column_aggregates_label);
        user_aggregates   = &space.node_column;
        n_user_aggregates = space.n_columns;
        n_user_nonzeros   = A.trilinos_matrix().NumMyNonzeros() / 9;
      }
    back_end->amg = std::make_unique<TrilinosWrappers::PreconditionAMG>();
    try
      {
        back_end->amg->initialize(A, list);
      }
    catch (...)
      {
        user_aggregates = nullptr;
        throw;
      }
    user_aggregates = nullptr;
  }

  void
  LinearSolver::apply_amg(LA::MPI::Vector &dst, const LA::MPI::Vector &src) const
  {
    back_end->amg->vmult(dst, src);
  }

  void
  LinearSolver::BackEndDeleter::operator()(BackEnd *back_end) const
  {
    delete back_end;
  }
} // namespace buckle
