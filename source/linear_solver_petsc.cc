// The PETSc half of LinearSolver: MUMPS for the direct solver, Trilinos ML
// through PETSc's PCML or PETSc's GAMG (smoothed aggregation with the
// rigid-body and plate-bending modes as near-null space) for the AMG of the
// displacement block.
#include <buckle/linear_solver.h>
#include <buckle/parameters.h>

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

  namespace
  {
    void
    check(const PetscErrorCode error)
    {
      AssertThrow(error == 0, ExcPETScError(error));
    }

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

    /** Orthonormalise @p vectors in turn (PETSc asks for an orthonormal near-null space). */
    void
    orthonormalise(std::vector<Vec> &vectors)
    {
      for (unsigned int k = 0; k < vectors.size(); ++k)
        {
          for (unsigned int j = 0; j < k; ++j)
            {
              PetscScalar dot;
              check(VecDot(vectors[k], vectors[j], &dot));
              check(VecAXPY(vectors[k], -dot, vectors[j]));
            }
          check(VecNormalize(vectors[k], nullptr));
        }
    }

    /**
     * The first coarsening of the AMG with 'AMG column aggregation' (PCML
     * cannot take user aggregates, so the PETSc back end makes this level
     * itself and hands the coarse operator to ML): aggregates made of whole
     * through-thickness columns, the tentative prolongator whose block on
     * an aggregate is the near-null space's modes there, orthonormalised
     * (B = Q R; where the modes are dependent, as the rotation about the
     * column's axis is on a column, Q is completed with further orthonormal
     * vectors), the coarse level's near-null space (the R blocks) and the
     * aggregates' centres as its node coordinates. Each aggregate has one
     * coarse unknown per mode; a piece of a column with fewer unknowns than
     * modes (where the partition cuts a column) joins the rank's nearest
     * whole column.
     */
    struct ColumnLevel
    {
      Mat                    prolongator = nullptr;
      Mat                    coarse      = nullptr; // P^T A P, for the current Jacobian
      std::vector<Vec>       modes;
      std::vector<PetscReal> coordinates;

      ColumnLevel() = default;
      ColumnLevel(const ColumnLevel &) = delete;
      ColumnLevel &
      operator=(const ColumnLevel &) = delete;
      ~ColumnLevel()
      {
        MatDestroy(&prolongator);
        MatDestroy(&coarse);
        for (auto &v : modes)
          VecDestroy(&v);
      }
    };

    std::unique_ptr<ColumnLevel>
    make_column_level(const MPI_Comm                            comm,
                      const Mat                                 A,
                      const unsigned int                        n_modes,
                      const std::vector<double>                &modes,
                      const std::vector<int>                   &node_column,
                      const std::array<std::vector<double>, 3> &node_coordinates)
    {
      const std::size_t n_nodes = node_column.size();
      const std::size_t n_owned = 3 * n_nodes;

      std::vector<std::vector<unsigned int>> pieces;
      for (unsigned int k = 0; k < n_nodes; ++k)
        if (node_column[k] >= 0)
          {
            if (static_cast<std::size_t>(node_column[k]) >= pieces.size())
              pieces.resize(node_column[k] + 1);
            pieces[node_column[k]].push_back(k);
          }
      std::vector<unsigned int> whole;
      for (unsigned int p = 0; p < pieces.size(); ++p)
        if (3 * pieces[p].size() >= n_modes)
          whole.push_back(p);
      const auto distance2 = [&](const unsigned int a, const unsigned int b) {
        const double dx = node_coordinates[0][a] - node_coordinates[0][b];
        const double dy = node_coordinates[1][a] - node_coordinates[1][b];
        return dx * dx + dy * dy;
      };
      bool only_pieces = false;
      for (const auto &piece : pieces)
        only_pieces = only_pieces || (whole.empty() && !piece.empty());
      // on every rank, or the others would wait in the collective calls below
      AssertThrow(!Utilities::MPI::logical_or(only_pieces, comm),
                  ExcMessage("a rank holds only pieces of columns: set 'Linear "
                             "solver/AMG column aggregation = false'"));
      for (unsigned int p = 0; p < pieces.size(); ++p)
        if (!pieces[p].empty() && 3 * pieces[p].size() < n_modes)
          {
            const unsigned int node    = pieces[p][0];
            unsigned int       nearest = whole[0];
            for (const unsigned int q : whole)
              if (distance2(node, pieces[q][0]) < distance2(node, pieces[nearest][0]))
                nearest = q;
            pieces[nearest].insert(pieces[nearest].end(), pieces[p].begin(), pieces[p].end());
          }

      auto           level   = std::make_unique<ColumnLevel>();
      const PetscInt n_local = n_modes * whole.size();
      PetscInt       first_column = 0;
      check(MPI_Exscan(&n_local, &first_column, 1, MPIU_INT, MPI_SUM, comm));
      if (Utilities::MPI::this_mpi_process(comm) == 0)
        first_column = 0;
      PetscInt first_row, last_row;
      check(MatGetOwnershipRange(A, &first_row, &last_row));
      AssertDimension(static_cast<std::size_t>(last_row - first_row), n_owned);

      Mat &P = level->prolongator;
      check(MatCreate(comm, &P));
      check(MatSetSizes(P, n_owned, n_local, PETSC_DETERMINE, PETSC_DETERMINE));
      check(MatSetBlockSizes(P, 3, n_modes));
      // MPIAIJ also on one rank, as deal.II's matrices are (MatPtAP needs both alike).
      check(MatSetType(P, MATMPIAIJ));
      check(MatMPIAIJSetPreallocation(P, n_modes, nullptr, 0, nullptr));

      level->modes.resize(n_modes);
      for (auto &v : level->modes)
        check(VecCreateMPI(comm, n_local, PETSC_DETERMINE, &v));
      std::vector<PetscScalar *> coarse_modes(n_modes);
      for (unsigned int j = 0; j < n_modes; ++j)
        check(VecGetArray(level->modes[j], &coarse_modes[j]));
      level->coordinates.assign(3 * whole.size(), 0.0);

      for (unsigned int a = 0; a < whole.size(); ++a)
        {
          std::vector<unsigned int> rows;
          for (const unsigned int k : pieces[whole[a]])
            for (unsigned int d = 0; d < 3; ++d)
              rows.push_back(3 * k + d);
          const std::size_t n_rows = rows.size();
          // Modified Gram-Schmidt, twice, on the modes' rows of this aggregate.
          std::vector<std::vector<double>> Q(n_modes, std::vector<double>(n_rows));
          std::vector<std::vector<double>> R(n_modes, std::vector<double>(n_modes, 0.0));
          for (unsigned int j = 0; j < n_modes; ++j)
            {
              std::vector<double> &q = Q[j];
              double               norm0 = 0;
              for (std::size_t i = 0; i < n_rows; ++i)
                {
                  q[i] = modes[j * n_owned + rows[i]];
                  norm0 += q[i] * q[i];
                }
              norm0 = std::sqrt(norm0);
              const auto orthogonalise = [&](std::vector<double> &v, const bool record) {
                for (unsigned int pass = 0; pass < 2; ++pass)
                  for (unsigned int l = 0; l < j; ++l)
                    {
                      double dot = 0;
                      for (std::size_t i = 0; i < n_rows; ++i)
                        dot += Q[l][i] * v[i];
                      for (std::size_t i = 0; i < n_rows; ++i)
                        v[i] -= dot * Q[l][i];
                      if (record)
                        R[l][j] += dot;
                    }
                double norm = 0;
                for (const double x : v)
                  norm += x * x;
                return std::sqrt(norm);
              };
              double norm = orthogonalise(q, true);
              if (norm > 1e-10 * norm0 && norm > 0)
                R[j][j] = norm;
              else
                {
                  // A dependent mode: complete Q with the unit vector that
                  // keeps most of itself when orthogonalised (one exists,
                  // as the rows outnumber the vectors placed so far).
                  std::vector<double> best;
                  norm = 0;
                  for (std::size_t t = 0; t < n_rows; ++t)
                    {
                      std::vector<double> e(n_rows, 0.0);
                      e[t]                    = 1.0;
                      const double remaining = orthogonalise(e, false);
                      if (remaining > norm)
                        {
                          norm = remaining;
                          best.swap(e);
                        }
                    }
                  Assert(norm > 1e-8, ExcInternalError());
                  q.swap(best);
                }
              for (double &x : q)
                x /= norm;
            }
          std::vector<PetscInt>    columns(n_modes);
          std::vector<PetscScalar> values(n_modes);
          for (unsigned int j = 0; j < n_modes; ++j)
            columns[j] = first_column + n_modes * a + j;
          for (std::size_t i = 0; i < n_rows; ++i)
            {
              const PetscInt row = first_row + rows[i];
              for (unsigned int j = 0; j < n_modes; ++j)
                values[j] = Q[j][i];
              check(MatSetValues(P, 1, &row, n_modes, columns.data(), values.data(), INSERT_VALUES));
            }
          for (unsigned int j = 0; j < n_modes; ++j)
            for (unsigned int i = 0; i < n_modes; ++i)
              coarse_modes[j][n_modes * a + i] = R[i][j];
          for (const unsigned int k : pieces[whole[a]])
            for (unsigned int d = 0; d < 3; ++d)
              level->coordinates[3 * a + d] += node_coordinates[d][k] / pieces[whole[a]].size();
        }
      check(MatAssemblyBegin(P, MAT_FINAL_ASSEMBLY));
      check(MatAssemblyEnd(P, MAT_FINAL_ASSEMBLY));
      for (unsigned int j = 0; j < n_modes; ++j)
        check(VecRestoreArray(level->modes[j], &coarse_modes[j]));
      orthonormalise(level->modes);
      return level;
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
  } // namespace

  struct LinearSolver::BackEnd
  {
    explicit BackEnd(MPI_Comm comm)
      : monolithic(comm)
      , mumps(control, comm)
    {}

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
    std::unique_ptr<ColumnLevel> columns;
  };

  std::string
  LinearSolver::Parameters::description() const
  {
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

        std::vector<Vec> vectors(space.dimension);
        for (unsigned int k = 0; k < space.dimension; ++k)
          {
            check(MatCreateVecs(A, &vectors[k], nullptr));
            PetscScalar *v;
            check(VecGetArray(vectors[k], &v));
            for (std::size_t i = 0; i < n_owned; ++i)
              v[i] = space.modes[k * n_owned + i];
            check(VecRestoreArray(vectors[k], &v));
          }
        orthonormalise(vectors);
        MatNullSpace near_null_space;
        check(MatNullSpaceCreate(problem.comm, PETSC_FALSE, space.dimension, vectors.data(), &near_null_space));
        check(MatSetNearNullSpace(A, near_null_space));
        check(MatNullSpaceDestroy(&near_null_space));
        for (auto &v : vectors)
          check(VecDestroy(&v));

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
        if (parameters.petsc_amg == "ML" && parameters.column_aggregation &&
            space.columns_coarsen)
          back_end->columns = make_column_level(problem.comm,
                                                A,
                                                space.dimension,
                                                space.modes,
                                                space.node_column,
                                                space.node_coordinates);

        // The options live in the process's options database: set every one
        // this AMG relies on, so that no earlier solver's setting carries over.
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
        ColumnLevel &columns = *back_end->columns;
        if (columns.coarse)
          check(MatPtAP(A, columns.prolongator, MAT_REUSE_MATRIX, 2.0, &columns.coarse));
        else
          {
            check(MatPtAP(A, columns.prolongator, MAT_INITIAL_MATRIX, 2.0, &columns.coarse));
            MatNullSpace coarse_space;
            check(MatNullSpaceCreate(
              problem.comm, PETSC_FALSE, columns.modes.size(), columns.modes.data(), &coarse_space));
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
        set_up_smoother(smoother, parameters.smoother, parameters.smoother_sweeps);
        check(PCMGGetCoarseSolve(pc, &coarse));
        check(KSPSetType(coarse, KSPPREONLY));
        check(KSPSetOperators(coarse, columns.coarse, columns.coarse));
        check(KSPGetPC(coarse, &ml));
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
