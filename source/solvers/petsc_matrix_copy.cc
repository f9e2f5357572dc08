// SPDX-License-Identifier: LGPL-2.1-or-later
#include <buckle/solvers/petsc_matrix_copy.h>

#include <deal.II/base/mpi.h>
#include <deal.II/lac/exceptions.h>

namespace buckle
{
  using namespace dealii;

  void
  check_petsc(const PetscErrorCode error)
  {
    AssertThrow(error == 0, ExcPETScError(error));
  }

  ContiguousNumbering::ContiguousNumbering(const Problem &problem)
    : comm(problem.comm)
    , n_local(problem.owned_dofs.n_elements())
  {
    PetscInt local = n_local;
    check_petsc(MPI_Exscan(&local, &first, 1, MPIU_INT, MPI_SUM, comm));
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

  PetscMatrixCopy::~PetscMatrixCopy()
  {
    if (A != nullptr)
      MatDestroy(&A);
  }

  Mat
  PetscMatrixCopy::release()
  {
    Mat matrix = A;
    A          = nullptr;
    // No update() after this: the copies of the entries go before the
    // caller factorises the matrix.
    for (auto *v : {&start, &position, &columns})
      std::vector<PetscInt>().swap(*v);
    std::vector<PetscScalar>().swap(values);
    return matrix;
  }

  void
  PetscMatrixCopy::set_rows(const InsertMode mode)
  {
    const PetscInt n = static_cast<PetscInt>(start.size()) - 1;
    for (PetscInt i = 0; i < n; ++i)
      {
        const PetscInt row = first_row + i;
        check_petsc(MatSetValues(A,
                                 1,
                                 &row,
                                 start[i + 1] - start[i],
                                 columns.data() + start[i],
                                 values.data() + start[i],
                                 mode));
      }
    check_petsc(MatAssemblyBegin(A, MAT_FINAL_ASSEMBLY));
    check_petsc(MatAssemblyEnd(A, MAT_FINAL_ASSEMBLY));
    check_petsc(MatSetOption(A, MAT_SYMMETRIC, PETSC_TRUE));
  }
} // namespace buckle
