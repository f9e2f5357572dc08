// SPDX-License-Identifier: LGPL-2.1-or-later
// The axisymmetric model against the 3D model on the small disc. Both meshes
// have the same radial faces and layers, so both discretise the same
// continuum solution: Pi (the 3D quarter's times 4) and the central
// deflection must agree to within what the meshes resolve, and closer on the
// refined meshes than on the coarse ones (the 3D mesh's square core and its
// curved polar cells are the only difference, and both converge). On this
// coarse disc (4 and 8 D0 elements, one layer) the gap is 2 % in Pi on the
// coarse meshes and a quarter of that after one refinement, as for two
// second-order discretisations of one solution. Last, the 3D disc started
// from the revolved axisymmetric solution converges to the nested
// iteration's solution (the same discrete equations, so Pi to 1e-8).
#include "test_tools.h"

#include <cmath>

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ostream                            &out = buckle_test::output();

  std::vector<double>             energy_gap, deflection_gap;
  std::vector<buckle::RunSummary> nested;
  for (const unsigned int level : {0u, 1u})
    {
      const std::string refinements =
        "subsection Discretisation\n  set Global refinements = " + std::to_string(level) +
        "\nend\n";
      const auto full = buckle_test::run(buckle_test::small_disc(refinements));
      nested.push_back(full);
      const auto axi =
        buckle_test::run(buckle_test::small_disc(refinements + "set Model = axisymmetric\n"));
      const double pi_3d = 4 * full.solution.energy.total();
      const double pi_2d = axi.solution.energy.total();
      energy_gap.push_back(std::abs(pi_2d - pi_3d) / std::abs(pi_3d));
      deflection_gap.push_back(
        std::abs(axi.solution.central_deflection - full.solution.central_deflection) /
        std::abs(full.solution.central_deflection));
      out << "level " << level << ": axisymmetric " << axi.n_dofs << " DoFs, Pi (full disc) "
          << buckle_test::round(pi_2d, 4) << ", central deflection "
          << buckle_test::round(axi.solution.central_deflection, 4) << "; 3D "
          << buckle_test::round(pi_3d, 4) << ", "
          << buckle_test::round(full.solution.central_deflection, 4) << std::endl;
    }
  out << "after one refinement the relative gap is below 1 % in Pi: " << (energy_gap[1] < 0.01)
      << ", below 0.5 % in the central deflection: " << (deflection_gap[1] < 0.005) << std::endl;
  out << "the gaps shrink by at least 3 with one refinement: Pi "
      << (energy_gap[1] < energy_gap[0] / 3) << ", central deflection "
      << (deflection_gap[1] < deflection_gap[0] / 3) << std::endl;

  const auto started = buckle_test::run(
    buckle_test::small_disc("subsection Discretisation\n  set Global refinements = 1\n"
                            "  set Start from axisymmetric = true\nend\n"));
  const double pi_nested  = nested[1].solution.energy.total();
  const double pi_started = started.solution.energy.total();
  out << "3D from the axisymmetric start: " << started.fine_newton_iterations
      << " Newton iterations on the final mesh (nested iteration: "
      << nested[1].fine_newton_iterations << "), the same Pi to 1e-8: "
      << (std::abs(pi_started - pi_nested) < 1e-8 * std::abs(pi_nested)) << std::endl;
}
