#pragma once

#include <buckle/material.h>
#include <buckle/problem.h>

namespace buckle
{
  class Scene;

  /** The three parts of the potential energy Pi. */
  struct EnergyParts
  {
    double strain    = 0; // int W dV
    double gravity   = 0; // - int b0 . u dV
    double traction  = 0; // - int tau0 . u dA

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
   * Integrates the weak form on the problem's mesh: the residual
   *   R_u = int P : Grad v - int b0 . v - int tau0 . v,
   *   R_p = -int (J - 1) q
   * (the constraint row negated so that the Jacobian is symmetric), its
   * Jacobian, the potential energy and the pressure mass matrix for the
   * preconditioner. All loads are scaled by the load factor.
   */
  class Assembler
  {
  public:
    Assembler(const Problem &problem, const MooneyRivlin &material);

    /**
     * Assemble R(x) into @p residual and, if @p jacobian is not null, dR/dx.
     * @p ghosted_state must hold the locally relevant entries.
     */
    template <typename MatrixType>
    AssemblyReport
    assemble(const BlockVector &ghosted_state,
             double             load,
             MatrixType *       jacobian,
             BlockVector &      residual) const;

    /** The external force vector at full load (for relative tolerances). */
    void
    assemble_external_force(BlockVector &force) const;

    /** M_p scaled by @p scale into block (1,1) of @p matrix. */
    void
    assemble_pressure_mass(LA::BlockSparseMatrix &matrix, double scale) const;

    /** Pi and its parts at load factor @p load. */
    EnergyParts
    energy(const BlockVector &ghosted_state, double load) const;

  private:
    const Problem &     problem;
    const MooneyRivlin &material;
  };
} // namespace buckle
