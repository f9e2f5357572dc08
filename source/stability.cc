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

    /**
     * Call @p f(column, value) for every entry of row @p r (locally owned) of
     * @p m. Never steps an iterator past the row's end: deal.II's end(r) and
     * the step beyond a row visit row r + 1, which another rank may own.
     */
#ifndef BUCKLE_USE_PETSC
    /**
     * The same for a Trilinos matrix, through Epetra's view of the row:
     * deal.II's iterator over a Trilinos row fills a cache for every row it
     * starts (most of the analysis's time on the default disc).
     */
    template <typename Visit>
    void
    for_each_in_row(const TrilinosWrappers::SparseMatrix &m,
                    const types::global_dof_index         r,
                    const Visit                          &f)
    {
      const Epetra_CrsMatrix &matrix = m.trilinos_matrix();
      int                     n      = 0;
      double                 *values = nullptr;
      int                    *local  = nullptr;
      matrix.ExtractMyRowView(matrix.LRID(static_cast<int>(r)), n, values, local);
      for (int k = 0; k < n; ++k)
        f(static_cast<types::global_dof_index>(matrix.GCID(local[k])), values[k]);
    }
#endif

    template <typename Matrix, typename Visit>
    void
    for_each_in_row(const Matrix &m, const types::global_dof_index r, const Visit &f)
    {
      const unsigned int n = m.row_length(r);
      if (n == 0)
        return;
      auto it = m.begin(r);
      for (unsigned int k = 0; k < n; ++k)
        {
          f(it->column(), it->value());
          if (k + 1 < n)
            ++it;
        }
    }

    /** Call @p f(row, column, value) for every entry of the rank's rows of the Jacobian. */
    template <typename Visit>
    void
    for_each_jacobian_entry(const Problem &problem, const Visit &f)
    {
      if (problem.use_monolithic_matrix)
        {
          for (const auto r : problem.owned_dofs)
            for_each_in_row(problem.monolithic_jacobian, r, [&](const auto c, const double v) {
              f(r, c, v);
            });
          return;
        }
      const types::global_dof_index offset[2] = {0, problem.dofs_per_block[0]};
      for (unsigned int b = 0; b < 2; ++b)
        for (const auto r : problem.owned_partitioning[b])
          for (unsigned int c = 0; c < 2; ++c)
            {
              for_each_in_row(problem.block_jacobian.block(b, c),
                              r,
                              [&](const auto column, const double v) {
                                f(offset[b] + r, offset[c] + column, v);
                              });
            }
    }

    /**
     * A PETSc matrix in @p numbering of the entries @p visit gives, each
     * row's entries in turn (@p visit(f) calls f(row, column, value)).
     */
    template <typename Entries>
    Mat
    make_petsc_matrix(const ContiguousNumbering &numbering, const Entries &visit)
    {
      std::vector<std::vector<std::pair<PetscInt, PetscScalar>>> rows(numbering.n_local);
      visit([&](const types::global_dof_index r, const types::global_dof_index c, const double v) {
        rows[numbering(r) - numbering.first].emplace_back(numbering(c), v);
      });
      std::vector<PetscInt> diagonal(numbering.n_local, 0), off(numbering.n_local, 0);
      for (PetscInt i = 0; i < numbering.n_local; ++i)
        for (const auto &[c, v] : rows[i])
          (c >= numbering.first && c < numbering.first + numbering.n_local ? diagonal : off)[i]++;
      Mat A;
      check(MatCreateAIJ(numbering.comm,
                         numbering.n_local,
                         numbering.n_local,
                         numbering.n_global,
                         numbering.n_global,
                         0,
                         diagonal.data(),
                         0,
                         off.data(),
                         &A));
      std::vector<PetscInt>    columns;
      std::vector<PetscScalar> values;
      for (PetscInt i = 0; i < numbering.n_local; ++i)
        {
          columns.clear();
          values.clear();
          for (const auto &[c, v] : rows[i])
            {
              columns.push_back(c);
              values.push_back(v);
            }
          const PetscInt row = numbering.first + i;
          check(
            MatSetValues(A, 1, &row, columns.size(), columns.data(), values.data(), ADD_VALUES));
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
    level.system.evaluate(x, 1.0, true); // the Jacobian at x
    const ContiguousNumbering numbering(problem);
    Mat                       A =
      make_petsc_matrix(numbering, [&](const auto &f) { for_each_jacobian_entry(problem, f); });

    result.computed          = true;
    result.pressure_unknowns = problem.dofs_per_block[Problem::p_block];
    // The displacement mass, zero on the constrained DoFs (their eigenvalues
    // are then infinite and never computed).
    const auto mass = [&]() {
      DeflationNorm::Parameters l2;
      l2.type      = "L2";
      l2.normalise = false;
      const DeflationNorm norm(l2, problem);
      return make_petsc_matrix(numbering, [&](const auto &f) {
        const auto &m = norm.gram_matrix().block(0, 0);
        for (const auto r : problem.owned_partitioning[0])
          if (!problem.constraints.is_constrained(r))
            for_each_in_row(m, r, [&](const auto c, const double v) {
              if (!problem.constraints.is_constrained(c))
                f(r, c, v);
            });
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
