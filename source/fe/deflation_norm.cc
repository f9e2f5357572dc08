// SPDX-License-Identifier: LGPL-2.1-or-later
#include <buckle/core/parameter_tools.h>
#include <buckle/fe/deflation_norm.h>

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/full_matrix.h>

#include <array>
#include <sstream>

namespace buckle
{
  using namespace dealii;

  /** The defaults: those the entries declare. */
  DeflationNorm::Parameters::Parameters()
  {
    dealii::ParameterHandler prm;
    ParameterTools::Section  section(prm, "");
    add_parameters(section);
  }

  void
  DeflationNorm::Parameters::add_parameters(ParameterTools::Section &section)
  {
    section.add("Norm",
                type,
                "L2",
                Patterns::Selection("euclidean|L2|H1"),
                "The norm of |u - u_i| in the deflation factor, over the displacement: "
                "'euclidean' (its coefficient vector), 'L2' or 'H1' (on the reference "
                "domain).");
    section.add("Normalise norm",
                normalise,
                "true",
                Patterns::Bool(),
                "Divide the squared norm by the number of displacement coefficients "
                "(euclidean) or by the reference volume (L2, H1): distances are then "
                "root-mean-square displacements in units of D0, independent of the mesh "
                "and the domain size, and the shift alpha sets a repulsion range of "
                "about ((q - 1) / alpha)^(1/q) thicknesses.");
  }


  DeflationNorm::DeflationNorm(const Parameters &parameters, const Problem &problem)
    : parameters(parameters)
  {
    if (parameters.type == "euclidean")
      {
        if (parameters.normalise)
          scale = 1.0 / problem.dofs_per_block[Problem::u_block];
        return;
      }

    Table<2, DoFTools::Coupling> coupling(4, 4);
    for (unsigned int c = 0; c < 4; ++c)
      for (unsigned int d = 0; d < 4; ++d)
        coupling[c][d] = (c < 3 && c == d) ? DoFTools::always : DoFTools::none;
    problem.reinit_block_matrix(matrix, coupling);

    const bool                           with_gradient = parameters.type == "H1";
    const FESystem<3>                   &fe            = problem.fe;
    const QGauss<3>                      quadrature(fe.degree + 1);
    FEValues<3>                          fe_values(problem.mapping,
                          fe,
                          quadrature,
                          update_values | update_gradients | update_JxW_values);
    const unsigned int                   n_dofs = fe.n_dofs_per_cell();
    FullMatrix<double>                   cell_matrix(n_dofs, n_dofs);
    std::vector<types::global_dof_index> dof_indices(n_dofs);
    double                               volume = 0;
    // The cell's displacement DoFs by component: only DoFs of one component couple.
    std::array<std::vector<unsigned int>, 3> component_dofs;
    for (unsigned int i = 0; i < n_dofs; ++i)
      if (const unsigned int c = fe.system_to_component_index(i).first; c < 3)
        component_dofs[c].push_back(i);
    for (const auto &cell : problem.dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          fe_values.reinit(cell);
          cell_matrix = 0;
          for (unsigned int q = 0; q < quadrature.size(); ++q)
            {
              const double JxW = fe_values.JxW(q);
              volume += JxW;
              for (const auto &dofs : component_dofs)
                for (const unsigned int i : dofs)
                  for (const unsigned int j : dofs)
                    {
                      double v = fe_values.shape_value(i, q) * fe_values.shape_value(j, q);
                      if (with_gradient)
                        v += fe_values.shape_grad(i, q) * fe_values.shape_grad(j, q);
                      cell_matrix(i, j) += v * JxW;
                    }
            }
          cell->get_dof_indices(dof_indices);
          problem.constraints.distribute_local_to_global(cell_matrix, dof_indices, matrix);
        }
    matrix.compress(VectorOperation::add);
    volume = Utilities::MPI::sum(volume, problem.comm);
    if (parameters.normalise)
      scale = 1.0 / volume;
  }

  double
  DeflationNorm::inner(const BlockVector &a, const BlockVector &b) const
  {
    if (parameters.type == "euclidean")
      return scale * (a.block(Problem::u_block) * b.block(Problem::u_block));
    return scale * matrix.block(0, 0).matrix_scalar_product(a.block(Problem::u_block),
                                                            b.block(Problem::u_block));
  }

  void
  DeflationNorm::riesz(const BlockVector &a, BlockVector &b) const
  {
    b = 0;
    if (parameters.type == "euclidean")
      b.block(Problem::u_block) = a.block(Problem::u_block);
    else
      matrix.block(0, 0).vmult(b.block(Problem::u_block), a.block(Problem::u_block));
    b.block(Problem::u_block) *= scale;
  }

  std::string
  DeflationNorm::description() const
  {
    std::ostringstream s;
    s << (parameters.normalise ? "root-mean-square " : "") << parameters.type
      << " norm of the displacement";
    return s.str();
  }
} // namespace buckle
