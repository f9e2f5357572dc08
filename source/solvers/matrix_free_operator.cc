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

    /**
     * The tangent as the symmetric 9 x 9 matrix M(a, b) = A[i][I][k][K] with
     * a = 3 i + I, b = 3 k + K (A_iIkL = A_kKiI for a hyperelastic solid):
     * its upper triangle row by row.
     */
    template <typename Number>
    void
    pack(const Tensor<4, 3> &A, const unsigned int lane, Tensor<1, 45, Number> &packed)
    {
      unsigned int n = 0;
      for (unsigned int a = 0; a < 9; ++a)
        for (unsigned int b = a; b < 9; ++b, ++n)
          packed[n][lane] = A[a / 3][a % 3][b / 3][b % 3];
    }

    /** sum_{d,L} A[k][K][d][L] G[d][L], the packed tangent applied to a displacement gradient. */
    template <typename Number>
    Tensor<2, 3, Number>
    contract(const Tensor<1, 45, Number> &packed, const Tensor<2, 3, Number> &G)
    {
      Number g[9], r[9];
      for (unsigned int a = 0; a < 9; ++a)
        {
          g[a] = G[a / 3][a % 3];
          r[a] = 0.0;
        }
      const Number *m = &packed[0];
      for (unsigned int a = 0; a < 9; ++a)
        {
          r[a] += *m++ * g[a];
          for (unsigned int b = a + 1; b < 9; ++b, ++m)
            {
              r[a] += *m * g[b];
              r[b] += *m * g[a];
            }
        }
      Tensor<2, 3, Number> A_G;
      for (unsigned int a = 0; a < 9; ++a)
        A_G[a / 3][a % 3] = r[a];
      return A_G;
    }
  } // namespace

  MatrixFreeJacobian::MatrixFreeJacobian(const Problem       &problem,
                                         const MooneyRivlin  &material,
                                         const TangentStorage storage)
    : problem(problem)
    , material(material)
    , storage(storage)
    , stored_storage(storage)
    , fe_u(FE_Q<3>(problem.fe.degree), 3)
    , fe_p(problem.fe.degree - 1)
    , dof_handler_u(problem.triangulation)
    , dof_handler_p(problem.triangulation)
  {
    // MooneyRivlin shows c1 and c2 through mu = 2 (c1 + c2) and p0 = 2 c1 + 4 c2.
    c2 = 0.5 * (material.reference_pressure() - material.shear_modulus());
    c1 = 0.5 * material.shear_modulus() - c2;
  }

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
    cached_tangent.clear();
    cached_JH.clear();
    stored_F.clear();
    stored_p.clear();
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
    stored_storage = storage;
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
    const unsigned int                                 n_q = phi_u.n_q_points;
    const std::size_t n_points = std::size_t(data.n_cell_batches()) * n_q;
    const bool        cached   = stored_storage == TangentStorage::cached;
    cached_tangent.resize(cached ? n_points : 0);
    cached_JH.resize(cached ? n_points : 0);
    stored_F.resize(cached ? 0 : n_points);
    stored_p.resize(cached ? 0 : n_points);

    // The unknown is the displacement from the prestretched state: F = F_p + Grad w.
    const Tensor<2, 3> F_p =
      unit_symmetric_tensor<3>() + problem.scene.prestretch().displacement_gradient();

    for (unsigned int cell = 0; cell < data.n_cell_batches(); ++cell)
      {
        phi_u.reinit(cell);
        phi_p.reinit(cell);
        // The state as stored, constrained entries included (as FEValues reads it).
        phi_u.read_dof_values_plain(state.block(0));
        phi_u.evaluate(EvaluationFlags::gradients);
        phi_p.read_dof_values_plain(state.block(1));
        phi_p.evaluate(EvaluationFlags::values);
        const unsigned int n_lanes = data.n_active_entries_per_cell_batch(cell);
        for (unsigned int q = 0; q < n_q; ++q)
          {
            const Tensor<2, 3, Number> grad_w = phi_u.get_gradient(q);
            const Number               p_q    = phi_p.get_value(q);
            Tensor<2, 3, Number>       F;
            Number                     p = 0.0;
            // Lanes without a cell get the prestretched, unstressed state.
            for (unsigned int v = 0; v < Number::size(); ++v)
              {
                for (unsigned int i = 0; i < 3; ++i)
                  for (unsigned int j = 0; j < 3; ++j)
                    F[i][j][v] = F_p[i][j] + (v < n_lanes ? grad_w[i][j][v] : 0.0);
                p[v] = v < n_lanes ? p_q[v] : 0.0;
              }

            const std::size_t index = std::size_t(cell) * n_q + q;
            if (!cached)
              {
                stored_F[index] = F;
                stored_p[index] = p;
                continue;
              }
            cached_JH[index] = determinant(F) * transpose(invert(F));
            for (unsigned int v = 0; v < Number::size(); ++v)
              {
                Tensor<2, 3> F_v;
                for (unsigned int i = 0; i < 3; ++i)
                  for (unsigned int j = 0; j < 3; ++j)
                    F_v[i][j] = F[i][j][v];
                pack(material.tangent(F_v, p[v]), v, cached_tangent[index]);
              }
          }
      }
  }

  void
  MatrixFreeJacobian::point_tangent(const unsigned int          index,
                                    const bool                  with_tangent,
                                    const Tensor<2, 3, Number> &G,
                                    Tensor<2, 3, Number>       &A_G,
                                    Tensor<2, 3, Number>       &JH) const
  {
    if (stored_storage == TangentStorage::cached)
      {
        JH = cached_JH[index];
        if (with_tangent)
          A_G = contract(cached_tangent[index], G);
        return;
      }

    // MooneyRivlin::tangent's A applied to G, as the directional derivative of
    //   P = 2 c1 F + 2 c2 (I1 F - F C) - p J F^-T:
    // A : G = 2 c1 G + 2 c2 (2 (F : G) F + I1 G - G C - F G^T F - F F^T G)
    //         - p J ((H : G) H - H G^T H),  H = F^-T.
    const Tensor<2, 3, Number> &F = stored_F[index];
    const Number                J = determinant(F);
    const Tensor<2, 3, Number>  H = transpose(invert(F));
    JH                            = J * H;
    if (!with_tangent)
      return;
    const Tensor<2, 3, Number> Ft = transpose(F);
    const Tensor<2, 3, Number> Gt = transpose(G);
    const Tensor<2, 3, Number> C  = Ft * F;
    const Number               I1 = trace(C);
    const Number               FG = scalar_product(F, G);
    const Number               HG = scalar_product(H, G);
    A_G                           = (2.0 * c1) * G +
          (2.0 * c2) * (2.0 * FG * F + I1 * G - G * C - F * Gt * F - F * (Ft * G)) -
          (stored_p[index] * J) * (HG * H - H * Gt * H);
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
            point_tangent(cell * n_q + q, with_u, G, A_G, JH);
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
  MatrixFreeJacobian::copy_in(const LA::MPI::Vector &src, const unsigned int block) const
  {
    buffer.resize(owned_indices[block].size());
    src.extract_subvector_to(owned_indices[block], buffer);
    VectorType &here = src_here.block(block);
    for (unsigned int k = 0; k < buffer.size(); ++k)
      here.local_element(local_positions[block][k]) = buffer[k];
  }

  void
  MatrixFreeJacobian::copy_out(LA::MPI::Vector &dst, const unsigned int block) const
  {
    buffer.resize(owned_indices[block].size());
    const VectorType &here = dst_here.block(block);
    for (unsigned int k = 0; k < buffer.size(); ++k)
      buffer[k] = here.local_element(local_positions[block][k]);
    dst.set(owned_indices[block], buffer);
    dst.compress(VectorOperation::insert);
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
    return cached_tangent.memory_consumption() + cached_JH.memory_consumption() +
           stored_F.memory_consumption() + stored_p.memory_consumption();
  }
} // namespace buckle
