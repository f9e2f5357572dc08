// SPDX-License-Identifier: LGPL-2.1-or-later
// The block-preconditioned iterative solver (FGMRES, AMG with rigid-body and
// plate-bending modes, pressure mass Schur complement) on a small disc: the load path on
// the coarse mesh with the direct solver, then Newton at full load on the
// refined mesh with the iterative one. Prints the FGMRES iterations of each
// Newton step there, which must stay bounded, and the solution, which must
// agree with the direct solver's (disc_parallel). Also run on two ranks, where
// ML aggregates across ghost columns that must come in whole nodes (with
// them misaligned the counts grow).
#include "test_tools.h"


int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const auto                               s = buckle_test::run(
    buckle_test::small_disc("subsection Discretisation\n  set Global refinements = 1\nend\n"
                                                          "subsection Linear solver\n  set Type = iterative\nend\n"));
  std::ostream &out = buckle_test::output();
  out << "DoFs " << s.n_dofs << std::endl;

  // ML needs 10-15 here with the column aggregation (Trilinos), 11-21 without
  // (PETSc), on one rank or two (GAMG needed 33-136 with block size 1).
  const unsigned int bound = 40;
  unsigned int       worst = 0;
  for (const auto &[step, iterations] : buckle_test::refined_mesh_linear_iterations(s))
    {
      out << "Newton step " << step << ": " << iterations << " FGMRES iterations" << std::endl;
      worst = std::max(worst, iterations);
    }
  out << "at most " << bound << " iterations per step: " << (worst <= bound ? "yes" : "NO")
      << std::endl;
  out << "Pi = " << buckle_test::round(s.solution.energy.total(), 6) << ", central deflection "
      << buckle_test::round(s.solution.central_deflection, 6) << std::endl;
}
