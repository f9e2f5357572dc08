// SPDX-License-Identifier: LGPL-2.1-or-later
#include <buckle/core/scene.h>
#include <buckle/solvers/matrix_free_operator.h>

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/matrix_free/fe_evaluation.h>

#include <algorithm>
#include <cmath>
#include <functional>

namespace buckle
{
  using namespace dealii;

  namespace
  {
    /** The degree the FEEvaluation templates are instantiated for. */
    constexpr unsigned int compiled_degree = 2;
  } // namespace

  MatrixFreeJacobian::MatrixFreeJacobian(const Problem       &problem,
                                         const MooneyRivlin  &material,
                                         const TangentStorage storage)
    : problem(problem)
    , material(material)
    , storage(storage)
    , tangent(material, problem.scene.prestretch().displacement_gradient())
    , fe_u(FE_Q<3>(problem.fe.degree), 3)
    , fe_p(problem.fe.degree - 1)
    , dof_handler_u(problem.triangulation)
    , dof_handler_p(problem.triangulation)
  {}

  void
  MatrixFreeJacobian::set_tangent_storage(const TangentStorage new_storage)
  {
    storage = new_storage;
  }

  void
  MatrixFreeJacobian::reinit()
  {
    AssertThrow(problem.fe.degree == compiled_degree,
                ExcMessage("MatrixFreeJacobian is compiled for polynomial degree 2 only"));
    dof_handler_u.distribute_dofs(fe_u);
    dof_handler_p.distribute_dofs(fe_p);
    if (problem.triangulation.is_multilevel_hierarchy_constructed())
      {
        dof_handler_u.distribute_mg_dofs();
        dof_handler_p.distribute_mg_dofs();
      }
    owned_here[0] = dof_handler_u.locally_owned_dofs();
    owned_here[1] = dof_handler_p.locally_owned_dofs();
    DoFTools::extract_locally_relevant_dofs(dof_handler_u, relevant_here[0]);
    DoFTools::extract_locally_relevant_dofs(dof_handler_p, relevant_here[1]);
    build_index_maps();
    translate_constraints();

    typename MatrixFree<3, double>::AdditionalData additional_data;
    additional_data.tasks_parallel_scheme = MatrixFree<3, double>::AdditionalData::none;
    additional_data.mapping_update_flags  = update_values | update_gradients | update_JxW_values;
    const std::vector<const DoFHandler<3> *> dof_handlers = {&dof_handler_u, &dof_handler_p};
    const std::vector<const AffineConstraints<double> *> constraints = {&constraints_u,
                                                                        &constraints_p};
    data.reinit(problem.mapping,
                dof_handlers,
                constraints,
                QGauss<1>(problem.fe.degree + 1),
                additional_data);

    for (BlockVectorType *v : {&src_here, &dst_here})
      {
        v->reinit(2);
        data.initialize_dof_vector(v->block(0), 0);
        data.initialize_dof_vector(v->block(1), 1);
        v->collect_sizes();
      }
    tangent.reinit(0, storage);
  }

