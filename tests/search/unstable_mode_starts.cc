// SPDX-License-Identifier: LGPL-2.1-or-later
// 'Start from unstable modes': the flat small annulus without gravity under
// a normal traction far beyond its buckling load (dozens of unstable
// directions) is left along its two most unstable modes by deflated Newton;
// the states reached must be new solutions found that way, buckled (far from
// the flat state) and lower in energy than the flat state, each with its
// index. The sweep itself is cut short by its time limit. In a second
// round the unstable states of the first are left along their own unstable
// modes as well, and more solutions are found.
#include "test_tools.h"

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ostream                            &out = buckle_test::output();
  const auto   run  = buckle_test::run(buckle_test::buckling_annulus(R"(
subsection Deflation
  set Start from unstable modes = 2
  set Unstable mode rounds      = 2
  set Time limit                = 1
end
)"));
  const double flat = run.solution.energy.total();
  out << "flat state: index " << run.solution.index
      << " (unstable: " << (run.solution.index > 0 ? "yes" : "NO") << ")" << std::endl;
  unsigned int first_round = 0, unstable = 0, second_round = 0;
  for (const auto &r : run.solutions)
    if (r.found_by.rfind("unstable mode, round 2", 0) == 0)
      ++second_round;
    else if (r.found_by.rfind("unstable mode", 0) == 0)
      {
        ++first_round;
        unstable += r.index > 0;
        out << "solution " << r.id << " (" << r.found_by << "): buckled, |max deflection| > 0.5: "
            << (std::abs(r.max_deflection) > 0.5 ? "yes" : "NO")
            << "; below the flat state in energy: " << (r.energy.total() < flat ? "yes" : "NO")
            << "; index computed: " << (r.index >= 0 ? "yes" : "NO") << std::endl;
      }
  out << "solutions from the unstable modes: at least one: " << (first_round > 0 ? "yes" : "NO")
      << std::endl;
  // The second round starts from the unstable solutions of the first.
  out << "round 1: " << unstable << " unstable solution(s) to start from; round 2 found some: "
      << (unstable == 0 || second_round > 0 ? "yes" : "NO") << std::endl;
}
