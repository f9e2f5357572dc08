// SPDX-License-Identifier: LGPL-2.1-or-later
#include <buckle/deflation_norm.h>
#include <buckle/level.h>
#include <buckle/parameters.h>
#include <buckle/spectrum.h>
#include <buckle/stability.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/timer.h>
#include <deal.II/lac/exceptions.h>

#include <petscmat.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <numeric>

namespace buckle
{
  using namespace dealii;

  void
  Stability::Parameters::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Stability");
    prm.declare_entry("Enabled",
                      "true",
                      Patterns::Bool(),
                      "Analyse every solution: its index (the number of unstable directions, "
                      "exact, from the inertia of an LDL^T factorisation of the Jacobian) and "
                      "its softest eigenpairs; both go into solutions.csv and summary.json.");
    prm.declare_entry("Eigenvalues",
                      "1",
                      Patterns::Integer(0, 200),
                      "How many eigenvalues of K v = lambda M v on the incompressible space "
                      "(M the displacement mass on the reference domain) to compute beyond "
                      "the index: the index's negative ones and this many more nearest to "
                      "'Shift'. 0: the index only.");
    prm.declare_entry("Unstable eigenpairs",
                      "16",
                      Patterns::Integer(0),
                      "All the unstable eigenpairs (the index's) are computed while the index "
                      "is at most this; above it only the 'Eigenvalues' nearest 'Shift' (the "
                      "index stays exact; solutions.csv's smallest_eigenvalue is then the "
                      "lowest of those, and branches.csv's is nan). Deeply unstable states, "
                      "such as a flat sheet far beyond its buckling load, have dozens of "
                      "unstable pairs, each costly to converge.");
    prm.declare_entry("Shift",
                      "0",
                      Patterns::Double(),
                      "The shift-and-invert target: the eigenvalues nearest to it are "
                      "computed (0: the softest, stable or not).");
    prm.declare_entry("Tolerance",
                      "1e-8",
                      Patterns::Double(0.0, 1.0),
                      "Relative residual to which the eigenpairs are converged.");
    prm.declare_entry("Write modes",
                      "false",
                      Patterns::Bool(),
                      "Write the computed eigenvectors of every solution as VTU "
                      "(mode-SSSS-K, S the solution, K the mode by ascending eigenvalue).");
    prm.leave_subsection();
  }

  void
  Stability::Parameters::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Stability");
    enabled            = prm.get_bool("Enabled");
    n_eigenvalues      = prm.get_integer("Eigenvalues");
    shift              = prm.get_double("Shift");
    tolerance          = prm.get_double("Tolerance");
    write_modes        = prm.get_bool("Write modes");
    max_unstable_pairs = prm.get_integer("Unstable eigenpairs");
    prm.leave_subsection();
  }

  double
  Stability::Result::smallest() const
  {
    return eigenvalues.empty() ? std::numeric_limits<double>::quiet_NaN() : eigenvalues.front();
  }

  bool
  Stability::Result::consistent() const
  {
    return index >= 0 && negative_eigenvalues == static_cast<unsigned int>(index);
  }

  Stability::Stability(const Parameters &parameters, const ConditionalOStream &log)
    : parameters(parameters)
    , log(log)
  {}

  namespace
  {
    using Spectrum::check;

    /**
     * The DoFs in a numbering PETSc can take: each rank's owned DoFs one
     * contiguous range, in the order of Problem::owned_dofs; the new index of
     * every locally relevant DoF through a ghosted vector.
     */
    struct ContiguousNumbering
    {
      explicit ContiguousNumbering(const Problem &problem)
        : comm(problem.comm)
        , n_local(problem.owned_dofs.n_elements())
      {
        PetscInt local = n_local;
        check(MPI_Exscan(&local, &first, 1, MPIU_INT, MPI_SUM, comm));
        if (Utilities::MPI::this_mpi_process(comm) == 0)
          first = 0;
        n_global          = problem.n_dofs();
        BlockVector  next = problem.make_vector();
        unsigned int k    = 0;
        for (const auto i : problem.owned_dofs)
          next(i) = first + k++;
        next.compress(VectorOperation::insert);
        index = problem.make_ghosted(next);
      }

      PetscInt
      operator()(const types::global_dof_index i) const
      {
        return static_cast<PetscInt>(std::llround(index(i)));
      }

      MPI_Comm    comm;
      PetscInt    n_local;
      PetscInt    first = 0;
      PetscInt    n_global;
      BlockVector index;
    };

#ifndef BUCKLE_USE_PETSC
    /**
     * Call @p f(row, column, value) for the entries of the rank's @p rows of
     * @p m, a block of the Jacobian whose rows and columns start at
     * @p offset[0] and @p offset[1] of the whole numbering, with the row and
     * column in @p numbering, leaving out the columns @p keep (given the
     * whole numbering's index) rejects. Through Epetra's view of each row,
     * each of the rank's columns translated once: deal.II's iterator over a
     * Trilinos row fills a cache for every row it starts.
     */
    template <typename Keep, typename Visit>
    void
    for_each_in_rows(const TrilinosWrappers::SparseMatrix &m,
                     const IndexSet                       &rows,
                     const types::global_dof_index (&offset)[2],
                     const ContiguousNumbering &numbering,
                     const Keep                &keep,
                     const Visit               &f)
    {
      const Epetra_CrsMatrix &matrix = m.trilinos_matrix();
      std::vector<PetscInt>   column(matrix.NumMyCols());
      for (int k = 0; k < matrix.NumMyCols(); ++k)
        {
          const types::global_dof_index c = offset[1] + matrix.GCID(k);
          column[k]                       = keep(c) ? numbering(c) : -1;
        }
      for (const auto r : rows)
        {
          int     n      = 0;
          double *values = nullptr;
          int    *local  = nullptr;
          matrix.ExtractMyRowView(matrix.LRID(static_cast<int>(r)), n, values, local);
          const PetscInt row = numbering(offset[0] + r);
          for (int k = 0; k < n; ++k)
            if (column[local[k]] >= 0)
              f(row, column[local[k]], values[k]);
        }
    }
#else
    /** The same for a PETSc matrix, through MatGetRow. */
    template <typename Keep, typename Visit>
    void
    for_each_in_rows(const PETScWrappers::MPI::SparseMatrix &m,
                     const IndexSet                         &rows,
                     const types::global_dof_index (&offset)[2],
                     const ContiguousNumbering &numbering,
                     const Keep                &keep,
                     const Visit               &f)
    {
      const Mat matrix = m;
      for (const auto r : rows)
        {
          PetscInt           n       = 0;
          const PetscInt    *columns = nullptr;
          const PetscScalar *values  = nullptr;
          const PetscInt     i       = static_cast<PetscInt>(r);
          check(MatGetRow(matrix, i, &n, &columns, &values));
          const PetscInt row = numbering(offset[0] + r);
          for (PetscInt k = 0; k < n; ++k)
            {
              const types::global_dof_index c = offset[1] + columns[k];
              if (keep(c))
                f(row, numbering(c), values[k]);
            }
          check(MatRestoreRow(matrix, i, &n, &columns, &values));
        }
    }
#endif

    /**
     * Call @p f(row, column, value) for every entry of the rank's rows of the
     * Jacobian, in @p numbering.
     */
    template <typename Visit>
    void
    for_each_jacobian_entry(const Problem             &problem,
                            const ContiguousNumbering &numbering,
                            const Visit               &f)
    {
      const auto every = [](const types::global_dof_index) { return true; };
      if (problem.use_monolithic_matrix)
        {
          const types::global_dof_index none[2] = {0, 0};
          for_each_in_rows(
            problem.monolithic_jacobian, problem.owned_dofs, none, numbering, every, f);
          return;
        }
      const types::global_dof_index start[2] = {0, problem.dofs_per_block[0]};
      for (unsigned int b = 0; b < 2; ++b)
        for (unsigned int c = 0; c < 2; ++c)
          {
            const types::global_dof_index offset[2] = {start[b], start[c]};
            for_each_in_rows(problem.block_jacobian.block(b, c),
                             problem.owned_partitioning[b],
                             offset,
                             numbering,
                             every,
                             f);
          }
    }

    /**
     * A PETSc matrix in @p numbering of the entries @p visit gives
     * (@p visit(f) calls f(row, column, value), both in @p numbering, the
     * rank's rows only), each row's entries in the order visited; about
     * @p expected_entries of them.
     */
    template <typename Entries>
    Mat
    make_petsc_matrix(const ContiguousNumbering &numbering,
                      const std::size_t          expected_entries,
                      const Entries             &visit)
    {
      std::vector<PetscInt>    entry_row, entry_column;
      std::vector<PetscScalar> entry_value;
      entry_row.reserve(expected_entries);
      entry_column.reserve(expected_entries);
      entry_value.reserve(expected_entries);
      visit([&](const PetscInt r, const PetscInt c, const double v) {
        entry_row.push_back(r - numbering.first);
        entry_column.push_back(c);
        entry_value.push_back(v);
      });
      // By row (a counting sort, each row's entries kept in their order), and
      // each row's entries in the diagonal block (the rank's columns) and out.
      const PetscInt        n = numbering.n_local;
      std::vector<PetscInt> start(n + 1, 0), diagonal(n, 0), off(n, 0);
      for (std::size_t k = 0; k < entry_row.size(); ++k)
        {
          const PetscInt i = entry_row[k], c = entry_column[k];
          ++start[i + 1];
          (c >= numbering.first && c < numbering.first + n ? diagonal : off)[i]++;
        }
      std::partial_sum(start.begin(), start.end(), start.begin());
      std::vector<PetscInt>    columns(entry_row.size());
      std::vector<PetscScalar> values(entry_row.size());
      {
        std::vector<PetscInt> next(start.begin(), start.end() - 1);
        for (std::size_t k = 0; k < entry_row.size(); ++k)
          {
            const PetscInt at = next[entry_row[k]]++;
            columns[at]       = entry_column[k];
            values[at]        = entry_value[k];
          }
      }
      Mat A;
      check(MatCreateAIJ(numbering.comm,
                         n,
                         n,
                         numbering.n_global,
                         numbering.n_global,
                         0,
                         diagonal.data(),
                         0,
                         off.data(),
                         &A));
      for (PetscInt i = 0; i < n; ++i)
        {
          const PetscInt row = numbering.first + i;
          check(MatSetValues(A,
                             1,
                             &row,
                             start[i + 1] - start[i],
                             columns.data() + start[i],
                             values.data() + start[i],
                             ADD_VALUES));
        }
      check(MatAssemblyBegin(A, MAT_FINAL_ASSEMBLY));
      check(MatAssemblyEnd(A, MAT_FINAL_ASSEMBLY));
      check(MatSetOption(A, MAT_SYMMETRIC, PETSC_TRUE));
      return A;
    }

  } // namespace

  Stability::Result
  Stability::analyse(Level &level, const BlockVector &x) const
  {
    Result result;
    if (!parameters.enabled)
      return result;
    Timer          timer;
    const Problem &problem = level.problem;
    if (!level.system.has_jacobian_at(x)) // as after a converged Newton solve
      level.system.evaluate(x, 1.0, true);
    const ContiguousNumbering numbering(problem);
    const std::size_t         entries = problem.use_monolithic_matrix ?
                                          problem.monolithic_jacobian.n_nonzero_elements() :
                                          problem.block_jacobian.n_nonzero_elements();
    Mat                       A =
      make_petsc_matrix(numbering,
                        entries / Utilities::MPI::n_mpi_processes(problem.comm),
                        [&](const auto &f) { for_each_jacobian_entry(problem, numbering, f); });

    result.computed          = true;
    result.pressure_unknowns = problem.dofs_per_block[Problem::p_block];
    // The displacement mass, zero on the constrained DoFs (their eigenvalues
    // are then infinite and never computed).
    const auto mass = [&]() {
      DeflationNorm::Parameters l2;
      l2.type      = "L2";
      l2.normalise = false;
      const DeflationNorm norm(l2, problem);
      const auto         &m = norm.gram_matrix().block(0, 0);
      return make_petsc_matrix(numbering,
                               m.n_nonzero_elements() /
                                 Utilities::MPI::n_mpi_processes(problem.comm),
                               [&](const auto &f) {
                                 const types::global_dof_index none[2] = {0, 0};
                                 IndexSet                      rows = problem.owned_partitioning[0];
                                 IndexSet                      constrained(rows.size());
                                 for (const auto r : rows)
                                   if (problem.constraints.is_constrained(r))
                                     constrained.add_index(r);
                                 rows.subtract_set(constrained);
                                 for_each_in_rows(
                                   m,
                                   rows,
                                   none,
                                   numbering,
                                   [&](const types::global_dof_index c) {
                                     return !problem.constraints.is_constrained(c);
                                   },
                                   f);
                               });
    };
    const Spectrum::Result spectrum =
      Spectrum::analyse(A, mass, result.pressure_unknowns, parameters);
    check(MatDestroy(&A));
    result.negative_pivots      = spectrum.negative_pivots;
    result.index                = spectrum.index;
    result.eigenvalues          = spectrum.eigenvalues;
    result.residuals            = spectrum.residuals;
    result.negative_eigenvalues = spectrum.negative_eigenvalues;
    const bool all_pairs        = spectrum.all_pairs;
    for (const auto &values : spectrum.vectors)
      {
        BlockVector  mode = problem.make_vector();
        unsigned int k    = 0;
        for (const auto j : problem.owned_dofs)
          mode(j) = values[k++];
        mode.compress(VectorOperation::insert);
        result.modes.push_back(std::move(mode));
      }

    log << "    stability: index " << result.index << " (" << result.negative_pivots
        << " negative pivots - " << result.pressure_unknowns << " pressure unknowns";
    if (result.zero_pivots > 0)
      log << ", " << result.zero_pivots << " zero pivots: singular";
    log << ")";
    if (!result.eigenvalues.empty())
      {
        log << ", eigenvalues";
        for (const double lambda : result.eigenvalues)
          log << ' ' << std::setprecision(4) << lambda;
        const double worst = *std::max_element(result.residuals.begin(), result.residuals.end());
        log << " (residuals <= " << std::setprecision(2) << worst << ")";
        if (parameters.lowest)
          log << " (the " << parameters.n_eigenvalues << " lowest)";
        else if (!all_pairs)
          log << " (the " << parameters.n_eigenvalues << " nearest " << parameters.shift << ")";
        else if (!result.consistent())
          log << "; WARNING: " << result.negative_eigenvalues
              << " negative eigenvalues computed against the index " << result.index;
      }
    log << ", " << std::setprecision(3) << timer.wall_time() << " s" << std::endl;
    return result;
  }
} // namespace buckle
