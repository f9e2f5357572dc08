// SPDX-License-Identifier: LGPL-2.1-or-later
// 'Start from unstable modes': the flat small annulus without gravity under
// a normal traction far beyond its buckling load (dozens of unstable
// directions) is left along its two most unstable modes by deflated Newton;
// the states reached must be new solutions found that way, buckled (far from
// the flat state) and lower in energy than the flat state, each with its
// index. The sweep itself is cut short by its time limit.
#include "test_tools.h"

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ostream                            &out = buckle_test::output();
  const auto   run  = buckle_test::run(buckle_test::buckling_annulus(R"(
subsection Deflation
  set Start from unstable modes = 2
  set Time limit                = 1
end
)"));
  const double flat = run.solution.energy.total();
  out << "flat state: index " << run.solution.index
      << " (unstable: " << (run.solution.index > 0 ? "yes" : "NO") << ")" << std::endl;
  unsigned int from_modes = 0;
  for (const auto &r : run.solutions)
    if (r.found_by.rfind("unstable mode", 0) == 0)
      {
        ++from_modes;
        out << "solution " << r.id << " (" << r.found_by << "): buckled, |max deflection| > 0.5: "
            << (std::abs(r.max_deflection) > 0.5 ? "yes" : "NO")
            << "; below the flat state in energy: " << (r.energy.total() < flat ? "yes" : "NO")
            << "; index computed: " << (r.index >= 0 ? "yes" : "NO") << std::endl;
      }
  out << "solutions from the unstable modes: at least one: " << (from_modes > 0 ? "yes" : "NO")
      << std::endl;
}
