// SPDX-License-Identifier: LGPL-2.1-or-later
#include <buckle/axisymmetric/axisymmetric_system.h>
#include <buckle/axisymmetric/fourier_stability.h>
#include <buckle/core/material.h>
#include <buckle/core/parameter_tools.h>
#include <buckle/mesh_generators/polar_sheet.h>
#include <buckle/stability/spectrum.h>

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/timer.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/numerics/vector_tools.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>
#include <numeric>

namespace buckle
{
  using namespace dealii;

  /** The defaults: those the entries declare. */
  FourierStability::Parameters::Parameters()
  {
    ParameterTools::take_defaults(*this);
  }

  void
  FourierStability::Parameters::add_parameters(ParameterHandler &prm)
  {
    ParameterTools::Section section(prm, "Stability");
    section.add("Maximum wavenumber",
                max_wavenumber,
                "40",
                Patterns::Integer(0, 1000),
                "Model = axisymmetric: the azimuthal Fourier modes m = 0 ... this are "
                "analysed (each a 2D problem on the meridian mesh, 'Eigenvalues' "
                "eigenvalues each beyond its unstable ones). The index counts each "
                "m > 0 twice on the full circle; on a half disc once, on a quarter "
                "disc only the even m, as the 3D model on that domain sees them.");
  }


  namespace
  {
    /**
     * The amplitude of the variation of F (the (r, z, theta) x (R, Z, Theta)
     * components, their cos m theta or sin m theta factor left out) by the
     * shape function of component @p c (0 a, 1 c, 2 b) with value @p phi and
     * gradient @p g at radius @p R.
     */
    Tensor<2, 3>
    variation(const unsigned int  c,
              const unsigned int  m,
              const double        phi,
              const Tensor<1, 2> &g,
              const double        R)
    {
      Tensor<2, 3> dF;
      dF[c][0] = g[0];
      dF[c][1] = g[1];
      if (c == 0) // a: a_R, a_Z; theta-Theta a / R; r-Theta -m a / R
        {
          dF[2][2] = phi / R;
          dF[0][2] = -(m * phi) / R;
        }
      else if (c == 1) // c: z-Theta -m c / R
        dF[1][2] = -(m * phi) / R;
      else // b: theta-Theta m b / R; r-Theta -b / R
        {
          dF[2][2] = m * phi / R;
          dF[0][2] = -phi / R;
        }
      return dF;
    }
  } // namespace

  FourierStability::FourierStability(const AxisymmetricSystem    &system,
                                     const MooneyRivlin          &material,
                                     const Stability::Parameters &stability,
                                     const Parameters            &parameters,
                                     const std::string           &domain,
                                     const ConditionalOStream    &log,
                                     const unsigned int           symmetry_order)
    : system(system)
    , material(material)
    , stability(stability)
    , parameters(parameters)
    , domain(domain)
    , symmetry_order(symmetry_order)
    , log(log)
    , fe(FE_Q<2>(system.degree()), 3, FE_Q<2>(system.degree() - 1), 1)
    , dof_handler(system.mesh())
  {
    dof_handler.distribute_dofs(fe);
  }

  unsigned int
  FourierStability::weight(const unsigned int m) const
  {
    if (domain == "full")
      return m == 0 ? 1 : 2;
    if (domain == "half")
      return 1;
    return m % symmetry_order == 0 ? 1 : 0; // quarter (k = 2) or sector: m in kZ
  }

  std::vector<FourierStability::BaseState>
  FourierStability::base_state(const BlockVector &x) const
  {
    const QGauss<2>           quadrature(fe.degree + 1);
    const unsigned int        n_q   = quadrature.size();
    const Vector<double>      state = system.serial(x);
    FEValues<2>               values(system.dofs().get_fe(),
                       quadrature,
                       update_values | update_gradients | update_quadrature_points |
                         update_JxW_values);
    std::vector<Tensor<1, 2>> u(n_q);
    std::vector<Tensor<2, 2>> grad_u(n_q);
    std::vector<double>       p(n_q);
    std::vector<BaseState>    base;
    for (const auto &cell : system.dofs().active_cell_iterators())
      {
        values.reinit(cell);
        values[FEValuesExtractors::Vector(0)].get_function_values(state, u);
        values[FEValuesExtractors::Vector(0)].get_function_gradients(state, grad_u);
        values[FEValuesExtractors::Scalar(2)].get_function_values(state, p);
        for (unsigned int q = 0; q < n_q; ++q)
          {
            const double R = values.quadrature_point(q)[0];
            const auto   F = system.deformation_gradient(u[q], grad_u[q], R);
            base.push_back(
              {material.tangent(F, p[q]), determinant(F) * transpose(invert(F)), R, values.JxW(q)});
          }
      }
    return base;
  }

