// SPDX-License-Identifier: LGPL-2.1-or-later
// The PETSc back end's column level of the AMG (PETSc builds only).
#pragma once

#include <deal.II/base/exceptions.h>
#include <deal.II/lac/exceptions.h>

#include <petscmat.h>
#include <petscvec.h>

#include <array>
#include <memory>
#include <vector>

namespace buckle
{
  namespace PETScTools
  {
    /** Throw deal.II's PETSc exception if @p error is set. */
    inline void
    check(const PetscErrorCode error)
    {
      AssertThrow(error == 0, dealii::ExcPETScError(error));
    }

    /** Orthonormalise @p vectors in turn (PETSc asks for an orthonormal near-null space). */
    void
    orthonormalise(std::vector<Vec> &vectors);
  } // namespace PETScTools

  /**
   * The first coarsening of the AMG with 'AMG column aggregation' (PCML
   * cannot take user aggregates, so the PETSc back end makes this level
   * itself and hands the coarse operator to ML): aggregates made of whole
   * through-thickness columns, the tentative prolongator whose block on an
   * aggregate is the near-null space's modes there, orthonormalised (B = Q R;
   * where the modes are dependent, as the rotation about the column's axis is
   * on a column, Q is completed with further orthonormal vectors), the coarse
   * level's near-null space (the R blocks) and the aggregates' centres as its
   * node coordinates. Each aggregate has one coarse unknown per mode; a piece
   * of a column with fewer unknowns than modes (where the partition cuts a
   * column) joins the rank's nearest whole column. It does not smooth.
   */
  struct PETScColumnLevel
  {
    Mat                    prolongator = nullptr;
    Mat                    coarse      = nullptr; // P^T A P, for the current Jacobian
    std::vector<Vec>       modes;
    std::vector<PetscReal> coordinates;

    PETScColumnLevel()                         = default;
    PETScColumnLevel(const PETScColumnLevel &) = delete;
    PETScColumnLevel &
    operator=(const PETScColumnLevel &) = delete;
    ~PETScColumnLevel();

    /**
     * Build the level of the displacement matrix @p A (3 rows per node, the
     * rank's rows contiguous): @p n_modes near-null-space modes stored mode
     * after mode over the owned rows in @p modes, the column of each owned
     * node in @p node_column (negative: none), the nodes' coordinates.
     */
    static std::unique_ptr<PETScColumnLevel>
    make(MPI_Comm                                  comm,
         Mat                                       A,
         unsigned int                              n_modes,
         const std::vector<double>                &modes,
         const std::vector<int>                   &node_column,
         const std::array<std::vector<double>, 3> &node_coordinates);
  };
} // namespace buckle
