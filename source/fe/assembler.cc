// SPDX-License-Identifier: LGPL-2.1-or-later
#include <buckle/core/scene.h>
#include <buckle/fe/assembler.h>

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/affine_constraints.templates.h> // monolithic matrix with block vector
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/vector.h>

#include <limits>

namespace buckle
{
  using namespace dealii;

  Assembler::Assembler(const Problem &problem, const MooneyRivlin &material)
    : problem(problem)
    , material(material)
  {}

  namespace
  {
    /** A quadrature point's part of the cell residual: P : Grad v and -(J - 1) q, times JxW. */
    void
    add_point_residual(const FEValues<3>               &fe_values,
                       const unsigned int               q,
                       const std::vector<unsigned int> &component,
                       const Tensor<2, 3>              &P,
                       const Tensor<2, 3>              &JH,
                       const double                     J,
                       const double                     JxW,
                       std::vector<double>             &phi,
                       std::vector<Tensor<1, 3>>       &grad_phi,
                       std::vector<double>             &pressure_coupling,
                       Vector<double>                  &cell_residual)
    {
      const unsigned int n_dofs = component.size();
      for (unsigned int i = 0; i < n_dofs; ++i)
        {
          phi[i] = fe_values.shape_value(i, q);
          if (component[i] < 3)
            {
              grad_phi[i]          = fe_values.shape_grad(i, q);
              const unsigned int c = component[i];
              pressure_coupling[i] = JH[c] * grad_phi[i];
              cell_residual(i) += (P[c] * grad_phi[i]) * JxW;
            }
          else
            cell_residual(i) -= (J - 1.0) * phi[i] * JxW;
        }
    }

    /** A quadrature point's part of the cell Jacobian's lower triangle (A and J F^-T terms). */
    void
    add_point_jacobian(const Tensor<4, 3>              &A,
                       const std::vector<unsigned int> &component,
                       const std::vector<double>       &phi,
                       const std::vector<Tensor<1, 3>> &grad_phi,
                       const std::vector<double>       &pressure_coupling,
                       const double                     JxW,
                       std::vector<Tensor<2, 3>>       &A_grad,
                       FullMatrix<double>              &cell_matrix)
    {
      const unsigned int n_dofs = component.size();
      for (unsigned int j = 0; j < n_dofs; ++j)
        if (component[j] < 3)
          {
            const unsigned int d = component[j];
            for (unsigned int k = 0; k < 3; ++k)
              for (unsigned int K = 0; K < 3; ++K)
                A_grad[j][k][K] = A[k][K][d] * grad_phi[j];
          }

      for (unsigned int i = 0; i < n_dofs; ++i)
        {
          const unsigned int c = component[i];
          if (c < 3)
            {
              for (unsigned int j = 0; j <= i; ++j)
                if (component[j] < 3)
                  cell_matrix(i, j) += (A_grad[j][c] * grad_phi[i]) * JxW;
                else
                  cell_matrix(i, j) -= pressure_coupling[i] * phi[j] * JxW;
            }
          else
            for (unsigned int j = 0; j <= i; ++j)
              if (component[j] < 3)
                cell_matrix(i, j) -= pressure_coupling[j] * phi[i] * JxW;
        }
    }

    /** The cell Jacobian's upper triangle: the mirror image of its lower one. */
    void
    mirror_lower_triangle(const unsigned int n_dofs, FullMatrix<double> &cell_matrix)
    {
      for (unsigned int i = 0; i < n_dofs; ++i)
        for (unsigned int j = i + 1; j < n_dofs; ++j)
          cell_matrix(i, j) = cell_matrix(j, i);
    }
  } // namespace