  void
  MatrixFreeJacobian::build_index_maps()
  {
    const FESystem<3>                   &fe = problem.fe;
    std::vector<types::global_dof_index> indices(fe.n_dofs_per_cell());
    std::vector<types::global_dof_index> indices_u(fe_u.n_dofs_per_cell());
    std::vector<types::global_dof_index> indices_p(fe_p.n_dofs_per_cell());
    relevant_to_here.assign(problem.relevant_dofs.n_elements(), numbers::invalid_dof_index);

    for (const auto &cell : problem.dof_handler.active_cell_iterators())
      if (!cell->is_artificial())
        {
          const typename DoFHandler<3>::active_cell_iterator cell_u(&problem.triangulation,
                                                                    cell->level(),
                                                                    cell->index(),
                                                                    &dof_handler_u);
          const typename DoFHandler<3>::active_cell_iterator cell_p(&problem.triangulation,
                                                                    cell->level(),
                                                                    cell->index(),
                                                                    &dof_handler_p);
          cell->get_dof_indices(indices);
          cell_u->get_dof_indices(indices_u);
          cell_p->get_dof_indices(indices_p);
          for (unsigned int i = 0; i < indices.size(); ++i)
            {
              const auto [c, k] = fe.system_to_component_index(i);
              relevant_to_here[problem.relevant_dofs.index_within_set(indices[i])] =
                c < 3 ? indices_u[fe_u.component_to_system_index(c, k)] : indices_p[k];
            }
        }

    const types::global_dof_index n_u = problem.dofs_per_block[0];
    for (unsigned int b = 0; b < 2; ++b)
      {
        owned_indices[b].clear();
        local_positions[b].clear();
        for (const types::global_dof_index j : problem.owned_partitioning[b])
          {
            const types::global_dof_index here =
              relevant_to_here[problem.relevant_dofs.index_within_set(b == 0 ? j : n_u + j)];
            AssertThrow(here != numbers::invalid_dof_index && owned_here[b].is_element(here),
                        ExcMessage("a DoF owned by the problem is not owned here"));
            owned_indices[b].push_back(j);
            local_positions[b].push_back(owned_here[b].index_within_set(here));
          }
      }
  }

  void
  MatrixFreeJacobian::translate_constraints()
  {
    const types::global_dof_index n_u       = problem.dofs_per_block[0];
    AffineConstraints<double>    *target[2] = {&constraints_u, &constraints_p};
    constraints_u.clear();
    constraints_p.clear();
    constraints_u.reinit(relevant_here[0]);
    constraints_p.reinit(relevant_here[1]);
    auto here = [&](const types::global_dof_index i) {
      const auto slot = problem.relevant_dofs.index_within_set(i);
      AssertThrow(slot != numbers::invalid_dof_index &&
                    relevant_to_here[slot] != numbers::invalid_dof_index,
                  ExcMessage("a constraint refers to a DoF that is not locally relevant"));
      return relevant_to_here[slot];
    };

    // The inhomogeneities are left out: the operator acts on Newton updates.
    for (const auto &line : problem.constraints.get_lines())
      {
        if (!problem.relevant_dofs.is_element(line.index))
          continue;
        const unsigned int b   = line.index < n_u ? 0 : 1;
        const auto         row = here(line.index);
        target[b]->add_line(row);
        for (const auto &[column, weight] : line.entries)
          {
            AssertThrow((column < n_u ? 0u : 1u) == b,
                        ExcMessage("a constraint couples displacement and pressure"));
            target[b]->add_entry(row, here(column), weight);
          }
      }
    constraints_u.close();
    constraints_p.close();

    for (unsigned int b = 0; b < 2; ++b)
      {
        constrained_positions[b].clear();
        for (const types::global_dof_index i : owned_here[b])
          if (target[b]->is_constrained(i))
            constrained_positions[b].push_back(owned_here[b].index_within_set(i));
        constrained_diagonal[b].assign(constrained_positions[b].size(), 0.0);
      }
  }

  void
  MatrixFreeJacobian::set_state(const BlockVector &ghosted_state)
  {
    for (unsigned int b = 0; b < 2; ++b)
      copy_in(ghosted_state.block(b), b);
    src_here.update_ghost_values();
    evaluate_state<compiled_degree>(src_here);
    src_here.zero_out_ghost_values();
    compute_constrained_diagonal(ghosted_state);
  }

  template <int degree>
  void
  MatrixFreeJacobian::evaluate_state(const BlockVectorType &state)
  {
    FEEvaluation<3, degree, degree + 1, 3, double>     phi_u(data, 0, 0);
    FEEvaluation<3, degree - 1, degree + 1, 1, double> phi_p(data, 1, 0);
    // The state as stored, constrained entries included (as FEValues reads it).
    tangent.set_all(phi_u, phi_p, state.block(0), state.block(1), storage);
  }

