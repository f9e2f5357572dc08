// SPDX-License-Identifier: LGPL-2.1-or-later
#include <buckle/axisymmetric/axisymmetric_system.h>
#include <buckle/core/electrode_loads.h>
#include <buckle/core/material.h>
#include <buckle/mesh_generators/polar_sheet.h>
#include <buckle/scenes/circular_scene.h>

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_renumbering.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/numerics/data_out.h>
#include <deal.II/numerics/fe_field_function.h>
#include <deal.II/numerics/vector_tools.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>

namespace buckle
{
  using namespace dealii;

  namespace
  {
    /** A meridian state revolved about the axis (AxisymmetricSystem::revolved). */
    class RevolvedField : public Function<3>
    {
    public:
      RevolvedField(const DoFHandler<2> &dof_handler, Vector<double> &&values, const double outer)
        : Function<3>(4)
        , values(std::move(values))
        , field(dof_handler, this->values)
        , outer_radius(outer)
      {}

      void
      vector_value(const Point<3> &X, Vector<double> &value) const override
      {
        const double   R = std::min(std::hypot(X[0], X[1]), outer_radius);
        const double   Z = std::clamp(X[2], 0.0, ElectrodeLoads::thickness);
        Vector<double> meridian(3);
        field.vector_value(Point<2>(R, Z), meridian);
        const double cos = R > 0 ? X[0] / std::hypot(X[0], X[1]) : 1;
        const double sin = R > 0 ? X[1] / std::hypot(X[0], X[1]) : 0;
        value[0]         = meridian[0] * cos;
        value[1]         = meridian[0] * sin;
        value[2]         = meridian[1];
        value[3]         = meridian[2];
      }

      double
      value(const Point<3> &X, const unsigned int component) const override
      {
        Vector<double> v(4);
        vector_value(X, v);
        return v[component];
      }

    private:
      const Vector<double>                                values;
      const Functions::FEFieldFunction<2, Vector<double>> field;
      const double                                        outer_radius;
    };

    /** The 3D point of meridian point @p X on the ray y = 0. */
    Point<3>
    spatial(const Point<2> &X)
    {
      return Point<3>(X[0], 0, X[1]);
    }

    /**
     * The variation of F in the (r, z, theta) basis for the shape function
     * of component @p c (0 u_r, 1 u_z) with value @p phi and gradient @p g at radius @p R.
     */
    Tensor<2, 3>
    variation(const unsigned int c, const double phi, const Tensor<1, 2> &g, const double R)
    {
      Tensor<2, 3> dF;
      dF[c][0] = g[0];
      dF[c][1] = g[1];
      if (c == 0)
        dF[2][2] = phi / R;
      return dF;
    }
  } // namespace

  AxisymmetricSystem::AxisymmetricSystem(const CircularScene &scene,
                                         const MooneyRivlin  &material,
                                         const unsigned int   degree,
                                         TimerOutput         &timer)
    : scene(scene)
    , material(material)
    , timer(timer)
    , fe(FE_Q<2>(degree), 2, FE_Q<2>(degree - 1), 1)
    , dof_handler(triangulation)
  {}

  void
  AxisymmetricSystem::setup(const unsigned int refinements)
  {
    TimerOutput::Scope scope(timer, "setup");
    dof_handler.clear();
    triangulation.clear();
    scene.create_meridian_mesh(triangulation);
    triangulation.refine_global(refinements);
    dof_handler.distribute_dofs(fe);
    const std::vector<unsigned int> blocks = {0, 0, 1};
    DoFRenumbering::component_wise(dof_handler, blocks);
    const std::vector<types::global_dof_index> per_block =
      DoFTools::count_dofs_per_fe_block(dof_handler, blocks);
    partitioning = {complete_index_set(per_block[0]), complete_index_set(per_block[1])};

    const FEValuesExtractors::Vector displacement(0);
    const FEValuesExtractors::Scalar radial(0);
    constraints.clear();
    VectorTools::interpolate_boundary_values(dof_handler,
                                             PolarSheet::clamp,
                                             Functions::ZeroFunction<2>(3),
                                             constraints,
                                             fe.component_mask(displacement));
    VectorTools::interpolate_boundary_values(dof_handler,
                                             PolarSheet::axis,
                                             Functions::ZeroFunction<2>(3),
                                             constraints,
                                             fe.component_mask(radial));
    constraints.close();

    DynamicSparsityPattern dsp(dof_handler.n_dofs());
    DoFTools::make_sparsity_pattern(dof_handler, dsp, constraints, false);
    jacobian.clear();
    sparsity.copy_from(dsp);
    jacobian.reinit(sparsity);
    residual.reinit(dof_handler.n_dofs());
    assemble_external_force();
    jacobian_ready = false;
    factorised     = false;
  }

