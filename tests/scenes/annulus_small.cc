// SPDX-License-Identifier: LGPL-2.1-or-later
// A small annular electrode: the first equilibrium of the load path is
// axisymmetric (no ripples along r0 + l0/2), the half disc carries twice the
// quarter's energy, and both fringe bands load the sheet (the traction work is
// larger with kappa > 0 than without). The ripple counter, given a state
// u_z = 2 cos(6 theta) on the mesh, finds 1.5 ripples in the quarter and the
// wavelength 2 pi r / 6.
#include "test_tools.h"

#include <buckle/core/scene.h>

#include <deal.II/base/function.h>
#include <deal.II/numerics/vector_tools.h>

#include <cmath>

namespace
{
  std::string
  small_annulus(const std::string &extra)
  {
    return R"(
set Scene = annulus
set Output directory = out
subsection Loads
  set Gravity           = 0.01
  set Normal traction   = 0.1
  set Fringing strength = 0.6
  set Fringe width      = 3
end
subsection Annulus
  set Diameter                      = 80
  set Electrode outer radius        = 25
  set Electrode width               = 10
  set Element size in active region = 4
  set Element size inside           = 6
  set Element size at clamp         = 8
end
subsection Discretisation
  set Global refinements = 0
end
subsection Output
  set Write VTU = false
end
)" + extra;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ostream                            &out = buckle_test::output();
  const auto                               q   = buckle_test::run(small_annulus(""));
  const auto h = buckle_test::run(small_annulus("subsection Annulus\n set Domain = half\nend\n"));
  const auto n =
    buckle_test::run(small_annulus("subsection Loads\n set Fringing strength = 0\nend\n"));
  out << "quarter: Pi = " << buckle_test::round(q.solution.energy.total(), 6)
      << ", central deflection " << buckle_test::round(q.solution.central_deflection, 6)
      << ", ripples " << q.solution.ripples << std::endl;
  out << "half/quarter energy ratio = "
      << buckle_test::round(h.solution.energy.total() / q.solution.energy.total(), 6) << std::endl;
  out << "traction work with kappa 0.6 larger than with kappa 0: "
      << (q.solution.energy.traction < n.solution.energy.traction ? "yes" : "no") << std::endl;

  // The ripple counter on a prescribed wave.
  const buckle_test::Input input(small_annulus(""));
  const auto              &scene = input.config.scene();
  buckle::Problem          problem(MPI_COMM_WORLD, scene, 2);
  problem.make_mesh(1);
  problem.setup_system();
  struct Wave : dealii::Function<3>
  {
    Wave()
      : dealii::Function<3>(4)
    {}
    double
    value(const dealii::Point<3> &p, const unsigned int c) const override
    {
      return c == 2 ? 2.0 * std::cos(6.0 * std::atan2(p[1], p[0])) - 3.0 : 0.0;
    }
  };
  buckle::BlockVector state = problem.make_vector();
  dealii::VectorTools::interpolate(problem.mapping, problem.dof_handler, Wave(), state);
  std::vector<dealii::Point<3>> path;
  double                        length, wavelength;
  scene.ripple_path(720, path, length);
  const double radius  = std::hypot(path[0][0], path[0][1]); // r0 + l0/2
  const double ripples = buckle::SolutionMeasures::ripple_count(
    problem, problem.make_ghosted(state), path, length, wavelength);
  out << "u_z = 2 cos(6 theta) - 3: ripples " << ripples << ", wavelength / (2 pi r / 6) = "
      << buckle_test::round(wavelength / (2 * M_PI * radius / 6), 6) << std::endl;
}
