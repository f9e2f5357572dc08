// SPDX-License-Identifier: LGPL-2.1-or-later
#include <buckle/solvers/displacement_level_operator.h>

#include <deal.II/lac/diagonal_matrix.h>
#include <deal.II/matrix_free/tools.h>

#include <cmath>

namespace buckle
{
  using namespace dealii;

  void
  DisplacementLevelOperator::set_material(const MooneyRivlin &material,
                                          const Tensor<2, 3> &prestretch_gradient)
  {
    tangent = std::make_unique<QuadratureTangent>(material, prestretch_gradient);
  }

  void
  DisplacementLevelOperator::set_state(const VectorType &u, const VectorType &p)
  {
    const MatrixFree<3, double>     &mf = *this->data;
    FEEvaluation<3, 2, 3, 3, double> phi_u(mf, 0, 0);
    FEEvaluation<3, 1, 3, 1, double> phi_p(mf, 1, 0);
    tangent->set_all(phi_u, phi_p, u, p, QuadratureTangent::Storage::cached);
  }

  void
  DisplacementLevelOperator::local_compute(Integrator &phi) const
  {
    const std::size_t first = std::size_t(phi.get_current_cell_index()) * phi.n_q_points;
    phi.evaluate(EvaluationFlags::gradients);
    for (unsigned int q = 0; q < phi.n_q_points; ++q)
      phi.submit_gradient(tangent->apply(first + q, phi.get_gradient(q)), q);
    phi.integrate(EvaluationFlags::gradients);
  }

  void
  DisplacementLevelOperator::local_apply(const MatrixFree<3, double>                 &mf,
                                         VectorType                                  &dst,
                                         const VectorType                            &src,
                                         const std::pair<unsigned int, unsigned int> &cells) const
  {
    Integrator phi(mf, 0, 0);
    for (unsigned int cell = cells.first; cell < cells.second; ++cell)
      {
        phi.reinit(cell);
        phi.read_dof_values(src);
        local_compute(phi);
        phi.distribute_local_to_global(dst);
      }
  }

  void
  DisplacementLevelOperator::apply_add(VectorType &dst, const VectorType &src) const
  {
    this->data->cell_loop(&DisplacementLevelOperator::local_apply, this, dst, src);
  }

  void
  DisplacementLevelOperator::compute_diagonal()
  {
    this->inverse_diagonal_entries = std::make_shared<DiagonalMatrix<VectorType>>();
    VectorType &inverse_diagonal   = this->inverse_diagonal_entries->get_vector();
    this->data->initialize_dof_vector(inverse_diagonal, 0);
    MatrixFreeTools::compute_diagonal(
      *this->data, inverse_diagonal, &DisplacementLevelOperator::local_compute, this, 0, 0);
    this->set_constrained_entries_to_one(inverse_diagonal);
    for (double &entry : inverse_diagonal)
      entry = std::abs(entry) > 1e-300 ? 1.0 / entry : 1.0;
  }

  void
  DisplacementLevelOperator::compute_matrix(LA::MPI::SparseMatrix           &matrix,
                                            const AffineConstraints<double> &constraints) const
  {
    MatrixFreeTools::compute_matrix(
      *this->data, constraints, matrix, &DisplacementLevelOperator::local_compute, this, 0, 0);
  }

  void
  DisplacementLevelOperator::compute_column_blocks(ColumnBlockJacobi &blocks,
                                                   const Mapping<3>  &mapping,
                                                   const IndexSet    &constrained) const
  {
    blocks.initialize(*this->data, mapping, constrained, [this](Integrator &phi) {
      local_compute(phi);
    });
  }

  std::size_t
  DisplacementLevelOperator::quadrature_data_memory() const
  {
    return tangent ? tangent->memory_consumption() : 0;
  }
} // namespace buckle