  Tensor<2, 3>
  AxisymmetricSystem::deformation_gradient(const Tensor<1, 2> &u,
                                           const Tensor<2, 2> &grad_u,
                                           const double        R) const
  {
    // Meridian (r, z) and hoop: the prestretch's lambda_p, lambda_p^-2, lambda_p.
    const Prestretch &stretch     = scene.prestretch();
    const double      diagonal[3] = {stretch.stretch(0), stretch.stretch(2), stretch.stretch(0)};
    Tensor<2, 3>      F;
    for (unsigned int a = 0; a < 2; ++a)
      for (unsigned int b = 0; b < 2; ++b)
        F[a][b] = (a == b ? diagonal[a] : 0.0) + grad_u[a][b];
    F[2][2] = diagonal[2] + u[0] / R;
    return F;
  }

  Vector<double>
  AxisymmetricSystem::serial(const BlockVector &x) const
  {
    Vector<double> v(dof_handler.n_dofs());
    const auto     n_u = partitioning[0].size();
    for (types::global_dof_index i = 0; i < n_u; ++i)
      v[i] = x.block(0)(i);
    for (types::global_dof_index i = 0; i < partitioning[1].size(); ++i)
      v[n_u + i] = x.block(1)(i);
    return v;
  }

  void
  AxisymmetricSystem::from_serial(const Vector<double> &v, BlockVector &x) const
  {
    if (x.n_blocks() != 2 || x.size() != v.size())
      x.reinit(partitioning, MPI_COMM_SELF);
    const auto n_u = partitioning[0].size();
    for (types::global_dof_index i = 0; i < n_u; ++i)
      x.block(0)(i) = v[i];
    for (types::global_dof_index i = 0; i < partitioning[1].size(); ++i)
      x.block(1)(i) = v[n_u + i];
    x.compress(VectorOperation::insert);
  }

  BlockVector
  AxisymmetricSystem::external_force_vector() const
  {
    BlockVector f;
    from_serial(external_force, f);
    return f;
  }

  BlockVector
  AxisymmetricSystem::reference_state(const double p0) const
  {
    BlockVector x(partitioning, MPI_COMM_SELF);
    x.block(1) = p0;
    return x;
  }

