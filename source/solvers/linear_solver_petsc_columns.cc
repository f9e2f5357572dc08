// SPDX-License-Identifier: LGPL-2.1-or-later
#include <buckle/core/gram_schmidt.h>
#include <buckle/solvers/linear_solver_petsc_columns.h>

#include <deal.II/base/mpi.h>

#include <cmath>

namespace buckle
{
  using namespace dealii;
  using PETScTools::check;

  void
  PETScTools::orthonormalise(std::vector<Vec> &vectors)
  {
    GramSchmidt::orthonormalise(
      vectors,
      [](const Vec &v, const Vec &b) {
        PetscScalar dot;
        check(VecDot(v, b, &dot));
        return dot;
      },
      [](Vec &v, const double c, const Vec &b) { check(VecAXPY(v, -c, b)); },
      [](Vec &v) { check(VecNormalize(v, nullptr)); });
  }

  PETScColumnLevel::~PETScColumnLevel()
  {
    MatDestroy(&prolongator);
    MatDestroy(&coarse);
    for (auto &v : modes)
      VecDestroy(&v);
  }

  namespace
  {
    /**
     * The owned nodes of each aggregate: the pieces of columns on this rank,
     * each piece with fewer unknowns than modes joined to the nearest whole
     * one. InputError-like failure (on every rank) if a rank has only pieces.
     */
    std::vector<std::vector<unsigned int>>
    aggregates(const MPI_Comm                            comm,
               const unsigned int                        n_modes,
               const std::vector<int>                   &node_column,
               const std::array<std::vector<double>, 3> &node_coordinates)
    {
      std::vector<std::vector<unsigned int>> pieces;
      for (unsigned int k = 0; k < node_column.size(); ++k)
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
      // on every rank, or the others would wait in the collective calls after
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
      std::vector<std::vector<unsigned int>> result;
      for (const unsigned int p : whole)
        result.push_back(pieces[p]);
      return result;
    }

    /**
     * B = Q R of the modes' @p rows of one aggregate (modified Gram-Schmidt,
     * twice); a dependent mode is replaced in Q by the unit vector that keeps
     * most of itself when orthogonalised (one exists, as the rows outnumber
     * the vectors placed so far). Q[j] is the j-th column.
     */
    void
    aggregate_qr(const unsigned int                n_modes,
                 const std::size_t                 n_owned,
                 const std::vector<double>        &modes,
                 const std::vector<unsigned int>  &rows,
                 std::vector<std::vector<double>> &Q,
                 std::vector<std::vector<double>> &R)
    {
      const std::size_t n_rows = rows.size();
      const auto        dot = [n_rows](const std::vector<double> &a, const std::vector<double> &b) {
        double d = 0;
        for (std::size_t i = 0; i < n_rows; ++i)
          d += a[i] * b[i];
        return d;
      };
      const auto subtract =
        [n_rows](std::vector<double> &v, const double c, const std::vector<double> &b) {
          for (std::size_t i = 0; i < n_rows; ++i)
            v[i] -= c * b[i];
        };
      Q.assign(n_modes, std::vector<double>(n_rows));
      R.assign(n_modes, std::vector<double>(n_modes, 0.0));
      for (unsigned int j = 0; j < n_modes; ++j)
        {
          std::vector<double> &q = Q[j];
          for (std::size_t i = 0; i < n_rows; ++i)
            q[i] = modes[j * n_owned + rows[i]];
          const double        norm0 = std::sqrt(dot(q, q));
          std::vector<double> r(n_modes, 0.0);
          GramSchmidt::orthogonalise(q, Q, j, dot, subtract, 2, &r);
          double norm = std::sqrt(dot(q, q));
          if (norm > 1e-10 * norm0 && norm > 0)
            {
              for (unsigned int l = 0; l < j; ++l)
                R[l][j] = r[l];
              R[j][j] = norm;
            }
          else
            {
              for (unsigned int l = 0; l < j; ++l)
                R[l][j] = r[l];
              std::vector<double> best;
              norm = 0;
              for (std::size_t t = 0; t < n_rows; ++t)
                {
                  std::vector<double> e(n_rows, 0.0);
                  e[t] = 1.0;
                  GramSchmidt::orthogonalise(e, Q, j, dot, subtract, 2);
                  const double remaining = std::sqrt(dot(e, e));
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
    }
  } // namespace

  std::unique_ptr<PETScColumnLevel>
  PETScColumnLevel::make(const MPI_Comm                            comm,
                         const Mat                                 A,
                         const unsigned int                        n_modes,
                         const std::vector<double>                &modes,
                         const std::vector<int>                   &node_column,
                         const std::array<std::vector<double>, 3> &node_coordinates)
  {
    const std::size_t                            n_owned = 3 * node_column.size();
    const std::vector<std::vector<unsigned int>> nodes =
      aggregates(comm, n_modes, node_column, node_coordinates);

    auto           level        = std::make_unique<PETScColumnLevel>();
    const PetscInt n_local      = n_modes * nodes.size();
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
    level->coordinates.assign(3 * nodes.size(), 0.0);

    std::vector<std::vector<double>> Q, R;
    std::vector<PetscInt>            columns(n_modes);
    std::vector<PetscScalar>         values(n_modes);
    for (unsigned int a = 0; a < nodes.size(); ++a)
      {
        std::vector<unsigned int> rows;
        for (const unsigned int k : nodes[a])
          for (unsigned int d = 0; d < 3; ++d)
            rows.push_back(3 * k + d);
        aggregate_qr(n_modes, n_owned, modes, rows, Q, R);
        for (unsigned int j = 0; j < n_modes; ++j)
          columns[j] = first_column + n_modes * a + j;
        for (std::size_t i = 0; i < rows.size(); ++i)
          {
            const PetscInt row = first_row + rows[i];
            for (unsigned int j = 0; j < n_modes; ++j)
              values[j] = Q[j][i];
            check(MatSetValues(P, 1, &row, n_modes, columns.data(), values.data(), INSERT_VALUES));
          }
        for (unsigned int j = 0; j < n_modes; ++j)
          for (unsigned int i = 0; i < n_modes; ++i)
            coarse_modes[j][n_modes * a + i] = R[i][j];
        for (const unsigned int k : nodes[a])
          for (unsigned int d = 0; d < 3; ++d)
            level->coordinates[3 * a + d] += node_coordinates[d][k] / nodes[a].size();
      }
    check(MatAssemblyBegin(P, MAT_FINAL_ASSEMBLY));
    check(MatAssemblyEnd(P, MAT_FINAL_ASSEMBLY));
    for (unsigned int j = 0; j < n_modes; ++j)
      check(VecRestoreArray(level->modes[j], &coarse_modes[j]));
    PETScTools::orthonormalise(level->modes);
    return level;
  }
} // namespace buckle