  namespace
  {
    /** Mode m = 1's axis condition: a = -b at every axis node. */
    void
    constrain_axis_a_to_minus_b(const DoFHandler<2>       &dof_handler,
                                const FESystem<2>         &fe,
                                AffineConstraints<double> &constraints)
    {
      // a = -b at every axis node: the a and b DoFs of one support point.
      std::vector<types::global_dof_index> face_dofs(fe.n_dofs_per_face());
      for (const auto &cell : dof_handler.active_cell_iterators())
        for (const unsigned int f : cell->face_indices())
          if (cell->face(f)->at_boundary() && cell->face(f)->boundary_id() == PolarSheet::axis)
            {
              cell->face(f)->get_dof_indices(face_dofs);
              std::map<unsigned int, types::global_dof_index> a, b;
              for (unsigned int i = 0; i < face_dofs.size(); ++i)
                {
                  const auto [component, k] = fe.face_system_to_component_index(i);
                  if (component == 0)
                    a[k] = face_dofs[i];
                  else if (component == 2)
                    b[k] = face_dofs[i];
                }
              for (const auto &[k, i] : a)
                if (!constraints.is_constrained(i))
                  {
                    constraints.add_line(i);
                    constraints.add_entry(i, b.at(k), -1.0);
                  }
            }
    }

    /** The constraints of Fourier mode @p m: zero at the clamp, smooth on the axis. */
    void
    make_mode_constraints(const DoFHandler<2>       &dof_handler,
                          const FESystem<2>         &fe,
                          const unsigned int         m,
                          AffineConstraints<double> &constraints)
    {
      // The constraints: zero at the clamp; on the axis what keeps the
      // perturbation smooth there (m = 0: a = 0, and b is not part of it;
      // m = 1: c = 0 and a + b = 0; m >= 2: a = b = c = 0).
      // (a, c, b) are three components: not a Vector extractor's two.
      constraints.clear();
      VectorTools::interpolate_boundary_values(dof_handler,
                                               PolarSheet::clamp,
                                               Functions::ZeroFunction<2>(4),
                                               constraints,
                                               ComponentMask({true, true, true, false}));
      std::vector<bool> on_axis(4, false);
      if (m == 0)
        on_axis[0] = true;
      else if (m == 1)
        on_axis[1] = true;
      else
        on_axis[0] = on_axis[1] = on_axis[2] = true;
      VectorTools::interpolate_boundary_values(dof_handler,
                                               PolarSheet::axis,
                                               Functions::ZeroFunction<2>(4),
                                               constraints,
                                               ComponentMask(on_axis));
      if (m == 0)
        for (const auto i :
             DoFTools::extract_dofs(dof_handler, fe.component_mask(FEValuesExtractors::Scalar(2))))
          if (!constraints.is_constrained(i))
            constraints.add_line(i);
      if (m == 1)
        constrain_axis_a_to_minus_b(dof_handler, fe, constraints);
      constraints.close();
    }
  } // namespace