  template <int degree>
  void
  MatrixFreeJacobian::apply_cells(const Part             part,
                                  BlockVectorType       &dst,
                                  const BlockVectorType &src,
                                  const CellRange       &cells) const
  {
    FEEvaluation<3, degree, degree + 1, 3, double>     phi_u(data, 0, 0);
    FEEvaluation<3, degree - 1, degree + 1, 1, double> phi_p(data, 1, 0);
    const unsigned int                                 n_q     = phi_u.n_q_points;
    const bool                                         with_u  = part != Part::pressure_coupling;
    const bool                                         with_p  = part != Part::displacement;
    const bool                                         write_p = part == Part::full;

    for (unsigned int cell = cells.first; cell < cells.second; ++cell)
      {
        phi_u.reinit(cell);
        phi_p.reinit(cell);
        if (with_u)
          {
            phi_u.read_dof_values(src.block(0));
            phi_u.evaluate(EvaluationFlags::gradients);
          }
        if (with_p)
          {
            phi_p.read_dof_values(src.block(1));
            phi_p.evaluate(EvaluationFlags::values);
          }
        for (unsigned int q = 0; q < n_q; ++q)
          {
            Tensor<2, 3, Number> G, A_G, JH;
            if (with_u)
              G = phi_u.get_gradient(q);
            tangent.apply(std::size_t(cell) * n_q + q, with_u, G, A_G, JH);
            if (with_p)
              A_G -= phi_p.get_value(q) * JH;
            phi_u.submit_gradient(A_G, q);
            if (write_p)
              phi_p.submit_value(-scalar_product(JH, G), q);
          }
        phi_u.integrate(EvaluationFlags::gradients);
        phi_u.distribute_local_to_global(dst.block(0));
        if (write_p)
          {
            phi_p.integrate(EvaluationFlags::values);
            phi_p.distribute_local_to_global(dst.block(1));
          }
      }
  }

  void
  MatrixFreeJacobian::compute_constrained_diagonal(const BlockVector &ghosted_state)
  {
    const FESystem<3>                   &fe = problem.fe;
    const QGauss<3>                      quadrature(fe.degree + 1);
    FEValues<3>                          fe_values(problem.mapping,
                          fe,
                          quadrature,
                          update_values | update_gradients | update_JxW_values);
    const unsigned int                   n_dofs = fe.n_dofs_per_cell();
    const types::global_dof_index        n_u    = problem.dofs_per_block[0];
    std::vector<types::global_dof_index> indices(n_dofs);
    std::vector<Tensor<2, 3>>            grad_w(quadrature.size());
    std::vector<double>                  p(quadrature.size());
    std::vector<double>                  cell_diagonal(n_dofs);
    const Tensor<2, 3>                   F_p =
      unit_symmetric_tensor<3>() + problem.scene.prestretch().displacement_gradient();

    BlockVectorType diagonal(2);
    for (unsigned int b = 0; b < 2; ++b)
      diagonal.block(b).reinit(owned_here[b], relevant_here[b], problem.comm);
    diagonal.collect_sizes();

    for (const auto &cell : problem.dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          cell->get_dof_indices(indices);
          bool constrained = false;
          for (const auto i : indices)
            constrained = constrained || problem.constraints.is_constrained(i);
          if (!constrained)
            continue;

          // The cell matrix's diagonal, as Assembler::assemble_internal integrates it.
          fe_values.reinit(cell);
          fe_values[FEValuesExtractors::Vector(0)].get_function_gradients(ghosted_state, grad_w);
          fe_values[FEValuesExtractors::Scalar(3)].get_function_values(ghosted_state, p);
          std::fill(cell_diagonal.begin(), cell_diagonal.end(), 0.0);
          for (unsigned int q = 0; q < quadrature.size(); ++q)
            {
              const Tensor<4, 3> A = material.tangent(F_p + grad_w[q], p[q]);
              for (unsigned int i = 0; i < n_dofs; ++i)
                {
                  const unsigned int c = fe.system_to_component_index(i).first;
                  if (c == 3)
                    continue;
                  const Tensor<1, 3> g = fe_values.shape_grad(i, q);
                  for (unsigned int K = 0; K < 3; ++K)
                    for (unsigned int L = 0; L < 3; ++L)
                      cell_diagonal[i] += A[c][K][c][L] * g[L] * g[K] * fe_values.JxW(q);
                }
            }

          // AffineConstraints::distribute_local_to_global's diagonal entry.
          double average = 0;
          for (const double d : cell_diagonal)
            average += std::abs(d);
          average /= n_dofs;
          for (unsigned int i = 0; i < n_dofs; ++i)
            if (problem.constraints.is_constrained(indices[i]))
              {
                const auto here =
                  relevant_to_here[problem.relevant_dofs.index_within_set(indices[i])];
                diagonal.block(indices[i] < n_u ? 0 : 1)(here) +=
                  cell_diagonal[i] != 0.0 ? std::abs(cell_diagonal[i]) : average;
              }
        }
    diagonal.compress(VectorOperation::add);
    for (unsigned int b = 0; b < 2; ++b)
      for (unsigned int k = 0; k < constrained_positions[b].size(); ++k)
        constrained_diagonal[b][k] = diagonal.block(b).local_element(constrained_positions[b][k]);
  }

