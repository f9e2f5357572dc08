// SPDX-License-Identifier: LGPL-2.1-or-later
// The PETSc half of LinearSolver: MUMPS for the direct solver, Trilinos ML
// through PETSc's PCML or PETSc's GAMG (smoothed aggregation with the
// rigid-body and plate-bending modes as near-null space) for the AMG of the
// displacement block.
#include <buckle/core/parameter_tools.h>
#include <buckle/solvers/linear_solver.h>
#include <buckle/solvers/linear_solver_petsc_columns.h>

#include <deal.II/base/mpi.h>
#include <deal.II/lac/petsc_solver.h>

#include <petscksp.h>
#include <petscmat.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace buckle
{
  using namespace dealii;
  using PETScTools::check;

  namespace
  {
    /** Set the PETSc option -buckle_amg_NAME (the AMG's prefix) to @p value. */
    template <typename T>
    void
    set_amg_option(const std::string &name, const T &value)
    {
      std::ostringstream text;
      text.precision(17);
      text << std::boolalpha << value;
      check(PetscOptionsSetValue(nullptr, ("-buckle_amg_" + name).c_str(), text.str().c_str()));
    }

    /**
     * The block Jacobian as one parallel AIJ matrix whose rows on each rank
     * form one contiguous range (the rank's displacement rows, then its
     * pressure rows), the layout PETSc's direct solvers need; the block
     * numbering gives a rank one range in each block instead. The first copy
     * goes through a MATNEST of the blocks; later ones overwrite the values
     * in place, so that the sparsity pattern, and with it MUMPS's analysis,
     * stays (PETSc's own conversion would preallocate afresh each time).
     */
    class MonolithicCopy : public PETScWrappers::MatrixBase
    {
    public:
      explicit MonolithicCopy(MPI_Comm comm)
        : communicator(comm)
      {}

      void
      copy_from(const LA::MPI::BlockSparseMatrix &jacobian)
      {
        if (!matrix)
          {
            Mat blocks[4] = {jacobian.block(0, 0),
                             jacobian.block(0, 1),
                             jacobian.block(1, 0),
                             jacobian.block(1, 1)};
            Mat nest;
            check(MatCreateNest(communicator, 2, nullptr, 2, nullptr, blocks, &nest));
            check(MatConvert(nest, MATAIJ, MAT_INITIAL_MATRIX, &matrix));
            check(MatDestroy(&nest));
            check(MatSetOption(matrix, MAT_NEW_NONZERO_LOCATION_ERR, PETSC_TRUE));
            return;
          }

        // Rank r owns u rows [u_ranges[r], u_ranges[r + 1]) and p rows
        // [p_ranges[r], p_ranges[r + 1]); its rows here start at
        // u_ranges[r] + p_ranges[r], u first.
        const PetscInt *u_ranges, *p_ranges;
        check(MatGetOwnershipRanges(jacobian.block(0, 0), &u_ranges));
        check(MatGetOwnershipRanges(jacobian.block(1, 1), &p_ranges));
        const unsigned int n_ranks = Utilities::MPI::n_mpi_processes(communicator);
        auto               whole   = [&](const PetscInt index, const unsigned int block) {
          const PetscInt *ranges = block == 0 ? u_ranges : p_ranges;
          const auto owner = std::upper_bound(ranges, ranges + n_ranks + 1, index) - ranges - 1;
          return index + (block == 0 ? p_ranges[owner] : u_ranges[owner + 1]);
        };

        std::vector<PetscInt> columns;
        for (unsigned int i = 0; i < 2; ++i)
          for (unsigned int j = 0; j < 2; ++j)
            {
              const Mat block = jacobian.block(i, j);
              PetscInt  first, last;
              check(MatGetOwnershipRange(block, &first, &last));
              for (PetscInt r = first; r < last; ++r)
                {
                  PetscInt           n;
                  const PetscInt    *block_columns;
                  const PetscScalar *values;
                  check(MatGetRow(block, r, &n, &block_columns, &values));
                  columns.resize(n);
                  for (PetscInt k = 0; k < n; ++k)
                    columns[k] = whole(block_columns[k], j);
                  const PetscInt row = whole(r, i);
                  check(MatSetValues(matrix, 1, &row, n, columns.data(), values, INSERT_VALUES));
                  check(MatRestoreRow(block, r, &n, &block_columns, &values));
                }
            }
        check(MatAssemblyBegin(matrix, MAT_FINAL_ASSEMBLY));
        check(MatAssemblyEnd(matrix, MAT_FINAL_ASSEMBLY));
      }

      const MPI_Comm &
      get_mpi_communicator() const override
      {
        return communicator;
      }

    private:
      MPI_Comm communicator;
    };

    /** @p whole (rank-contiguous, as MonolithicCopy) = the blocks of @p blocks. */
    void
    gather(const BlockVector &blocks, LA::MPI::Vector &whole)
    {
      PetscScalar *start;
      check(VecGetArray(whole, &start));
      PetscScalar *w = start;
      for (unsigned int b = 0; b < blocks.n_blocks(); ++b)
        {
          const PetscScalar *v;
          PetscInt           n;
          check(VecGetLocalSize(blocks.block(b), &n));
          check(VecGetArrayRead(blocks.block(b), &v));
          w = std::copy(v, v + n, w);
          check(VecRestoreArrayRead(blocks.block(b), &v));
        }
      check(VecRestoreArray(whole, &start));
    }

    /** The blocks of @p blocks = @p whole (rank-contiguous). */
    void
    scatter(const LA::MPI::Vector &whole, BlockVector &blocks)
    {
      const PetscScalar *start;
      check(VecGetArrayRead(whole, &start));
      const PetscScalar *w = start;
      for (unsigned int b = 0; b < blocks.n_blocks(); ++b)
        {
          PetscScalar *v;
          PetscInt     n;
          check(VecGetLocalSize(blocks.block(b), &n));
          check(VecGetArray(blocks.block(b), &v));
          std::copy(w, w + n, v);
          w += n;
          check(VecRestoreArray(blocks.block(b), &v));
        }
      check(VecRestoreArrayRead(whole, &start));
    }

    /**
     * Set every PETSc option the AMG relies on (prefix -buckle_amg_): they
     * live in the process's options database, so that no earlier solver's
     * setting may carry over. @p aux: ML's coordinate aggregation is on.
     */
    void
    set_amg_options(const LinearSolver::Parameters &parameters, const bool aux)
    {
      set_amg_option("mg_levels_ksp_max_it", parameters.smoother_sweeps);
      if (parameters.smoother == "Chebyshev")
        {
          set_amg_option("mg_levels_ksp_type", "chebyshev");
          set_amg_option("mg_levels_pc_type", "jacobi");
        }
      else
        {
          // Each sweep of the Richardson iteration is one forward and one
          // backward Gauss-Seidel sweep over the rank's rows.
          set_amg_option("mg_levels_ksp_type", "richardson");
          set_amg_option("mg_levels_pc_type", "sor");
          set_amg_option("mg_levels_pc_sor_local_symmetric", true);
        }
      if (parameters.petsc_amg == "ML")
        {
          // Set up as in the Trilinos back end: uncoupled aggregation, the
          // near-null space above, a direct solve below 2000 unknowns.
          set_amg_option("pc_ml_nullspace", "user");
          set_amg_option("pc_ml_CoarsenScheme", "Uncoupled");
          set_amg_option("pc_ml_Threshold", parameters.aggregation_threshold);
          set_amg_option("pc_ml_maxCoarseSize", 2000);
          // PETSc 3.18 reads the Aux options only with repartitioning on
          // (which then may move coarse levels between ranks).
          set_amg_option("pc_ml_repartition", aux);
          set_amg_option("pc_ml_Aux", aux);
          set_amg_option("pc_ml_AuxThreshold", parameters.coordinate_aggregation);
        }
    }

    /** The smoother of an AMG level, as 'AMG smoother' says. */
    void
    set_up_smoother(KSP ksp, const std::string &smoother, const unsigned int sweeps)
    {
      PC pc;
      check(KSPGetPC(ksp, &pc));
      if (smoother == "Chebyshev")
        {
          check(KSPSetType(ksp, KSPCHEBYSHEV));
          check(KSPChebyshevEstEigSet(ksp, PETSC_DECIDE, PETSC_DECIDE, PETSC_DECIDE, PETSC_DECIDE));
          check(PCSetType(pc, PCJACOBI));
        }
      else
        {
          check(KSPSetType(ksp, KSPRICHARDSON));
          check(PCSetType(pc, PCSOR));
          check(PCSORSetSymmetric(pc, SOR_LOCAL_SYMMETRIC_SWEEP));
        }
      check(KSPSetTolerances(ksp, PETSC_DEFAULT, PETSC_DEFAULT, PETSC_DEFAULT, sweeps));
    }

    /** The AMG's near-null space on @p A: the @p dimension modes (owned rows), orthonormalised. */
    void
    set_near_null_space(const MPI_Comm             comm,
                        const Mat                  A,
                        const unsigned int         dimension,
                        const std::vector<double> &modes,
                        const std::size_t          n_owned)
    {
      std::vector<Vec> vectors(dimension);
      for (unsigned int k = 0; k < dimension; ++k)
        {
          check(MatCreateVecs(A, &vectors[k], nullptr));
          PetscScalar *v;
          check(VecGetArray(vectors[k], &v));
          for (std::size_t i = 0; i < n_owned; ++i)
            v[i] = modes[k * n_owned + i];
          check(VecRestoreArray(vectors[k], &v));
        }
      PETScTools::orthonormalise(vectors);
      MatNullSpace near_null_space;
      check(MatNullSpaceCreate(comm, PETSC_FALSE, dimension, vectors.data(), &near_null_space));
      check(MatSetNearNullSpace(A, near_null_space));
      check(MatNullSpaceDestroy(&near_null_space));
      for (auto &v : vectors)
        check(VecDestroy(&v));
    }

    /** The column levels' PCMG on @p pc: the smoother on A, then P^T A P by the PC @p ml. */
    void
    set_up_column_levels(const MPI_Comm     comm,
                         const Mat          A,
                         PETScColumnLevel  &columns,
                         const std::string &smoother_type,
                         const unsigned int sweeps,
                         const PC           pc,
                         PC                &ml)
    {
      if (columns.coarse)
        check(MatPtAP(A, columns.prolongator, MAT_REUSE_MATRIX, 2.0, &columns.coarse));
      else
        {
          check(MatPtAP(A, columns.prolongator, MAT_INITIAL_MATRIX, 2.0, &columns.coarse));
          MatNullSpace coarse_space;
          check(MatNullSpaceCreate(
            comm, PETSC_FALSE, columns.modes.size(), columns.modes.data(), &coarse_space));
          check(MatSetNearNullSpace(columns.coarse, coarse_space));
          check(MatNullSpaceDestroy(&coarse_space));
        }

      check(PCSetType(pc, PCMG));
      check(PCMGSetLevels(pc, 2, nullptr));
      check(PCMGSetGalerkin(pc, PC_MG_GALERKIN_NONE));
      check(PCMGSetInterpolation(pc, 1, columns.prolongator));
      KSP smoother, coarse;
      check(PCMGGetSmoother(pc, 1, &smoother));
      check(KSPSetOperators(smoother, A, A));
      set_up_smoother(smoother, smoother_type, sweeps);
      check(PCMGGetCoarseSolve(pc, &coarse));
      check(KSPSetType(coarse, KSPPREONLY));
      check(KSPSetOperators(coarse, columns.coarse, columns.coarse));
      check(KSPGetPC(coarse, &ml));
    }
  } // namespace

  struct LinearSolver::BackEnd
  {
    explicit BackEnd(MPI_Comm comm)
      : monolithic(comm)
      , mumps(control, comm)
    {
      // The Jacobian is symmetric (dead loads, a hyperelastic energy): MUMPS's
      // LDL^T, half the work and memory of LU.
      mumps.set_symmetric_mode(true);
    }

    ~BackEnd()
    {
      PCDestroy(&amg); // before the members, columns among them
    }

    // Direct solver: MUMPS on the monolithic copy; PETSc keeps the analysis
    // (ordering, symbolic factorisation) while the sparsity pattern stays and
    // factorises again when the matrix has changed.
    MonolithicCopy                   monolithic;
    SolverControl                    control;
    PETScWrappers::SparseDirectMUMPS mumps;
    IndexSet                         monolithic_rows;

    // Iterative solver: the AMG, and the node coordinates for ML's
    // coordinate aggregation (empty without it).
    PC                     amg = nullptr;
    bool                   aux = false;
    std::vector<PetscReal> node_coordinates;
    // With the column aggregation (ML only): its first level; amg is then a
    // two-level PCMG with ML as the coarse solver.
    std::unique_ptr<PETScColumnLevel> columns;
  };

  std::string
  LinearSolver::Parameters::description() const
  {
    if (type == "automatic")
      return "automatic (PETSc: MUMPS or FGMRES + " + petsc_amg +
             " AMG/Schur, chosen for each mesh)";
    if (is_matrix_free())
      return type + " (FGMRES + geometric multigrid/Schur, no Jacobian assembled)";
    return is_direct() ? type + " (PETSc MUMPS)" :
                         type + " (PETSc: FGMRES + " + petsc_amg + " AMG/Schur)";
  }

  bool
  LinearSolver::uses_monolithic_jacobian(const Parameters &)
  {
    return false;
  }

  void
  LinearSolver::prepare_direct()
  {
    if (!back_end)
      {
        back_end.reset(new BackEnd(problem.comm));
        check(PetscOptionsSetValue(nullptr,
                                   "-mat_mumps_icntl_7",
                                   std::to_string(parameters.mumps_icntl_7()).c_str()));
      }
    back_end->monolithic.copy_from(problem.block_jacobian);
    if (back_end->monolithic_rows.size() == 0)
      {
        PetscInt first, last;
        check(MatGetOwnershipRange(back_end->monolithic, &first, &last));
        back_end->monolithic_rows.set_size(problem.n_dofs());
        back_end->monolithic_rows.add_range(first, last);
      }
  }

  void
  LinearSolver::solve_direct(const BlockVector &b, BlockVector &x)
  {
    LA::MPI::Vector rhs(back_end->monolithic_rows, problem.comm);
    LA::MPI::Vector solution(back_end->monolithic_rows, problem.comm);
    gather(b, rhs);
    // The factorisation happens here, in the first solve with a new matrix.
    // A singular or non-finite Jacobian is a failure of the iteration
    // (status 1), not of the program.
    try
      {
        back_end->mumps.solve(back_end->monolithic, solution, rhs);
      }
    catch (const std::exception &e)
      {
        throw ConvergenceFailure(std::string("the direct solve (MUMPS) failed "
                                             "(singular or non-finite Jacobian?): ") +
                                 e.what());
      }
    scatter(solution, x);
    x.compress(VectorOperation::insert);
  }

  void
  LinearSolver::prepare_amg()
  {
    const Mat A = problem.block_jacobian.block(0, 0);
    if (!back_end)
      {
        back_end.reset(new BackEnd(problem.comm));

        // The near-null space, orthonormalised (PETSc asks for it).
        const NearNullSpace space   = near_null_space();
        const std::size_t   n_owned = space.modes.size() / space.dimension;

        // The AMG aggregates nodes of three displacement DoFs (Q2: they are
        // consecutive, see NearNullSpace). The Jacobian's sparsity keeps
        // constrained entries, so that every node's block is whole.
        if (space.node_by_node)
          check(MatSetBlockSize(A, 3));

        set_near_null_space(problem.comm, A, space.dimension, space.modes, n_owned);

        // ML's coordinate aggregation: the nodes' coordinates, interleaved
        // (the condition is the same on all ranks).
        back_end->aux = parameters.petsc_amg == "ML" && parameters.coordinate_aggregation > 0 &&
                        space.node_by_node;
        if (back_end->aux)
          {
            const std::size_t n_nodes = n_owned / 3;
            back_end->node_coordinates.resize(3 * n_nodes);
            for (std::size_t k = 0; k < n_nodes; ++k)
              for (unsigned int d = 0; d < 3; ++d)
                back_end->node_coordinates[3 * k + d] = space.node_coordinates[d][k];
          }
        const bool aux = back_end->aux;
        if (parameters.petsc_amg == "ML" && parameters.column_aggregation && space.columns_coarsen)
          back_end->columns = PETScColumnLevel::make(problem.comm,
                                                     A,
                                                     space.dimension,
                                                     space.modes,
                                                     space.node_column,
                                                     space.node_coordinates);

        set_amg_options(parameters, aux);
      }

    // A new hierarchy for this Jacobian, in a new PC: PCML forgets the
    // coordinates when it sets up again.
    check(PCDestroy(&back_end->amg));
    PC &pc = back_end->amg;
    check(PCCreate(problem.comm, &pc));
    check(PCSetOperators(pc, A, A));
    PC   ml             = pc; // the PC that runs ML or GAMG
    auto ml_coordinates = &back_end->node_coordinates;
    if (back_end->columns)
      {
        // Two levels: the smoother on A, then P^T A P solved by one ML cycle.
        PETScColumnLevel &columns = *back_end->columns;
        set_up_column_levels(
          problem.comm, A, columns, parameters.smoother, parameters.smoother_sweeps, pc, ml);
        ml_coordinates = &columns.coordinates;
      }
    check(PCSetOptionsPrefix(ml, "buckle_amg_"));
    if (parameters.petsc_amg == "ML")
      {
        AssertThrow(PCSetType(ml, PCML) == 0,
                    ExcMessage("this PETSc has no ML (PCML): set 'Linear solver/PETSc "
                               "AMG = GAMG', or use the Trilinos back end"));
      }
    else
      {
        check(PCSetType(ml, PCGAMG));
        check(PCGAMGSetType(ml, PCGAMGAGG));
        PetscReal threshold = parameters.aggregation_threshold;
        check(PCGAMGSetThreshold(ml, &threshold, 1));
      }
    // On all ranks alike (a rank may hold no nodes of the level).
    if (back_end->aux)
      {
        PetscReal none = 0;
        check(PCSetCoordinates(ml,
                               3,
                               ml_coordinates->size() / 3,
                               ml_coordinates->empty() ? &none : ml_coordinates->data()));
      }
    check(PCSetFromOptions(ml));
    check(PCSetUp(pc));
    // Built for this Jacobian; PCApply must not rebuild it for the next
    // one (LinearSolver decides when to, see 'AMG reuse factor').
    check(PCSetReusePreconditioner(pc, PETSC_TRUE));
  }

  void
  LinearSolver::apply_amg(LA::MPI::Vector &dst, const LA::MPI::Vector &src) const
  {
    check(PCApply(back_end->amg, src, dst));
  }

  void
  LinearSolver::BackEndDeleter::operator()(BackEnd *back_end) const
  {
    delete back_end;
  }
} // namespace buckle
