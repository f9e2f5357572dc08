// SPDX-License-Identifier: LGPL-2.1-or-later
// The block-preconditioned iterative solver (FGMRES, AMG with rigid-body and
// plate-bending modes, pressure mass Schur complement) on a small disc: the load path on
// the coarse mesh with the direct solver, then Newton at full load on the
// refined mesh with the iterative one. Prints the FGMRES iterations of each
// Newton step there, which must stay bounded, and its tolerance, and the solution, which must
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
  // Each step's FGMRES tolerance ('Newton/Adaptive linear tolerance'): the
  // configured 1e-3 while Newton converges slowly, tighter where it
  // converges fast, never looser.
  const unsigned int bound  = 40;
  unsigned int       worst  = 0;
  bool               looser = false;
  for (const auto &mesh : s.meshes)
    if (mesh.level == 1)
      for (unsigned int i = 0; i < mesh.newton_steps.size(); ++i)
        {
          const auto &step = mesh.newton_steps[i];
          out << "Newton step " << i + 1 << ": " << step.linear_iterations
              << " FGMRES iterations, to "
              << (step.linear_tolerance == 1e-3 ? "1e-3" :
                  step.linear_tolerance < 1e-3  ? "below 1e-3" :
                                                  "ABOVE 1e-3")
              << std::endl;
          worst  = std::max(worst, step.linear_iterations);
          looser = looser || step.linear_tolerance > 1e-3;
        }
  out << "at most " << bound << " iterations per step: " << (worst <= bound ? "yes" : "NO")
      << std::endl;
  out << "no step looser than 1e-3: " << (looser ? "NO" : "yes") << std::endl;
  out << "Pi = " << buckle_test::round(s.solution.energy.total(), 6) << ", central deflection "
      << buckle_test::round(s.solution.central_deflection, 6) << std::endl;
}
