// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

// The linear algebra back end, chosen once for the whole program by CMake's
// BUCKLE_LINEAR_ALGEBRA (Trilinos, the default, or PETSc), as deal.II's
// step-40 and step-55 choose it. Code outside the linear solvers names only
// LA::MPI (vectors, matrices, Jacobi) and BlockVector.

#include <deal.II/base/config.h>
#include <deal.II/lac/generic_linear_algebra.h>

#ifdef BUCKLE_USE_PETSC
#  include <deal.II/lac/petsc_block_sparse_matrix.h>
#  include <deal.II/lac/petsc_block_vector.h>
#  include <deal.II/lac/petsc_precondition.h>
#  include <deal.II/lac/petsc_sparse_matrix.h>
#  include <deal.II/lac/petsc_vector.h>
#else
#  include <deal.II/lac/trilinos_block_sparse_matrix.h>
#  include <deal.II/lac/trilinos_parallel_block_vector.h>
#  include <deal.II/lac/trilinos_precondition.h>
#  include <deal.II/lac/trilinos_sparse_matrix.h>
#  include <deal.II/lac/trilinos_vector.h>
#endif

namespace buckle
{
#ifdef BUCKLE_USE_PETSC
  namespace LA = dealii::LinearAlgebraPETSc;
#else
  namespace LA = dealii::LinearAlgebraTrilinos;
#endif
  using BlockVector = LA::MPI::BlockVector;
} // namespace buckle
