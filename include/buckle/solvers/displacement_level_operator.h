// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

#include <buckle/core/linear_algebra.h>
#include <buckle/core/material.h>
#include <buckle/solvers/column_block_jacobi.h>
#include <buckle/solvers/quadrature_tangent.h>

#include <deal.II/base/index_set.h>
#include <deal.II/base/tensor.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/la_parallel_vector.h>
#include <deal.II/matrix_free/fe_evaluation.h>
#include <deal.II/matrix_free/matrix_free.h>
#include <deal.II/matrix_free/operators.h>

#include <cstddef>
#include <memory>

namespace buckle
{
  /**
   * The displacement block A of the Jacobian, A du = int (A(F, p) : Grad du)
   * : Grad v, on one level of a multigrid hierarchy, matrix-free: the
   * MatrixFree object holds the level's displacement (FE_Q(2)^3, DoF index
   * 0) and pressure (FE_Q(1), index 1) DoFs, the tangent is cached from the
   * level's state (QuadratureTangent). Rows of DoFs constrained on the level
   * act as the identity (MatrixFreeOperators::Base). Besides the products it
   * gives the diagonal and the column blocks (for Jacobi-type smoothers) and the assembled matrix
   * (for the coarse solve); it does not smooth, transfer or solve.
   */
  class DisplacementLevelOperator
    : public dealii::MatrixFreeOperators::Base<3,
                                               dealii::LinearAlgebra::distributed::Vector<double>>
  {
  public:
    using VectorType = dealii::LinearAlgebra::distributed::Vector<double>;
    using Number     = dealii::VectorizedArray<double>;

    DisplacementLevelOperator() = default;

    /** Material and prestretch gradient F_p - I; call before set_state(). */
    void
    set_material(const MooneyRivlin &material, const dealii::Tensor<2, 3> &prestretch_gradient);

    /**
     * Linearise at the level state (@p u, @p p: vectors of the MatrixFree's
     * DoF index 0 and 1 with their ghost entries up to date).
     */
    void
    set_state(const VectorType &u, const VectorType &p);

    /** The inverse diagonal (1 on constrained rows) for get_matrix_diagonal_inverse(). */
    void
    compute_diagonal() override;

    /**
     * The operator as a matrix (sparsity set up by the caller) through
     * @p constraints, the level constraints: a constrained row is the
     * positive diagonal entry AffineConstraints puts there.
     */
    void
    compute_matrix(LA::MPI::SparseMatrix                   &matrix,
                   const dealii::AffineConstraints<double> &constraints) const;

    /**
     * The operator's column blocks into @p blocks (ColumnBlockJacobi;
     * @p constrained: the level's constrained DoFs).
     */
    void
    compute_column_blocks(ColumnBlockJacobi        &blocks,
                          const dealii::Mapping<3> &mapping,
                          const dealii::IndexSet   &constrained) const;

    /** Bytes of the quadrature-point data. */
    std::size_t
    quadrature_data_memory() const;

  private:
    using Integrator = dealii::FEEvaluation<3, 2, 3, 3, double>;

    void
    apply_add(VectorType &dst, const VectorType &src) const override;

    void
    local_apply(const dealii::MatrixFree<3, double>         &data,
                VectorType                                  &dst,
                const VectorType                            &src,
                const std::pair<unsigned int, unsigned int> &cells) const;

    /** The cell's product on the integrator's DoF values (diagonal and matrix). */
    void
    local_compute(Integrator &phi) const;

    std::unique_ptr<QuadratureTangent> tangent;
  };
} // namespace buckle