  double
  AxisymmetricSystem::assemble(const Vector<double> &x, const bool with_jacobian)
  {
    const unsigned int               degree = fe.degree;
    const QGauss<2>                  quadrature(degree + 1);
    FEValues<2>                      fe_values(fe,
                          quadrature,
                          update_values | update_gradients | update_quadrature_points |
                            update_JxW_values);
    const unsigned int               n_dofs = fe.n_dofs_per_cell();
    const unsigned int               n_q    = quadrature.size();
    const FEValuesExtractors::Vector displacement(0);
    const FEValuesExtractors::Scalar pressure(2);

    FullMatrix<double>                   cell_matrix(n_dofs, n_dofs);
    Vector<double>                       cell_residual(n_dofs);
    std::vector<types::global_dof_index> dof_indices(n_dofs);
    std::vector<Tensor<1, 2>>            u(n_q);
    std::vector<Tensor<2, 2>>            grad_u(n_q);
    std::vector<double>                  p_values(n_q);
    std::vector<unsigned int>            component(n_dofs);
    for (unsigned int i = 0; i < n_dofs; ++i)
      component[i] = fe.system_to_component_index(i).first;
    std::vector<Tensor<2, 3>> dF(n_dofs);   // variation of F by each displacement function
    std::vector<Tensor<2, 3>> A_dF(n_dofs); // A : dF_j
    std::vector<double>       phi(n_dofs);
    std::vector<double>       pressure_coupling(n_dofs); // J F^{-T} : dF_i

    double min_J = std::numeric_limits<double>::max();
    if (with_jacobian)
      jacobian = 0;
    residual = 0;
    for (const auto &cell : dof_handler.active_cell_iterators())
      {
        fe_values.reinit(cell);
        cell_matrix   = 0;
        cell_residual = 0;
        fe_values[displacement].get_function_values(x, u);
        fe_values[displacement].get_function_gradients(x, grad_u);
        fe_values[pressure].get_function_values(x, p_values);
        for (unsigned int q = 0; q < n_q; ++q)
          {
            const double       R  = fe_values.quadrature_point(q)[0];
            const Tensor<2, 3> F  = deformation_gradient(u[q], grad_u[q], R);
            const double       J  = determinant(F);
            const double       p  = p_values[q];
            const Tensor<2, 3> P  = material.first_piola_kirchhoff(F, p);
            const Tensor<2, 3> JH = J * transpose(invert(F));
            const double       w  = 2.0 * M_PI * R * fe_values.JxW(q);
            min_J                 = std::min(min_J, J);
            const Tensor<4, 3> A  = with_jacobian ? material.tangent(F, p) : Tensor<4, 3>();
            for (unsigned int i = 0; i < n_dofs; ++i)
              {
                phi[i] = fe_values.shape_value(i, q);
                if (component[i] < 2)
                  {
                    dF[i] = variation(component[i], phi[i], fe_values.shape_grad(i, q), R);
                    pressure_coupling[i] = scalar_product(JH, dF[i]);
                    cell_residual(i) += scalar_product(P, dF[i]) * w;
                    if (with_jacobian)
                      A_dF[i] = double_contract<2, 0, 3, 1>(A, dF[i]);
                  }
                else
                  cell_residual(i) -= (J - 1.0) * phi[i] * w;
              }
            if (with_jacobian)
              for (unsigned int i = 0; i < n_dofs; ++i)
                for (unsigned int j = 0; j < n_dofs; ++j)
                  {
                    if (component[i] < 2 && component[j] < 2)
                      cell_matrix(i, j) += scalar_product(dF[i], A_dF[j]) * w;
                    else if (component[i] < 2)
                      cell_matrix(i, j) -= pressure_coupling[i] * phi[j] * w;
                    else if (component[j] < 2)
                      cell_matrix(i, j) -= pressure_coupling[j] * phi[i] * w;
                  }
          }
        cell->get_dof_indices(dof_indices);
        if (with_jacobian)
          constraints.distribute_local_to_global(
            cell_matrix, cell_residual, dof_indices, jacobian, residual);
        else
          constraints.distribute_local_to_global(cell_residual, dof_indices, residual);
      }
    return min_J;
  }

  void
  AxisymmetricSystem::assemble_external_force()
  {
    const QGauss<2>                      quadrature(fe.degree + 1);
    const QGauss<1>                      face_quadrature(fe.degree + 1);
    FEValues<2>                          fe_values(fe,
                          quadrature,
                          update_values | update_quadrature_points | update_JxW_values);
    FEFaceValues<2>                      fe_face_values(fe,
                                   face_quadrature,
                                   update_values | update_quadrature_points | update_JxW_values);
    const unsigned int                   n_dofs = fe.n_dofs_per_cell();
    Vector<double>                       cell_force(n_dofs);
    std::vector<types::global_dof_index> dof_indices(n_dofs);
    // The (r, z) components are the 3D (x, z) ones on the ray y = 0.
    const auto add = [&](const FEValuesBase<2> &values, const auto &force) {
      for (unsigned int q = 0; q < values.n_quadrature_points; ++q)
        {
          const Point<2>     X = values.quadrature_point(q);
          const Tensor<1, 3> f = force(X);
          const double       w = 2.0 * M_PI * X[0] * values.JxW(q);
          for (unsigned int i = 0; i < n_dofs; ++i)
            {
              const unsigned int c = fe.system_to_component_index(i).first;
              if (c < 2)
                cell_force(i) += f[c == 0 ? 0 : 2] * values.shape_value(i, q) * w;
            }
        }
    };

    external_force.reinit(dof_handler.n_dofs());
    for (const auto &cell : dof_handler.active_cell_iterators())
      {
        fe_values.reinit(cell);
        cell_force = 0;
        add(fe_values, [&](const Point<2> &X) { return scene.body_force(spatial(X)); });
        for (const unsigned int f : cell->face_indices())
          if (cell->face(f)->at_boundary() &&
              scene.is_loaded_boundary(cell->face(f)->boundary_id()))
            {
              fe_face_values.reinit(cell, f);
              const types::boundary_id id = cell->face(f)->boundary_id();
              add(fe_face_values,
                  [&](const Point<2> &X) { return scene.surface_traction(spatial(X), id); });
            }
        cell->get_dof_indices(dof_indices);
        constraints.distribute_local_to_global(cell_force, dof_indices, external_force);
      }
    external_force_norm = external_force.l2_norm();
  }

