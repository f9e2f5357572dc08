// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

#include <buckle/core/material.h>
#include <buckle/fe/problem.h>

namespace buckle
{
  class Scene;

  /** The three parts of the potential energy Pi. */
  struct EnergyParts
  {
    double strain   = 0; // int W dV
    double gravity  = 0; // - int b0 . u dV
    double traction = 0; // - int tau0 . u dA

    double
    total() const
    {
      return strain + gravity + traction;
    }
  };

  /** What an assembly pass saw that Newton must know about. */
  struct AssemblyReport
  {
    double min_J = 1; // smallest det F at a quadrature point
  };

  /**
   * Integrates the weak form on the problem's mesh. The residual at load
   * factor lambda is R = F_int(x) - lambda F_ext with
   *   F_int: (int P : Grad v, -int (J - 1) q)
   * (the constraint row negated so that the Jacobian is symmetric) and the
   * dead load F_ext = int b0 . v + int tau0 . v, assembled once per mesh.
   * Also the potential energy and the pressure mass matrix for the
   * preconditioner.
   */
  class Assembler
  {
  public:
    Assembler(const Problem &problem, const MooneyRivlin &material);

    /**
     * Assemble F_int(x) into @p internal_force and, if @p jacobian is not
     * null, its derivative (the Jacobian of R). @p ghosted_state must hold the
     * locally relevant entries.
     */
    template <typename MatrixType>
    AssemblyReport
    assemble_internal(const BlockVector &ghosted_state,
                      MatrixType        *jacobian,
                      BlockVector       &internal_force) const;

    /** The external (dead) force vector F_ext at full load. */
    void
    assemble_external_force(BlockVector &force) const;

    /** M_p scaled by @p scale into block (1,1) of @p matrix. */
    void
    assemble_pressure_mass(LA::MPI::BlockSparseMatrix &matrix, double scale) const;

    /** Pi and its parts at load factor @p load. */
    EnergyParts
    energy(const BlockVector &ghosted_state, double load) const;

  private:
    const Problem      &problem;
    const MooneyRivlin &material;
  };
} // namespace buckle