  void
  MatrixFreeJacobian::apply(const Part part) const
  {
    const std::function<void(
      const MatrixFree<3, double> &, BlockVectorType &, const BlockVectorType &, const CellRange &)>
      worker = [this, part](const MatrixFree<3, double> &,
                            BlockVectorType       &dst,
                            const BlockVectorType &src,
                            const CellRange       &cells) {
        apply_cells<compiled_degree>(part, dst, src, cells);
      };
    data.cell_loop(worker, dst_here, src_here, true);

    // The constrained rows: their diagonal entry times the entry (none in B^T).
    if (part == Part::pressure_coupling)
      return;
    for (unsigned int b = 0; b < (part == Part::full ? 2u : 1u); ++b)
      for (unsigned int k = 0; k < constrained_positions[b].size(); ++k)
        {
          const unsigned int i = constrained_positions[b][k];
          dst_here.block(b).local_element(i) =
            constrained_diagonal[b][k] * src_here.block(b).local_element(i);
        }
  }

  void
  MatrixFreeJacobian::to_own_numbering(const LA::MPI::Vector &src,
                                       const unsigned int     block,
                                       VectorType            &here) const
  {
    buffer.resize(owned_indices[block].size());
    src.extract_subvector_to(owned_indices[block], buffer);
    for (unsigned int k = 0; k < buffer.size(); ++k)
      here.local_element(local_positions[block][k]) = buffer[k];
  }

  void
  MatrixFreeJacobian::from_own_numbering(const VectorType  &here,
                                         const unsigned int block,
                                         LA::MPI::Vector   &dst) const
  {
    buffer.resize(owned_indices[block].size());
    for (unsigned int k = 0; k < buffer.size(); ++k)
      buffer[k] = here.local_element(local_positions[block][k]);
    dst.set(owned_indices[block], buffer);
    dst.compress(VectorOperation::insert);
  }

  void
  MatrixFreeJacobian::copy_in(const LA::MPI::Vector &src, const unsigned int block) const
  {
    to_own_numbering(src, block, src_here.block(block));
  }

  void
  MatrixFreeJacobian::copy_out(LA::MPI::Vector &dst, const unsigned int block) const
  {
    from_own_numbering(dst_here.block(block), block, dst);
  }

  void
  MatrixFreeJacobian::vmult(BlockVector &dst, const BlockVector &src) const
  {
    copy_in(src.block(0), 0);
    copy_in(src.block(1), 1);
    apply(Part::full);
    copy_out(dst.block(0), 0);
    copy_out(dst.block(1), 1);
  }

  void
  MatrixFreeJacobian::vmult_displacement(LA::MPI::Vector &dst, const LA::MPI::Vector &src) const
  {
    copy_in(src, 0);
    apply(Part::displacement);
    copy_out(dst, 0);
  }

  void
  MatrixFreeJacobian::vmult_pressure_coupling(LA::MPI::Vector       &dst,
                                              const LA::MPI::Vector &src) const
  {
    copy_in(src, 1);
    apply(Part::pressure_coupling);
    copy_out(dst, 0);
  }

  std::size_t
  MatrixFreeJacobian::quadrature_data_memory() const
  {
    return tangent.memory_consumption();
  }
} // namespace buckle
