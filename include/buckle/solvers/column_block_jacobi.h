// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

#include <deal.II/base/index_set.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/lac/la_parallel_vector.h>
#include <deal.II/matrix_free/fe_evaluation.h>
#include <deal.II/matrix_free/matrix_free.h>

#include <cstddef>
#include <functional>
#include <vector>

namespace buckle
{
  /**
   * Block Jacobi by columns through the sheet's thickness, the line smoother
   * of thin domains: the locally owned displacement DoFs of a mesh level that
   * share their support point's (x, y) form one block (all three components,
   * every node through the thickness), whose entries of the level operator
   * are computed cell by cell from the operator's cell product and inverted
   * densely. On elements many times wider than thick the through-thickness
   * couplings dominate the operator; point Jacobi leaves them to the
   * smoother's iterations, this solves them exactly. DoFs in @p constrained
   * act as the identity. A mesh without layers (the z coordinates of its
   * support points not on a few planes) gets blocks of one node's three
   * components. It smooths nothing by itself: it is the preconditioner of a
   * Chebyshev smoother (vmult()).
   */
  class ColumnBlockJacobi
  {
  public:
    using VectorType = dealii::LinearAlgebra::distributed::Vector<double>;
    using Integrator = dealii::FEEvaluation<3, 2, 3, 3, double>;
    /** The operator's product on one cell batch's DoF values, in place. */
    using CellOperation = std::function<void(Integrator &)>;

    /**
     * The blocks of the operator whose cell product is @p cell_operation on
     * @p data's DoF index 0 (a FE_Q(2)^3 on a mesh level or the active mesh),
     * support points by @p mapping.
     */
    void
    initialize(const dealii::MatrixFree<3, double> &data,
               const dealii::Mapping<3>            &mapping,
               const dealii::IndexSet              &constrained,
               const CellOperation                 &cell_operation);

    /** dst = the inverse blocks times src. */
    void
    vmult(VectorType &dst, const VectorType &src) const;

    /** The largest block's size (DoFs). */
    unsigned int
    max_block_size() const;

    /** Bytes of the inverted blocks. */
    std::size_t
    memory_consumption() const;

  private:
    /** Local (owned) indices of each block's DoFs, block after block. */
    std::vector<unsigned int> block_dofs;
    /** Start of each block in block_dofs (and its end: the next start). */
    std::vector<unsigned int> block_start;
    /** Start of each block's inverse (row-major) in inverses. */
    std::vector<std::size_t> inverse_start;
    std::vector<double>      inverses;
  };
} // namespace buckle
