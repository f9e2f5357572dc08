// SPDX-License-Identifier: LGPL-2.1-or-later
// A small strip (half width 30, height 40, electrode half width 15, fringe
// band of width 3, gravity so that the sheet sags): the fringe band's edges
// and the electrode edge are element faces and the loads sit where they
// should; the first equilibrium of the load path is symmetric under
// y -> H0 - y (both ends hold u_y = 0), holds u_x = 0 on x = 0 and u = 0 at
// the clamp, and its energy parts have the signs of a sheet pulled down by
// its weight and out by the tractions. The ripple counter, given
// u_z = (1 - x/L) cos(2 pi k y / H0) / 2 - 1 on the mesh, counts k ripples
// along the electrode (x = 0) with wavelength H0 / k. Bad geometry is an
// InputError naming the entry.
#include "test_tools.h"

#include <buckle/core/scene.h>
#include <buckle/fe/load_path.h>
#include <buckle/level/elasticity_system.h>

#include <deal.II/base/function.h>
#include <deal.II/base/timer.h>
#include <deal.II/grid/tria.h>
#include <deal.II/numerics/vector_tools.h>

#include <algorithm>
#include <cmath>

using namespace dealii;

namespace
{
  const double half_width = 30, height = 40, electrode = 15;

  std::string
  small_strip(const std::string &extra = "")
  {
    return R"(
set Scene = strip
set Output directory = out
subsection Loads
  set Gravity           = 0.01
  set Normal traction   = 0.1
  set Fringing strength = 0.6
  set Fringe width      = 3
end
subsection Strip
  set Half width                        = 30
  set Height                            = 40
  set Electrode half width              = 15
  set Element size along electrode      = 5
  set Element size across active region = 4
  set Element size at clamp             = 8
  set Elements across fringe band       = 2
end
subsection Discretisation
  set Global refinements = 0
end
subsection Output
  set Write VTU = false
end
)" + extra;
  }

  std::string
  input_error(const std::string &prm_text)
  {
    try
      {
        buckle_test::run(prm_text);
      }
    catch (const buckle::InputError &e)
      {
        return e.what();
      }
    return "no error";
  }

  bool
  is_face(const std::vector<double> &faces, const double x)
  {
    return std::any_of(faces.begin(), faces.end(), [x](double f) {
      return std::abs(f - x) < 1e-10;
    });
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ostream                    &out = buckle_test::output();

  const buckle_test::Input input(small_strip());
  const auto              &scene = input.config.scene();
  // The strip's boundary ids of the top and bottom faces (scenes/strip.cc).
  const types::boundary_id top = 4, bottom = 3;

  // Mesh and loads: the x coordinates of the coarse mesh's vertices.
  Triangulation<3> coarse;
  scene.create_coarse_mesh(coarse);
  std::vector<double> faces;
  for (const auto &v : coarse.get_vertices())
    if (!is_face(faces, v[0]))
      faces.push_back(v[0]);
  out << faces.size() - 1
      << " cells across the width; band edges 13.5 and 16.5 and electrode edge 15 "
      << (is_face(faces, 13.5) && is_face(faces, 15) && is_face(faces, 16.5) ? "are" : "are NOT")
      << " element faces" << std::endl;
  for (const double x : {5.0, 14.0, 16.0, 20.0})
    {
      const Tensor<1, 3> t_top    = scene.surface_traction(Point<3>(x, 7, 1), top);
      const Tensor<1, 3> t_bottom = scene.surface_traction(Point<3>(x, 7, 0), bottom);
      out << "x = " << x << ": region " << scene.region(Point<3>(x, 7, 1)) << ", top traction ("
          << buckle_test::round(t_top[0], 6) << ", " << buckle_test::round(t_top[1], 6) << ", "
          << buckle_test::round(t_top[2], 6) << "), bottom (" << buckle_test::round(t_bottom[0], 6)
          << ", " << buckle_test::round(t_bottom[1], 6) << ", "
          << buckle_test::round(t_bottom[2], 6) << ")" << std::endl;
    }

  // The first equilibrium through the program, then the same load path by
  // hand to look at the field.
  const auto s = buckle_test::run(small_strip());
  out << "DoFs " << s.n_dofs << ", Pi = " << buckle_test::round(s.solution.energy.total(), 6)
      << ", central deflection " << buckle_test::round(s.solution.central_deflection, 6)
      << ", ripples " << s.solution.ripples << std::endl;
  out << "strain energy > 0: " << (s.solution.energy.strain > 0 ? "yes" : "no")
      << ", gravity potential < 0: " << (s.solution.energy.gravity < 0 ? "yes" : "no")
      << ", traction potential < 0: " << (s.solution.energy.traction < 0 ? "yes" : "no")
      << std::endl;

  const buckle::MooneyRivlin              material(input.config.material);
  const buckle::NewtonSolver::Parameters &newton_parameters = input.config.newton;
  const buckle::LoadPath::Parameters     &path_parameters   = input.config.load_path;
  buckle::LinearSolver::Parameters        solver_parameters = input.config.linear_solver;
  solver_parameters.type                                    = "direct";

  std::ostringstream       log;
  const ConditionalOStream quiet(log, false);
  TimerOutput              timer(log, TimerOutput::never, TimerOutput::wall_times);
  buckle::Problem          problem(MPI_COMM_WORLD, scene, 2);
  buckle::ElasticitySystem system(problem, material, timer);
  system.use_linear_solver(solver_parameters);
  problem.make_mesh(0);
  problem.setup_system();
  system.setup();
  const buckle::NewtonSolver newton(newton_parameters, quiet);
  const buckle::LoadPath     path(path_parameters, newton, quiet);
  const buckle::BlockVector  reference = problem.reference_state(material.reference_pressure());
  buckle::BlockVector        state     = reference;
  double                     last_load = 0;
  path.run(system, reference, state, last_load, [](const buckle::LoadStep &) {});
  const buckle::BlockVector g = problem.make_ghosted(state);
  auto u = [&](const double x, const double y, const double z, const unsigned int c) {
    return buckle::SolutionMeasures::point_value(problem, g, Point<3>(x, y, z), c);
  };

  double uz_max = 0, asymmetry = 0, on_symmetry_plane = 0, at_clamp = 0, at_ends = 0;
  for (const double x : {0.0, 3.0, 13.5, 15.0, 17.2, 25.0})
    for (const double y : {0.0, 2.5, 7.0, 13.3, 19.0})
      for (const double z : {0.0, 0.5, 1.0})
        {
          const double uz = u(x, y, z, 2);
          uz_max          = std::max(uz_max, std::abs(uz));
          asymmetry       = std::max({asymmetry,
                                      std::abs(uz - u(x, height - y, z, 2)),
                                      std::abs(u(x, y, z, 0) - u(x, height - y, z, 0)),
                                      std::abs(u(x, y, z, 1) + u(x, height - y, z, 1))});
        }
  for (const double y : {0.0, 6.0, 20.0, 31.7, 40.0})
    for (const double z : {0.0, 0.5, 1.0})
      {
        on_symmetry_plane = std::max(on_symmetry_plane, std::abs(u(0, y, z, 0)));
        for (unsigned int c = 0; c < 3; ++c)
          at_clamp = std::max(at_clamp, std::abs(u(half_width, y, z, c)));
      }
  for (const double x : {0.0, 10.0, 15.0, 22.0, 30.0})
    at_ends = std::max({at_ends, std::abs(u(x, 0, 0.5, 1)), std::abs(u(x, height, 0.5, 1))});
  out << "max |u_z| at the samples " << buckle_test::round(uz_max, 4)
      << "; |u(x, y) - mirror of u(x, H0 - y)| / max |u_z| below 1e-12: "
      << (asymmetry <= 1e-12 * uz_max ? "yes" : "no") << std::endl;
  out << "max |u_x| on x = 0: " << buckle_test::round(on_symmetry_plane, 3)
      << ", max |u| at the clamp: " << buckle_test::round(at_clamp, 3)
      << ", max |u_y| at the ends: " << buckle_test::round(at_ends, 3) << std::endl;

  // The ripple counter on prescribed waves along the electrode.
  system.release();
  problem.make_mesh(1);
  problem.setup_system();
  for (const double k : {3.0, 2.5})
    {
      struct Wave : Function<3>
      {
        explicit Wave(const double k)
          : Function<3>(4)
          , k(k)
        {}
        double
        value(const Point<3> &p, const unsigned int c) const override
        {
          return c == 2 ?
                   0.5 * (1 - p[0] / half_width) * std::cos(2 * M_PI * k * p[1] / height) - 1.0 :
                   0.0;
        }
        const double k;
      };
      buckle::BlockVector wave = problem.make_vector();
      VectorTools::interpolate(problem.mapping, problem.dof_handler, Wave(k), wave);
      std::vector<Point<3>> points;
      double                length, wavelength;
      scene.ripple_path(720, points, length);
      const double ripples = buckle::SolutionMeasures::ripple_count(
        problem, problem.make_ghosted(wave), points, length, wavelength);
      out << "u_z = cos(2 pi " << k << " y / H0)/2 - 1: ripples " << ripples
          << ", wavelength / (H0 / " << k
          << ") = " << buckle_test::round(wavelength * k / height, 6) << std::endl;
    }

  // Bad geometry.
  out << input_error(small_strip("subsection Strip\n set Electrode half width = 30\nend\n"))
      << std::endl;
  out << input_error(small_strip("subsection Loads\n set Fringe width = 32\nend\n")) << std::endl;
  out << input_error(small_strip("subsection Strip\n set Elements across fringe band = 1\nend\n"
                                 "subsection Loads\n set Fringe placement = inside\nend\n"))
      << std::endl;
}
