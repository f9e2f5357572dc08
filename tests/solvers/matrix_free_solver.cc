// SPDX-License-Identifier: LGPL-2.1-or-later
// 'Linear solver/Type = matrix-free': Newton's solves by FGMRES on the
// Jacobian's product without a matrix, preconditioned with one geometric
// multigrid V-cycle for the displacement block. On the small disc refined
// once (one element layer through the thickness, two on the refined mesh;
// nested iteration: the load path on the
// coarse mesh by the direct solver, Newton on the refined one), it must
// reach the Pi of 'Type = iterative' (assembled Jacobian, AMG) to 1e-8
// relative, without falling back to the direct solver.
#include "test_tools.h"

namespace
{
  buckle::RunSummary
  run_small_disc(const std::string &type)
  {
    return buckle_test::run(
      buckle_test::small_disc("subsection Discretisation\n  set Global refinements = 1\n"
                              "  set Nested iteration = true\nend\n"
                              "subsection Stability\n  set Enabled = false\nend\n"
                              "subsection Linear solver\n  set Type = " +
                              type + "\n  set Relative tolerance = 1e-6\nend\n"));
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ostream                            &out = buckle_test::output();

  const buckle::RunSummary iterative   = run_small_disc("iterative");
  const buckle::RunSummary matrix_free = run_small_disc("matrix-free");
  for (const auto *s : {&iterative, &matrix_free})
    {
      out << (s == &iterative ? "iterative:" : "matrix-free:") << std::endl;
      for (const auto &mesh : s->meshes)
        out << "  mesh level " << mesh.level << " (" << mesh.n_dofs
            << " DoFs): " << mesh.linear_solver.substr(0, mesh.linear_solver.find(' '))
            << "; fell back: " << (mesh.fallback.empty() ? "no" : "YES: " + mesh.fallback)
            << std::endl;
    }
  const double a = iterative.solution.energy.total(), b = matrix_free.solution.energy.total();
  out << "Pi = " << buckle_test::round(a, 6) << "; matrix-free the same to 1e-8: "
      << (std::abs(a - b) <= 1e-8 * std::abs(a) ? "yes" : "NO") << std::endl;
  bool fell_back = false;
  for (const auto &mesh : matrix_free.meshes)
    fell_back = fell_back || !mesh.fallback.empty();
  out << "matrix-free without falling back: " << (fell_back ? "NO" : "yes") << std::endl;
}