  NonlinearSystem::Evaluation
  AxisymmetricSystem::evaluate(const BlockVector &x, const double load, const bool with_jacobian)
  {
    TimerOutput::Scope scope(timer, with_jacobian ? "assemble Jacobian" : "assemble residual");
    Evaluation         e;
    e.min_J = assemble(serial(x), with_jacobian);
    residual.add(-load, external_force);
    jacobian_ready  = with_jacobian;
    factorised      = false;
    e.residual_norm = residual.l2_norm();
    e.admissible    = std::isfinite(e.residual_norm) && e.min_J > 0;
    return e;
  }

  unsigned int
  AxisymmetricSystem::solve_for_update(BlockVector &dx)
  {
    Vector<double> rhs(residual);
    rhs *= -1.0;
    BlockVector b;
    from_serial(rhs, b);
    return solve_linear(b, dx);
  }

  unsigned int
  AxisymmetricSystem::solve_linear(const BlockVector &rhs, BlockVector &x)
  {
    Assert(jacobian_ready, ExcMessage("solve_linear() needs a Jacobian"));
    TimerOutput::Scope scope(timer, "linear solve");
    if (!factorised)
      factorisation.factorize(jacobian);
    factorised       = true;
    Vector<double> v = serial(rhs);
    factorisation.solve(v);
    constraints.distribute(v);
    from_serial(v, x);
    return 1;
  }

  double
  AxisymmetricSystem::load_scale(const double load) const
  {
    return load * external_force_norm;
  }

  void
  AxisymmetricSystem::update_external_force()
  {
    TimerOutput::Scope scope(timer, "setup");
    assemble_external_force();
  }

  EnergyParts
  AxisymmetricSystem::energy(const BlockVector &x, const double load) const
  {
    const Vector<double> v = serial(x);
    const QGauss<2>      quadrature(fe.degree + 1);
    const QGauss<1>      face_quadrature(fe.degree + 1);
    const UpdateFlags    flags = update_values | update_quadrature_points | update_JxW_values;
    FEValues<2>          fe_values(fe, quadrature, flags | update_gradients);
    FEFaceValues<2>      fe_face_values(fe, face_quadrature, flags);
    const FEValuesExtractors::Vector displacement(0);
    std::vector<Tensor<1, 2>>        u(quadrature.size());
    std::vector<Tensor<2, 2>>        grad_u(quadrature.size());
    std::vector<Tensor<1, 2>>        u_face(face_quadrature.size());
    const auto                       work = [](const Tensor<1, 3> &f, const Tensor<1, 2> &w) {
      return f[0] * w[0] + f[2] * w[1];
    };

    EnergyParts e;
    for (const auto &cell : dof_handler.active_cell_iterators())
      {
        fe_values.reinit(cell);
        fe_values[displacement].get_function_values(v, u);
        fe_values[displacement].get_function_gradients(v, grad_u);
        for (unsigned int q = 0; q < quadrature.size(); ++q)
          {
            const Point<2> X = fe_values.quadrature_point(q);
            const double   w = 2.0 * M_PI * X[0] * fe_values.JxW(q);
            e.strain += material.strain_energy(deformation_gradient(u[q], grad_u[q], X[0])) * w;
            e.gravity -= load * work(scene.body_force(spatial(X)), u[q]) * w;
          }
        for (const unsigned int f : cell->face_indices())
          if (cell->face(f)->at_boundary() &&
              scene.is_loaded_boundary(cell->face(f)->boundary_id()))
            {
              fe_face_values.reinit(cell, f);
              fe_face_values[displacement].get_function_values(v, u_face);
              const types::boundary_id id = cell->face(f)->boundary_id();
              for (unsigned int q = 0; q < face_quadrature.size(); ++q)
                {
                  const Point<2> X = fe_face_values.quadrature_point(q);
                  e.traction -= load * work(scene.surface_traction(spatial(X), id), u_face[q]) *
                                2.0 * M_PI * X[0] * fe_face_values.JxW(q);
                }
            }
      }
    return e;
  }

