// SPDX-License-Identifier: LGPL-2.1-or-later
// With every load zero the flat, stress-free state (u = 0, p = 2 c1 + 4 c2)
// is the solution: the run must converge in zero Newton iterations.
#include "test_tools.h"

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  for (const std::string c2 : {"1", "0", "5"})
    {
      const auto s = buckle_test::run(buckle_test::small_disc(R"(
subsection Loads
  set Gravity           = 0
  set Normal traction   = 0
  set Fringing strength =
  set Fringe width      =
end
subsection Material
  set c2 = )" + c2 + "\nend\n"));
      buckle_test::output() << "c2 = " << c2 << ": Newton iterations " << s.newton_iterations
                            << ", load steps " << s.load_steps << ", max |u_z| "
                            << std::abs(s.solution.max_deflection) << ", energy "
                            << std::abs(s.solution.energy.total()) << std::endl;
    }
}