  void
  FourierStability::assemble_mode(const unsigned int            m,
                                  const std::vector<BaseState> &base,
                                  SparseMatrix<double>         &hessian,
                                  SparseMatrix<double>         &mass,
                                  AffineConstraints<double>    &constraints,
                                  SparsityPattern              &sparsity) const
  {
    make_mode_constraints(dof_handler, fe, m, constraints);

    DynamicSparsityPattern dsp(dof_handler.n_dofs());
    DoFTools::make_sparsity_pattern(dof_handler, dsp, constraints, false);
    hessian.clear();
    mass.clear();
    sparsity.copy_from(dsp);
    hessian.reinit(sparsity);
    mass.reinit(sparsity);

    const QGauss<2>    quadrature(fe.degree + 1);
    const unsigned int n_q = quadrature.size();
    FEValues<2>        fe_values(fe, quadrature, update_values | update_gradients);

    const unsigned int                   n_dofs = fe.n_dofs_per_cell();
    std::vector<unsigned int>            component(n_dofs);
    std::vector<types::global_dof_index> dof_indices(n_dofs);
    for (unsigned int i = 0; i < n_dofs; ++i)
      component[i] = fe.system_to_component_index(i).first;
    FullMatrix<double>        cell_hessian(n_dofs, n_dofs), cell_mass(n_dofs, n_dofs);
    std::vector<Tensor<2, 3>> dF(n_dofs), A_dF(n_dofs);
    std::vector<double>       phi(n_dofs), coupling(n_dofs);
    // The theta integral of cos^2 m theta (and sin^2): pi, or 2 pi for m = 0.
    const double theta_integral = m == 0 ? 2.0 * M_PI : M_PI;

    // The cells in the order of base_state()'s, which loops over the same mesh.
    auto point = base.begin();
    for (const auto &cell : dof_handler.active_cell_iterators())
      {
        fe_values.reinit(cell);
        cell_hessian = 0;
        cell_mass    = 0;
        for (unsigned int q = 0; q < n_q; ++q, ++point)
          {
            const double R = point->R;
            const double w = theta_integral * R * point->JxW;
            for (unsigned int i = 0; i < n_dofs; ++i)
              {
                phi[i] = fe_values.shape_value(i, q);
                if (component[i] < 3)
                  {
                    dF[i]       = variation(component[i], m, phi[i], fe_values.shape_grad(i, q), R);
                    A_dF[i]     = double_contract<2, 0, 3, 1>(point->A, dF[i]);
                    coupling[i] = scalar_product(point->JH, dF[i]);
                  }
              }
            // The upper triangle (the lower one is its mirror image).
            for (unsigned int i = 0; i < n_dofs; ++i)
              for (unsigned int j = i; j < n_dofs; ++j)
                {
                  if (component[i] < 3 && component[j] < 3)
                    {
                      cell_hessian(i, j) += scalar_product(dF[i], A_dF[j]) * w;
                      if (component[i] == component[j])
                        cell_mass(i, j) += phi[i] * phi[j] * w;
                    }
                  else if (component[i] < 3)
                    cell_hessian(i, j) -= coupling[i] * phi[j] * w;
                  else if (component[j] < 3)
                    cell_hessian(i, j) -= coupling[j] * phi[i] * w;
                }
          }
        for (unsigned int i = 0; i < n_dofs; ++i)
          for (unsigned int j = 0; j < i; ++j)
            {
              cell_hessian(i, j) = cell_hessian(j, i);
              cell_mass(i, j)    = cell_mass(j, i);
            }
        cell->get_dof_indices(dof_indices);
        constraints.distribute_local_to_global(cell_hessian, dof_indices, hessian);
        constraints.distribute_local_to_global(cell_mass, dof_indices, mass);
      }
  }

  BlockVector
  FourierStability::axisymmetric_mode(const std::vector<double> &v) const
  {
    // Cell by cell: the Fourier DoF of component a, c or q and base index k
    // is the state's DoF of component u_r, u_z or p with the same k.
    const FiniteElement<2>                                       &state_fe = system.dofs().get_fe();
    std::map<std::pair<unsigned int, unsigned int>, unsigned int> local;
    for (unsigned int j = 0; j < state_fe.n_dofs_per_cell(); ++j)
      local[state_fe.system_to_component_index(j)] = j;
    const unsigned int                   to_state[4] = {0, 1, numbers::invalid_unsigned_int, 2};
    Vector<double>                       mode(system.dofs().n_dofs());
    std::vector<types::global_dof_index> fourier_dofs(fe.n_dofs_per_cell()),
      state_dofs(state_fe.n_dofs_per_cell());
    auto state_cell = system.dofs().begin_active();
    for (const auto &cell : dof_handler.active_cell_iterators())
      {
        cell->get_dof_indices(fourier_dofs);
        state_cell->get_dof_indices(state_dofs);
        ++state_cell;
        for (unsigned int i = 0; i < fourier_dofs.size(); ++i)
          {
            const auto [component, k] = fe.system_to_component_index(i);
            if (to_state[component] != numbers::invalid_unsigned_int)
              mode[state_dofs[local.at({to_state[component], k})]] = v[fourier_dofs[i]];
          }
      }
    BlockVector x;
    system.from_serial(mode, x);
    return x;
  }