  template <typename MatrixType>
  AssemblyReport
  Assembler::assemble_internal(const BlockVector &x,
                               MatrixType        *jacobian,
                               BlockVector       &residual) const
  {
    const FESystem<3> &fe     = problem.fe;
    const unsigned int degree = fe.degree;
    const QGauss<3>    quadrature(degree + 1);
    FEValues<3>        fe_values(problem.mapping,
                          fe,
                          quadrature,
                          update_values | update_gradients | update_JxW_values);

    const unsigned int               n_dofs = fe.n_dofs_per_cell();
    const unsigned int               n_q    = quadrature.size();
    const FEValuesExtractors::Vector displacement(0);
    const FEValuesExtractors::Scalar pressure(3);

    FullMatrix<double>                   cell_matrix(n_dofs, n_dofs);
    Vector<double>                       cell_residual(n_dofs);
    std::vector<types::global_dof_index> dof_indices(n_dofs);
    std::vector<Tensor<2, 3>>            grad_u(n_q);
    std::vector<double>                  p_values(n_q);

    // Which component each local shape function belongs to.
    std::vector<unsigned int> component(n_dofs);
    for (unsigned int i = 0; i < n_dofs; ++i)
      component[i] = fe.system_to_component_index(i).first;

    std::vector<Tensor<1, 3>> grad_phi(n_dofs);
    std::vector<double>       phi(n_dofs);
    std::vector<Tensor<2, 3>> A_grad(n_dofs);            // A : (e_c (x) grad phi_j), row by row
    std::vector<double>       pressure_coupling(n_dofs); // J F^{-T} : Grad v_i

    // The unknown is the displacement from the prestretched state: F = F_p + Grad w.
    const Tensor<2, 3> F_p =
      unit_symmetric_tensor<3>() + problem.scene.prestretch().displacement_gradient();

    AssemblyReport report;
    report.min_J = std::numeric_limits<double>::max();

    if (jacobian)
      *jacobian = 0;
    residual = 0;

    for (const auto &cell : problem.dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          fe_values.reinit(cell);
          cell_matrix   = 0;
          cell_residual = 0;
          fe_values[displacement].get_function_gradients(x, grad_u);
          fe_values[pressure].get_function_values(x, p_values);

          for (unsigned int q = 0; q < n_q; ++q)
            {
              const Tensor<2, 3> F   = F_p + grad_u[q];
              const double       J   = determinant(F);
              report.min_J           = std::min(report.min_J, J);
              const double       p   = p_values[q];
              const Tensor<2, 3> P   = material.first_piola_kirchhoff(F, p);
              const Tensor<2, 3> JH  = J * transpose(invert(F));
              const double       JxW = fe_values.JxW(q);

              add_point_residual(fe_values,
                                 q,
                                 component,
                                 P,
                                 JH,
                                 J,
                                 JxW,
                                 phi,
                                 grad_phi,
                                 pressure_coupling,
                                 cell_residual);
              if (jacobian)
                add_point_jacobian(material.tangent(F, p),
                                   component,
                                   phi,
                                   grad_phi,
                                   pressure_coupling,
                                   JxW,
                                   A_grad,
                                   cell_matrix);
            }

          if (jacobian)
            mirror_lower_triangle(n_dofs, cell_matrix);

          cell->get_dof_indices(dof_indices);
          if (jacobian)
            problem.constraints.distribute_local_to_global(
              cell_matrix, cell_residual, dof_indices, *jacobian, residual);
          else
            problem.constraints.distribute_local_to_global(cell_residual, dof_indices, residual);
        }

    if (jacobian)
      jacobian->compress(VectorOperation::add);
    residual.compress(VectorOperation::add);
    report.min_J = Utilities::MPI::min(report.min_J, problem.comm);
    return report;
  }

  void
  Assembler::assemble_external_force(BlockVector &force) const
  {
    const FESystem<3>                   &fe = problem.fe;
    const QGauss<3>                      quadrature(fe.degree + 1);
    const QGauss<2>                      face_quadrature(fe.degree + 1);
    FEValues<3>                          fe_values(problem.mapping,
                          fe,
                          quadrature,
                          update_values | update_quadrature_points | update_JxW_values);
    FEFaceValues<3>                      fe_face_values(problem.mapping,
                                   fe,
                                   face_quadrature,
                                   update_values | update_quadrature_points | update_JxW_values);
    const unsigned int                   n_dofs = fe.n_dofs_per_cell();
    Vector<double>                       cell_force(n_dofs);
    std::vector<types::global_dof_index> dof_indices(n_dofs);

    force = 0;
    for (const auto &cell : problem.dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          fe_values.reinit(cell);
          cell_force = 0;
          for (unsigned int q = 0; q < quadrature.size(); ++q)
            {
              const Tensor<1, 3> b = problem.scene.body_force(fe_values.quadrature_point(q));
              for (unsigned int i = 0; i < n_dofs; ++i)
                {
                  const unsigned int c = fe.system_to_component_index(i).first;
                  if (c < 3)
                    cell_force(i) += b[c] * fe_values.shape_value(i, q) * fe_values.JxW(q);
                }
            }
          for (const unsigned int f : cell->face_indices())
            if (cell->face(f)->at_boundary() &&
                problem.scene.is_loaded_boundary(cell->face(f)->boundary_id()))
              {
                fe_face_values.reinit(cell, f);
                for (unsigned int q = 0; q < face_quadrature.size(); ++q)
                  {
                    const Tensor<1, 3> t =
                      problem.scene.surface_traction(fe_face_values.quadrature_point(q),
                                                     cell->face(f)->boundary_id());
                    for (unsigned int i = 0; i < n_dofs; ++i)
                      {
                        const unsigned int c = fe.system_to_component_index(i).first;
                        if (c < 3)
                          cell_force(i) +=
                            t[c] * fe_face_values.shape_value(i, q) * fe_face_values.JxW(q);
                      }
                  }
              }
          cell->get_dof_indices(dof_indices);
          problem.constraints.distribute_local_to_global(cell_force, dof_indices, force);
        }
    force.compress(VectorOperation::add);
  }

