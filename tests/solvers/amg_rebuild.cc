// SPDX-License-Identifier: LGPL-2.1-or-later
// The iterative solver with 'AMG reuse factor = 0': the AMG hierarchy is
// built anew for every Newton step's Jacobian on the refined small disc
// (PETSc's PCML forgets the node coordinates when it sets up again, so the
// back end must give them to each new hierarchy). Prints the FGMRES
// iterations per step, which must stay those of a fresh hierarchy, and the
// solution, which must be disc_iterative's.
#include "test_tools.h"
int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const auto                               s = buckle_test::run(
    buckle_test::small_disc("subsection Discretisation\n  set Global refinements = 1\nend\n"
                                                          "subsection Newton\n  set Adaptive linear tolerance = false\nend\n"
                                                          "subsection Linear solver\n  set Type = iterative\n"
                                                          "  set AMG reuse factor = 0\nend\n"));
  std::ostream &out = buckle_test::output();
  out << "DoFs " << s.n_dofs << std::endl;
  const unsigned int bound = 40;
  unsigned int       worst = 0;
  const auto         steps = buckle_test::refined_mesh_linear_iterations(s);
  for (const auto &[step, iterations] : steps)
    {
      out << "Newton step " << step << ": " << iterations << " FGMRES iterations" << std::endl;
      worst = std::max(worst, iterations);
    }
  out << steps.size() << " steps, at most " << bound
      << " iterations each: " << (steps.size() > 1 && worst <= bound ? "yes" : "NO") << std::endl;
  out << "Pi = " << buckle_test::round(s.solution.energy.total(), 6) << ", central deflection "
      << buckle_test::round(s.solution.central_deflection, 6) << std::endl;
}
