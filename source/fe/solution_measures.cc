// SPDX-License-Identifier: LGPL-2.1-or-later
#include <buckle/core/electrode_loads.h>
#include <buckle/core/scene.h>
#include <buckle/fe/solution_measures.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/lac/vector.h>
#include <deal.II/numerics/vector_tools.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace buckle
{
  using namespace dealii;

  namespace SolutionMeasures
  {
    Vector<double>
    field_value(const Problem &problem, const BlockVector &ghosted, const Point<3> &X)
    {
      Vector<double> value(4);
      int            found = 0;
      // A point on a face between ranks lies in cells of both; take any
      // locally owned one (the field is continuous).
      try
        {
          const auto hits = GridTools::find_all_active_cells_around_point(problem.mapping,
                                                                          problem.dof_handler,
                                                                          X,
                                                                          1e-10);
          for (const auto &hit : hits)
            if (hit.first.state() == IteratorState::valid && hit.first->is_locally_owned())
              {
                const Quadrature<3> q(GeometryInfo<3>::project_to_unit_cell(hit.second));
                FEValues<3>         fe_values(problem.mapping, problem.fe, q, update_values);
                fe_values.reinit(hit.first);
                std::vector<Vector<double>> v(1, Vector<double>(4));
                fe_values.get_function_values(ghosted, v);
                value = v[0];
                found = 1;
                break;
              }
        }
      catch (...)
        {
          // Not in this rank's part of the mesh.
        }
      const int n_found = Utilities::MPI::sum(found, problem.comm);
      AssertThrow(n_found > 0, ExcMessage("point outside the mesh"));
      std::vector<double> local(value.begin(), value.end()), sums(4);
      Utilities::MPI::sum(local, problem.comm, sums);
      for (unsigned int c = 0; c < 4; ++c)
        value[c] = sums[c] / n_found;
      return value;
    }

    double
    point_value(const Problem     &problem,
                const BlockVector &ghosted,
                const Point<3>    &X,
                const unsigned int component)
    {
      return field_value(problem, ghosted, X)[component];
    }

    double
    max_deflection(const Problem &problem, const BlockVector &owned)
    {
      ComponentMask mask(4, false);
      mask.set(2, true);
      const IndexSet z_dofs = DoFTools::extract_dofs(problem.dof_handler, mask);
      double         hi     = -std::numeric_limits<double>::max();
      double         lo     = std::numeric_limits<double>::max();
      for (const auto i : z_dofs)
        {
          hi = std::max(hi, owned(i));
          lo = std::min(lo, owned(i));
        }
      hi = Utilities::MPI::max(hi, problem.comm);
      lo = Utilities::MPI::min(lo, problem.comm);
      return (std::abs(lo) > std::abs(hi)) ? lo : hi;
    }

    std::vector<ProfilePoint>
    midline_profile(const Problem &problem, const BlockVector &ghosted)
    {
      const FESystem<3>                   &fe          = problem.fe;
      const std::vector<Point<3>>         &unit_points = fe.get_unit_support_points();
      std::vector<types::global_dof_index> dof_indices(fe.n_dofs_per_cell());
      std::vector<std::array<double, 4>>   local;

      for (const auto &cell : problem.dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            cell->get_dof_indices(dof_indices);
            for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
              {
                const auto ci = fe.system_to_component_index(i);
                if (ci.first != 0)
                  continue;
                const Point<3> X =
                  problem.mapping.transform_unit_to_real_cell(cell, unit_points[i]);
                double s;
                if (!problem.scene.on_midline(X, s))
                  continue;
                // The current position: the reference point, prestretched, displaced.
                const Point<3>        Y   = X + problem.scene.prestretch().displacement(X);
                std::array<double, 4> row = {{s, Y[0], Y[1], Y[2]}};
                for (unsigned int d = 0; d < 3; ++d)
                  row[1 + d] += ghosted(dof_indices[fe.component_to_system_index(d, ci.second)]);
                local.push_back(row);
              }
          }

      const auto                all = Utilities::MPI::gather(problem.comm, local, 0);
      std::vector<ProfilePoint> profile;
      if (Utilities::MPI::this_mpi_process(problem.comm) != 0)
        return profile;
      std::vector<std::array<double, 4>> rows;
      for (const auto &part : all)
        rows.insert(rows.end(), part.begin(), part.end());
      std::sort(rows.begin(), rows.end());
      for (const auto &r : rows)
        if (profile.empty() || r[0] - profile.back().coordinate > 1e-9 * (1 + std::abs(r[0])))
          profile.push_back({r[0], Point<3>(r[1], r[2], r[3])});
      return profile;
    }

    double
    thickness(const Problem &problem, const BlockVector &ghosted)
    {
      const Scene       &scene  = problem.scene;
      const Point<3>     centre = scene.central_point();
      const Point<3>     top(centre[0], centre[1], ElectrodeLoads::thickness);
      const Point<3>     bottom(centre[0], centre[1], 0.0);
      const Tensor<1, 3> gap = top - bottom + scene.prestretch().displacement(top) -
                               scene.prestretch().displacement(bottom);
      const std::vector<Point<3>> faces{top, bottom};
      double                      squared = 0;
      for (unsigned int c = 0; c < 3; ++c)
        {
          const std::vector<double> u = path_values(problem, ghosted, faces, c);
          squared += std::pow(gap[c] + u[0] - u[1], 2);
        }
      return std::sqrt(squared);
    }

    std::vector<double>
    path_values(const Problem               &problem,
                const BlockVector           &ghosted,
                const std::vector<Point<3>> &points,
                const unsigned int           component)
    {
      std::vector<double> values(points.size());
      for (unsigned int k = 0; k < points.size(); ++k)
        values[k] = point_value(problem, ghosted, points[k], component);
      return values;
    }

    double
    ripple_amplitude(const Problem               &problem,
                     const BlockVector           &ghosted,
                     const std::vector<Point<3>> &points)
    {
      const std::vector<double> uz = path_values(problem, ghosted, points, 2);
      return 0.5 *
             (*std::max_element(uz.begin(), uz.end()) - *std::min_element(uz.begin(), uz.end()));
    }

    double
    constraint_violation(const Problem &problem, const BlockVector &owned)
    {
      BlockVector admissible(owned);
      problem.constraints.distribute(admissible);
      admissible -= owned;
      return admissible.linfty_norm();
    }

    double
    ripple_count(const Problem               &problem,
                 const BlockVector           &ghosted,
                 const std::vector<Point<3>> &points,
                 const double                 length,
                 double                      &wavelength)
    {
      AssertThrow(points.size() >= 2, ExcMessage("a ripple path needs at least two points"));
      const std::vector<double> uz   = path_values(problem, ghosted, points, 2);
      double                    mean = 0;
      for (const double v : uz)
        mean += v / points.size();
      const double amplitude =
        *std::max_element(uz.begin(), uz.end()) - *std::min_element(uz.begin(), uz.end());
      // A sheet whose u_z varies along the path by less than 1 % of the
      // thickness (or 0.1 % of its deflection) is not rippled: such variation
      // is the discretisation's, not a buckling mode's. Crossings count with a
      // hysteresis of 10 % of the amplitude.
      unsigned int changes = 0;
      int          sign    = 0;
      if (amplitude < std::max(1e-2 * ElectrodeLoads::thickness, 1e-3 * std::abs(mean)))
        {
          wavelength = 0;
          return 0;
        }
      for (const double v : uz)
        {
          const double d = v - mean;
          if (std::abs(d) < 0.1 * amplitude)
            continue;
          const int s = d > 0 ? 1 : -1;
          if (sign != 0 && s != sign)
            ++changes;
          sign = s;
        }
      // A ripple is a crest and a trough: half ripples occur at the path's ends.
      const double n = 0.5 * changes;
      wavelength     = (n > 0) ? length / n : 0.0;
      return n;
    }

    ErrorNorms
    errors(const Problem &problem, const BlockVector &ghosted, const Function<3> &exact)
    {
      const QGauss<3>                  quadrature(problem.fe.degree + 2);
      Vector<double>                   cellwise(problem.triangulation.n_active_cells());
      const ComponentSelectFunction<3> u_mask(std::make_pair(0u, 3u), 4);
      const ComponentSelectFunction<3> p_mask(3, 4);
      auto norm = [&](const ComponentSelectFunction<3> &mask, const VectorTools::NormType type) {
        VectorTools::integrate_difference(
          problem.mapping, problem.dof_handler, ghosted, exact, cellwise, quadrature, type, &mask);
        return VectorTools::compute_global_error(problem.triangulation, cellwise, type);
      };
      ErrorNorms e;
      e.u_L2 = norm(u_mask, VectorTools::L2_norm);
      e.u_H1 = norm(u_mask, VectorTools::H1_seminorm);
      e.p_L2 = norm(p_mask, VectorTools::L2_norm);
      return e;
    }
  } // namespace SolutionMeasures
} // namespace buckle