  void
  Assembler::assemble_pressure_mass(LA::MPI::BlockSparseMatrix &matrix, const double scale) const
  {
    const FESystem<3> &fe = problem.fe;
    const QGauss<3>    quadrature(fe.degree + 1);
    FEValues<3> fe_values(problem.mapping, fe, quadrature, update_values | update_JxW_values);
    const unsigned int                   n_dofs = fe.n_dofs_per_cell();
    FullMatrix<double>                   cell_matrix(n_dofs, n_dofs);
    std::vector<types::global_dof_index> dof_indices(n_dofs);
    const FEValuesExtractors::Scalar     pressure(3);

    matrix = 0;
    for (const auto &cell : problem.dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          fe_values.reinit(cell);
          cell_matrix = 0;
          for (unsigned int q = 0; q < quadrature.size(); ++q)
            for (unsigned int i = 0; i < n_dofs; ++i)
              if (fe.system_to_component_index(i).first == 3)
                for (unsigned int j = 0; j < n_dofs; ++j)
                  if (fe.system_to_component_index(j).first == 3)
                    cell_matrix(i, j) += scale * fe_values[pressure].value(i, q) *
                                         fe_values[pressure].value(j, q) * fe_values.JxW(q);
          cell->get_dof_indices(dof_indices);
          problem.constraints.distribute_local_to_global(cell_matrix, dof_indices, matrix);
        }
    matrix.compress(VectorOperation::add);
  }

  EnergyParts
  Assembler::energy(const BlockVector &x, const double load) const
  {
    const FESystem<3>               &fe = problem.fe;
    const QGauss<3>                  quadrature(fe.degree + 1);
    const QGauss<2>                  face_quadrature(fe.degree + 1);
    FEValues<3>                      fe_values(problem.mapping,
                          fe,
                          quadrature,
                          update_values | update_gradients | update_quadrature_points |
                            update_JxW_values);
    FEFaceValues<3>                  fe_face_values(problem.mapping,
                                   fe,
                                   face_quadrature,
                                   update_values | update_quadrature_points | update_JxW_values);
    const FEValuesExtractors::Vector displacement(0);
    std::vector<Tensor<2, 3>>        grad_u(quadrature.size());
    std::vector<Tensor<1, 3>>        u(quadrature.size());
    std::vector<Tensor<1, 3>>        u_face(face_quadrature.size());

    // Strain energy of the whole deformation F = F_p + Grad w; the loads'
    // potentials count from the prestretched (mounted) state, where they act.
    const Tensor<2, 3> F_p =
      unit_symmetric_tensor<3>() + problem.scene.prestretch().displacement_gradient();
    EnergyParts e;
    for (const auto &cell : problem.dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          fe_values.reinit(cell);
          fe_values[displacement].get_function_gradients(x, grad_u);
          fe_values[displacement].get_function_values(x, u);
          for (unsigned int q = 0; q < quadrature.size(); ++q)
            {
              const Tensor<2, 3> F = F_p + grad_u[q];
              const Tensor<1, 3> b = load * problem.scene.body_force(fe_values.quadrature_point(q));
              e.strain += material.strain_energy(F) * fe_values.JxW(q);
              e.gravity -= b * u[q] * fe_values.JxW(q);
            }
          for (const unsigned int f : cell->face_indices())
            if (cell->face(f)->at_boundary() &&
                problem.scene.is_loaded_boundary(cell->face(f)->boundary_id()))
              {
                fe_face_values.reinit(cell, f);
                fe_face_values[displacement].get_function_values(x, u_face);
                for (unsigned int q = 0; q < face_quadrature.size(); ++q)
                  e.traction -= load *
                                problem.scene.surface_traction(fe_face_values.quadrature_point(q),
                                                               cell->face(f)->boundary_id()) *
                                u_face[q] * fe_face_values.JxW(q);
              }
        }
    e.strain   = Utilities::MPI::sum(e.strain, problem.comm);
    e.gravity  = Utilities::MPI::sum(e.gravity, problem.comm);
    e.traction = Utilities::MPI::sum(e.traction, problem.comm);
    return e;
  }

  template AssemblyReport
  Assembler::assemble_internal<LA::MPI::SparseMatrix>(const BlockVector &,
                                                      LA::MPI::SparseMatrix *,
                                                      BlockVector &) const;
  template AssemblyReport
  Assembler::assemble_internal<LA::MPI::BlockSparseMatrix>(const BlockVector &,
                                                           LA::MPI::BlockSparseMatrix *,
                                                           BlockVector &) const;
} // namespace buckle
