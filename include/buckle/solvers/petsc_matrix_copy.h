// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

#include <buckle/fe/problem.h>

#include <deal.II/base/exceptions.h>

#include <petscmat.h>

#include <cmath>
#include <cstddef>
#include <numeric>
#include <vector>

namespace buckle
{
  /**
   * The DoFs in a numbering PETSc can take: each rank's owned DoFs one
   * contiguous range, in the order of Problem::owned_dofs; the new index of
   * every locally relevant DoF through a ghosted vector. A vector's k-th
   * owned entry in this numbering is the k-th of Problem::owned_dofs.
   */
  struct ContiguousNumbering
  {
    explicit ContiguousNumbering(const Problem &problem);

    PetscInt
    operator()(const dealii::types::global_dof_index i) const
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
   * A copy, as a PETSc AIJ matrix in a ContiguousNumbering, of a matrix of
   * either back end: what PETSc's MUMPS and SLEPc work on (the stability
   * analysis; the Trilinos back end's LDL^T solver). The entries come from a
   * visitor, @p visit(f) calling f(row, column, value) for each entry of the
   * rank's rows (both indices in the numbering); build() makes the matrix,
   * update() writes new values of the same entries, visited in the same
   * order, in place (so that a factorisation's analysis stays valid).
   */
  class PetscMatrixCopy
  {
  public:
    PetscMatrixCopy()                        = default;
    PetscMatrixCopy(const PetscMatrixCopy &) = delete;
    PetscMatrixCopy &
    operator=(const PetscMatrixCopy &) = delete;
    ~PetscMatrixCopy();

    /**
     * Make the matrix of the entries @p visit gives, about
     * @p expected_entries; with @p updatable, keep what update() needs.
     */
    template <typename Entries>
    void
    build(const ContiguousNumbering &numbering,
          std::size_t                expected_entries,
          const Entries             &visit,
          bool                       updatable = false);

    /** Overwrite the values with those @p visit gives now (the same entries). */
    template <typename Entries>
    void
    update(const Entries &visit);

    /** The matrix (still owned here), or nullptr before build(). */
    Mat
    matrix() const
    {
      return A;
    }

    /** Give the matrix away (the caller destroys it), and free the rest. */
    Mat
    release();

  private:
    /** Insert or add (first build) the values row by row and assemble. */
    void
    set_rows(InsertMode mode);

    Mat                      A         = nullptr;
    PetscInt                 first_row = 0;
    std::vector<PetscInt>    start;    // of each local row in columns and values
    std::vector<PetscInt>    position; // of the k-th visited entry
    std::vector<PetscInt>    columns;
    std::vector<PetscScalar> values;
  };

  /** Throw if a PETSc call failed. */
  void
  check_petsc(PetscErrorCode error);

  // The templates.

  /**
   * Call @p f(row, column, value) for the entries of the rank's @p rows of
   * @p m, a block of a matrix whose rows and columns start at @p offset[0]
   * and @p offset[1] of the whole numbering, with the row and column in
   * @p numbering, leaving out the columns @p keep (given the whole
   * numbering's index) rejects. Trilinos: through Epetra's view of each row,
   * each of the rank's columns translated once (deal.II's iterator over a
   * Trilinos row fills a cache for every row it starts); PETSc: through
   * MatGetRow.
   */
  template <typename Keep, typename Visit>
  void
  for_each_in_rows(const LA::MPI::SparseMatrix &m,
                   const dealii::IndexSet      &rows,
                   const dealii::types::global_dof_index (&offset)[2],
                   const ContiguousNumbering &numbering,
                   const Keep                &keep,
                   const Visit               &f)
  {
#ifndef BUCKLE_USE_PETSC
    const Epetra_CrsMatrix &matrix = m.trilinos_matrix();
    std::vector<PetscInt>   column(matrix.NumMyCols());
    for (int k = 0; k < matrix.NumMyCols(); ++k)
      {
        const dealii::types::global_dof_index c = offset[1] + matrix.GCID(k);
        column[k]                               = keep(c) ? numbering(c) : -1;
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
#else
    const Mat matrix = m;
    for (const auto r : rows)
      {
        PetscInt           n       = 0;
        const PetscInt    *columns = nullptr;
        const PetscScalar *values  = nullptr;
        const PetscInt     i       = static_cast<PetscInt>(r);
        check_petsc(MatGetRow(matrix, i, &n, &columns, &values));
        const PetscInt row = numbering(offset[0] + r);
        for (PetscInt k = 0; k < n; ++k)
          {
            const dealii::types::global_dof_index c = offset[1] + columns[k];
            if (keep(c))
              f(row, numbering(c), values[k]);
          }
        check_petsc(MatRestoreRow(matrix, i, &n, &columns, &values));
      }
#endif
  }

  /**
   * Call @p f(row, column, value) for every entry of the rank's rows of the
   * Jacobian (either layout of @p problem), in @p numbering.
   */
  template <typename Visit>
  void
  for_each_jacobian_entry(const Problem             &problem,
                          const ContiguousNumbering &numbering,
                          const Visit               &f)
  {
    const auto every = [](const dealii::types::global_dof_index) { return true; };
    if (problem.use_monolithic_matrix)
      {
        const dealii::types::global_dof_index none[2] = {0, 0};
        for_each_in_rows(
          problem.monolithic_jacobian, problem.owned_dofs, none, numbering, every, f);
        return;
      }
    const dealii::types::global_dof_index start[2] = {0, problem.dofs_per_block[0]};
    for (unsigned int b = 0; b < 2; ++b)
      for (unsigned int c = 0; c < 2; ++c)
        {
          const dealii::types::global_dof_index offset[2] = {start[b], start[c]};
          for_each_in_rows(problem.block_jacobian.block(b, c),
                           problem.owned_partitioning[b],
                           offset,
                           numbering,
                           every,
                           f);
        }
  }

  template <typename Entries>
  void
  PetscMatrixCopy::build(const ContiguousNumbering &numbering,
                         const std::size_t          expected_entries,
                         const Entries             &visit,
                         const bool                 updatable)
  {
    Assert(A == nullptr, dealii::ExcMessage("built already"));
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
    std::vector<PetscInt> diagonal(n, 0), off(n, 0);
    start.assign(n + 1, 0);
    for (std::size_t k = 0; k < entry_row.size(); ++k)
      {
        const PetscInt i = entry_row[k], c = entry_column[k];
        ++start[i + 1];
        (c >= numbering.first && c < numbering.first + n ? diagonal : off)[i]++;
      }
    std::partial_sum(start.begin(), start.end(), start.begin());
    columns.resize(entry_row.size());
    values.resize(entry_row.size());
    position.resize(updatable ? entry_row.size() : 0);
    {
      std::vector<PetscInt> next(start.begin(), start.end() - 1);
      for (std::size_t k = 0; k < entry_row.size(); ++k)
        {
          const PetscInt at = next[entry_row[k]]++;
          if (updatable)
            position[k] = at;
          columns[at] = entry_column[k];
          values[at]  = entry_value[k];
        }
    }
    first_row = numbering.first;
    check_petsc(MatCreateAIJ(numbering.comm,
                             n,
                             n,
                             numbering.n_global,
                             numbering.n_global,
                             0,
                             diagonal.data(),
                             0,
                             off.data(),
                             &A));
    set_rows(ADD_VALUES);
  }

  template <typename Entries>
  void
  PetscMatrixCopy::update(const Entries &visit)
  {
    Assert(A != nullptr && !position.empty(), dealii::ExcMessage("build(..., true) first"));
    std::size_t k = 0;
    visit([&](const PetscInt, const PetscInt, const double v) {
      Assert(k < position.size(), dealii::ExcMessage("more entries than built"));
      values[position[k++]] = v;
    });
    AssertThrow(k == position.size(), dealii::ExcMessage("other entries than built"));
    set_rows(INSERT_VALUES);
  }
} // namespace buckle