  double
  AxisymmetricSystem::point_value(const BlockVector &x,
                                  const double       R,
                                  const double       Z,
                                  const unsigned int component) const
  {
    Vector<double> value(3);
    VectorTools::point_value(dof_handler, serial(x), Point<2>(R, Z), value);
    return value[component];
  }

  double
  AxisymmetricSystem::thickness(const BlockVector &x) const
  {
    const Vector<double> v = serial(x);
    Vector<double>       top(3), bottom(3);
    VectorTools::point_value(dof_handler, v, Point<2>(0, ElectrodeLoads::thickness), top);
    VectorTools::point_value(dof_handler, v, Point<2>(0, 0), bottom);
    // Through the prestretched thickness lambda_p^-2 D0 and the displacement from it.
    const double D = scene.prestretch().stretch(2) * ElectrodeLoads::thickness;
    return std::hypot(top[0] - bottom[0], D + top[1] - bottom[1]);
  }

  double
  AxisymmetricSystem::max_deflection(const BlockVector &x) const
  {
    const IndexSet u_z =
      DoFTools::extract_dofs(dof_handler, fe.component_mask(FEValuesExtractors::Scalar(1)));
    double extreme = 0;
    for (const auto i : u_z)
      if (std::abs(x.block(0)(i)) > std::abs(extreme))
        extreme = x.block(0)(i);
    return extreme;
  }

  std::vector<ProfilePoint>
  AxisymmetricSystem::midline_profile(const BlockVector &x) const
  {
    std::set<double> faces;
    for (const auto &cell : triangulation.active_cell_iterators())
      for (const unsigned int v : cell->vertex_indices())
        faces.insert(cell->vertex(v)[0]);
    std::vector<double> radii;
    for (auto it = faces.begin(); it != faces.end(); ++it)
      {
        const auto next = std::next(it);
        for (unsigned int k = 0; k < fe.degree && next != faces.end(); ++k)
          radii.push_back(*it + (*next - *it) * k / fe.degree);
        if (next == faces.end())
          radii.push_back(*it);
      }
    const Vector<double>      v = serial(x);
    const double              Z = 0.5 * ElectrodeLoads::thickness;
    std::vector<ProfilePoint> profile;
    Vector<double>            value(3);
    for (const double R : radii)
      {
        VectorTools::point_value(dof_handler, v, Point<2>(R, Z), value);
        // On the mounted sheet: the radius lambda_p R, displaced by u.
        const double r = scene.prestretch().stretch(0) * R;
        profile.push_back({r, Point<3>(r + value[0], 0, Z + value[1])});
      }
    return profile;
  }

  std::unique_ptr<Function<3>>
  AxisymmetricSystem::revolved(const BlockVector &x) const
  {
    double outer = 0;
    for (const auto &v : triangulation.get_vertices())
      outer = std::max(outer, v[0]);
    return std::make_unique<RevolvedField>(dof_handler, serial(x), outer);
  }

  std::string
  AxisymmetricSystem::vtu(const BlockVector &x) const
  {
    const Vector<double> v = serial(x);
    Vector<float>        region(triangulation.n_active_cells());
    for (const auto &cell : triangulation.active_cell_iterators())
      region[cell->active_cell_index()] = scene.region(spatial(cell->center()));
    DataOut<2> data_out;
    data_out.attach_dof_handler(dof_handler);
    const std::vector<std::string> names = {"displacement", "displacement", "pressure"};
    const std::vector<DataComponentInterpretation::DataComponentInterpretation> kinds = {
      DataComponentInterpretation::component_is_part_of_vector,
      DataComponentInterpretation::component_is_part_of_vector,
      DataComponentInterpretation::component_is_scalar};
    data_out.add_data_vector(v, names, DataOut<2>::type_dof_data, kinds);
    data_out.add_data_vector(region, "region");
    data_out.build_patches(fe.degree);
    std::ostringstream s;
    data_out.write_vtu(s);
    return s.str();
  }
} // namespace buckle
