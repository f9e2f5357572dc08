// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

#include <buckle/core/linear_algebra.h>
#include <buckle/core/material.h>
#include <buckle/fe/problem.h>
#include <buckle/solvers/quadrature_tangent.h>

#include <deal.II/base/aligned_vector.h>
#include <deal.II/base/index_set.h>
#include <deal.II/base/tensor.h>
#include <deal.II/base/vectorization.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/la_parallel_block_vector.h>
#include <deal.II/lac/la_parallel_vector.h>
#include <deal.II/matrix_free/matrix_free.h>

#include <cstddef>
#include <utility>
#include <vector>

namespace buckle
{
  /**
   * The Jacobian of the mixed (u, p) problem applied without a matrix
   * (deal.II's MatrixFree and FEEvaluation, sum factorisation, vectorised over
   * cells): for Krylov methods and block preconditioners that would otherwise
   * need the assembled Jacobian only for its products. On the vectors of the
   * problem's DoFHandler it equals Assembler::assemble_internal's block
   * Jacobian times a vector to round-off, constrained rows included: such a
   * row is the diagonal entry AffineConstraints puts there (the sum over
   * the cells at the DoF of |cell matrix diagonal|), times the vector's entry.
   *
   * MatrixFree needs each rank's DoFs in one contiguous range, which the
   * problem's block-wise numbering is not in parallel; so the operator keeps
   * its own two DoFHandlers (Qk^3 and Q(k-1), numbered rank by rank) and the
   * problem's constraints translated onto them, and converts vectors entry by
   * entry. Polynomial degree 2 only (the templates are instantiated for
   * it). It does not assemble, precondition or solve, and holds no loads (dead
   * loads have no Jacobian).
   */
  class MatrixFreeJacobian
  {
  public:
    /**
     * What set_state() keeps at each quadrature point (QuadratureTangent):
     * the tangent and J F^-T (cached), or F and p only (recomputed).
     */
    using TangentStorage = QuadratureTangent::Storage;
    using VectorType     = dealii::LinearAlgebra::distributed::Vector<double>;

    MatrixFreeJacobian(const Problem      &problem,
                       const MooneyRivlin &material,
                       TangentStorage      storage = TangentStorage::cached);

    /** Build the DoFHandlers, constraints and MatrixFree on the problem's current mesh. */
    void
    reinit();

    /** Choose the storage; applies from the next set_state(). */
    void
    set_tangent_storage(TangentStorage storage);

    /**
     * Linearise at @p ghosted_state (locally relevant entries, as
     * Assembler::assemble_internal takes it): the quadrature-point data and
     * the constrained rows' diagonal.
     */
    void
    set_state(const BlockVector &ghosted_state);

    /** dst = J src, both owned (non-ghosted) vectors of the problem. */
    void
    vmult(BlockVector &dst, const BlockVector &src) const;

    /** dst = A src with A the (u, u) block of J (constrained rows: their diagonal). */
    void
    vmult_displacement(LA::MPI::Vector &dst, const LA::MPI::Vector &src) const;

    /** dst = B^T src: the (u, p) block of J on a pressure vector (zero on constrained rows). */
    void
    vmult_pressure_coupling(LA::MPI::Vector &dst, const LA::MPI::Vector &src) const;

    /** The displacement DoFHandler (FE_Q(2)^3, numbered rank by rank; with level DoFs if the
     * triangulation keeps the multigrid hierarchy). */
    const dealii::DoFHandler<3> &
    displacement_dof_handler() const
    {
      return dof_handler_u;
    }

    /** The pressure DoFHandler (FE_Q(1), numbered as the displacement one). */
    const dealii::DoFHandler<3> &
    pressure_dof_handler() const
    {
      return dof_handler_p;
    }

    /**
     * The owned entries of @p src (block @p block of a problem vector) into
     * @p dst, a vector of this operator's numbering of that block (owned
     * entries set, ghosts untouched).
     */
    void
    to_own_numbering(const LA::MPI::Vector &src, unsigned int block, VectorType &dst) const;

    /** The inverse of to_own_numbering(). */
    void
    from_own_numbering(const VectorType &src, unsigned int block, LA::MPI::Vector &dst) const;

    /**
     * The displacement block's locally owned constrained DoFs (local
     * positions in the own numbering) and their diagonal entries.
     */
    const std::vector<unsigned int> &
    constrained_displacement_positions() const
    {
      return constrained_positions[0];
    }

    const std::vector<double> &
    constrained_displacement_diagonal() const
    {
      return constrained_diagonal[0];
    }

    /** Bytes of the quadrature-point data set_state() keeps. */
    std::size_t
    quadrature_data_memory() const;

    /** The MatrixFree object (for preconditioners that want its DoFHandlers). */
    const dealii::MatrixFree<3, double> &
    matrix_free() const
    {
      return data;
    }

  private:
    using BlockVectorType = dealii::LinearAlgebra::distributed::BlockVector<double>;
    using Number          = dealii::VectorizedArray<double>;
    using CellRange       = std::pair<unsigned int, unsigned int>;

    /** Which operator blocks a cell loop applies. */
    enum class Part
    {
      full,
      displacement,
      pressure_coupling
    };

    template <int degree>
    void
    evaluate_state(const BlockVectorType &state);

    template <int degree>
    void
    apply_cells(Part                   part,
                BlockVectorType       &dst,
                const BlockVectorType &src,
                const CellRange       &cells) const;

    void
    build_index_maps();

    void
    translate_constraints();

    void
    compute_constrained_diagonal(const BlockVector &ghosted_state);

    void
    apply(Part part) const;

    void
    copy_in(const LA::MPI::Vector &src, unsigned int block) const;

    void
    copy_out(LA::MPI::Vector &dst, unsigned int block) const;

    const Problem      &problem;
    const MooneyRivlin &material;
    TangentStorage      storage;
    QuadratureTangent   tangent;

    dealii::FESystem<3>               fe_u;
    dealii::FE_Q<3>                   fe_p;
    dealii::DoFHandler<3>             dof_handler_u;
    dealii::DoFHandler<3>             dof_handler_p;
    dealii::AffineConstraints<double> constraints_u;
    dealii::AffineConstraints<double> constraints_p;
    dealii::MatrixFree<3, double>     data;
    dealii::IndexSet                  owned_here[2];
    dealii::IndexSet                  relevant_here[2];

    /** Per block: the problem's block-local owned indices and their local positions here. */
    std::vector<dealii::types::global_dof_index> owned_indices[2];
    std::vector<unsigned int>                    local_positions[2];
    /** The problem's locally relevant DoFs (by their place in relevant_dofs), numbered here. */
    std::vector<dealii::types::global_dof_index> relevant_to_here;

    /** Locally owned constrained DoFs (local positions, per block) and their diagonal. */
    std::vector<unsigned int> constrained_positions[2];
    std::vector<double>       constrained_diagonal[2];

    mutable BlockVectorType     src_here;
    mutable BlockVectorType     dst_here;
    mutable std::vector<double> buffer;
  };
} // namespace buckle