  FourierStability::Result
  FourierStability::analyse(const BlockVector &x) const
  {
    Timer          timer;
    Result         result;
    const IndexSet pressure_dofs =
      DoFTools::extract_dofs(dof_handler, fe.component_mask(FEValuesExtractors::Scalar(3)));
    std::vector<std::pair<double, unsigned int>> admitted; // (eigenvalue, m)
    std::vector<double>                          residuals;
    std::vector<BlockVector>                     vectors; // m = 0: the state's; else empty
    result.full_circle_index                  = domain == "quarter" || domain == "sector" ? -1 : 0;
    const std::vector<BaseState> base         = base_state(x);
    int                          domain_index = 0;
    for (unsigned int m = 0; m <= parameters.max_wavenumber; ++m)
      {
        if (weight(m) == 0)
          continue; // the simulated domain does not admit it (odd m on a quarter)
        SparseMatrix<double>      hessian, mass;
        AffineConstraints<double> constraints;
        SparsityPattern           sparsity;
        assemble_mode(m, base, hessian, mass, constraints, sparsity);
        // The mass without the constrained rows and the pressure (their
        // eigenvalues are then infinite and never computed).
        std::vector<bool> keep(dof_handler.n_dofs(), true);
        for (types::global_dof_index i = 0; i < keep.size(); ++i)
          keep[i] = !constraints.is_constrained(i) && !pressure_dofs.is_element(i);
        Mat                    A = Spectrum::sequential_copy(hessian, {});
        const Spectrum::Result s = Spectrum::analyse(
          A,
          [&]() { return Spectrum::sequential_copy(mass, keep); },
          pressure_dofs.n_elements(),
          stability);
        Spectrum::check(MatDestroy(&A));
        Mode mode;
        mode.wavenumber        = m;
        mode.weight            = weight(m);
        mode.index             = s.index;
        mode.negative_pivots   = s.negative_pivots;
        mode.pressure_unknowns = pressure_dofs.n_elements();
        mode.eigenvalues       = s.eigenvalues;
        mode.residuals         = s.residuals;
        if (result.full_circle_index >= 0)
          result.full_circle_index += (m == 0 ? 1 : 2) * s.index;
        domain_index += mode.weight * s.index;
        for (unsigned int k = 0; k < mode.weight; ++k)
          for (unsigned int j = 0; j < s.eigenvalues.size(); ++j)
            {
              admitted.emplace_back(s.eigenvalues[j], m);
              residuals.push_back(s.residuals[j]);
              vectors.push_back(m == 0 ? axisymmetric_mode(s.vectors[j]) : BlockVector());
            }
        result.modes.push_back(std::move(mode));
      }

    Stability::Result &d = result.domain;
    d.computed           = true;
    d.index              = domain_index;
    std::vector<unsigned int> order(admitted.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](const auto a, const auto b) {
      return admitted[a] < admitted[b];
    });
    for (const auto i : order)
      {
        d.eigenvalues.push_back(admitted[i].first);
        d.residuals.push_back(residuals[i]);
        d.modes.push_back(std::move(vectors[i]));
        d.wavenumbers.push_back(admitted[i].second);
        d.negative_eigenvalues += admitted[i].first < 0;
      }

    log << "    Fourier stability (m = 0 ... " << parameters.max_wavenumber << "): index "
        << d.index << " on the " << domain << " disc";
    if (domain == "half")
      log << ", " << result.full_circle_index << " on the full circle";
    else if (domain == "quarter")
      log << " (even m)";
    else if (domain == "sector")
      log << " (m in " << symmetry_order << "Z)";
    std::string unstable;
    for (const auto &mode : result.modes)
      if (mode.index > 0)
        unstable += " " + std::to_string(mode.wavenumber) +
                    (mode.index > 1 ? "(x" + std::to_string(mode.index) + ")" : "");
    if (!unstable.empty())
      log << ", unstable m:" << unstable;
    if (!d.eigenvalues.empty())
      {
        log << ", softest";
        for (unsigned int k = 0; k < std::min<std::size_t>(3, d.eigenvalues.size()); ++k)
          log << " " << std::setprecision(4) << d.eigenvalues[k] << " (m " << d.wavenumbers[k]
              << ")";
        if (!d.consistent())
          log << "; WARNING: " << d.negative_eigenvalues
              << " negative eigenvalues computed against the index " << d.index;
      }
    log << ", " << std::setprecision(3) << timer.wall_time() << " s" << std::endl;
    return result;
  }
} // namespace buckle
