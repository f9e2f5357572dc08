// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

#include <buckle/core/material.h>

#include <deal.II/base/aligned_vector.h>
#include <deal.II/base/tensor.h>
#include <deal.II/base/vectorization.h>
#include <deal.II/matrix_free/evaluation_flags.h>

#include <cstddef>

namespace buckle
{
  /**
   * The linearisation of the Mooney-Rivlin stress at the quadrature points of
   * a matrix-free operator, one entry a cell batch and quadrature point
   * (vectorised over the batch's lanes): from the state's displacement
   * gradient Grad w and pressure p, with F = F_p + Grad w, it keeps the
   * tangent A = dP/dF (its 45 independent numbers under the major symmetry
   * A_iIkK = A_kKiI) and J F^-T (cached), or F and p only, A : G recomputed
   * in every product from MooneyRivlin::tangent's formula (recomputed).
   * Shared by the matrix-free Jacobian and the multigrid's level operators;
   * it knows nothing of meshes or vectors.
   */
  class QuadratureTangent
  {
  public:
    using Number = dealii::VectorizedArray<double>;

    enum class Storage
    {
      cached,
      recomputed
    };

    /** @p prestretch_gradient is F_p - I. */
    QuadratureTangent(const MooneyRivlin         &material,
                      const dealii::Tensor<2, 3> &prestretch_gradient);

    /** Make room for @p n_points entries kept as @p storage says. */
    void
    reinit(std::size_t n_points, Storage storage);

    /**
     * Linearise entry @p index at Grad w = @p grad_w and p = @p p; lanes from
     * @p n_lanes on (no cell) get the prestretched, unstressed state F_p, p = 0.
     */
    void
    set(std::size_t                         index,
        const dealii::Tensor<2, 3, Number> &grad_w,
        const Number                       &p,
        unsigned int                        n_lanes);

    /**
     * reinit() and set() at every quadrature point of every cell batch of
     * the integrators' MatrixFree, from the state @p u (read by @p phi_u,
     * constrained entries as stored) and @p p (by @p phi_p); both vectors
     * with their ghost entries up to date.
     */
    template <typename IntegratorU, typename IntegratorP, typename VectorType>
    void
    set_all(IntegratorU      &phi_u,
            IntegratorP      &phi_p,
            const VectorType &u,
            const VectorType &p,
            Storage           storage)
    {
      const auto        &data     = phi_u.get_matrix_free();
      const unsigned int n_q      = phi_u.n_q_points;
      const unsigned int n_blocks = data.n_cell_batches();
      reinit(std::size_t(n_blocks) * n_q, storage);
      for (unsigned int cell = 0; cell < n_blocks; ++cell)
        {
          phi_u.reinit(cell);
          phi_p.reinit(cell);
          phi_u.read_dof_values_plain(u);
          phi_u.evaluate(dealii::EvaluationFlags::gradients);
          phi_p.read_dof_values_plain(p);
          phi_p.evaluate(dealii::EvaluationFlags::values);
          const unsigned int n_lanes = data.n_active_entries_per_cell_batch(cell);
          for (unsigned int q = 0; q < n_q; ++q)
            set(std::size_t(cell) * n_q + q, phi_u.get_gradient(q), phi_p.get_value(q), n_lanes);
        }
    }

    /** J F^-T at entry @p index and, if @p with_tangent, A : @p G. */
    void
    apply(std::size_t                         index,
          bool                                with_tangent,
          const dealii::Tensor<2, 3, Number> &G,
          dealii::Tensor<2, 3, Number>       &A_G,
          dealii::Tensor<2, 3, Number>       &JH) const;

    /** A : @p G at entry @p index. */
    dealii::Tensor<2, 3, Number>
    apply(std::size_t index, const dealii::Tensor<2, 3, Number> &G) const;

    Storage
    storage() const
    {
      return kept_storage;
    }

    /** Bytes of the kept data. */
    std::size_t
    memory_consumption() const;

  private:
    const MooneyRivlin  &material;
    dealii::Tensor<2, 3> F_p;
    double               c1 = 0, c2 = 0;
    Storage              kept_storage = Storage::cached;

    dealii::AlignedVector<dealii::Tensor<1, 45, Number>> cached_tangent;
    dealii::AlignedVector<dealii::Tensor<2, 3, Number>>  cached_JH;
    dealii::AlignedVector<dealii::Tensor<2, 3, Number>>  stored_F;
    dealii::AlignedVector<Number>                        stored_p;
  };
} // namespace buckle
