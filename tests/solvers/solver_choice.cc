// SPDX-License-Identifier: LGPL-2.1-or-later
// 'Linear solver/Type = automatic': the choice for a mesh (one element layer
// or few DoFs: direct; else matrix-free where it can run, iterative
// elsewhere or with 'Automatic matrix-free' false), and the switch to the
// direct solver when FGMRES fails. On the small disc refined once (the load
// path on the coarse mesh of one layer, Newton on the refined one of two
// layers) with the crossover below its DoFs, the refined mesh gets the
// matrix-free FGMRES; with FGMRES allowed only 2 iterations it must give way
// to the direct solver at the first Newton step and still reach the same
// solution; likewise with its 'Automatic iteration limit' at 2 (which 'Type =
// iterative' ignores), and so must the iterative FGMRES.
#include "test_tools.h"

namespace
{
  /** The first word of a solver's description: 'direct', 'iterative' or 'matrix-free'. */
  std::string
  kind(const std::string &description)
  {
    return description.substr(0, description.find(' '));
  }

  buckle::RunSummary
  run_small_disc(const std::string &solver)
  {
    return buckle_test::run(buckle_test::small_disc(
      "subsection Discretisation\n  set Global refinements = 1\nend\n"
      "subsection Stability\n  set Enabled = false\nend\n"
      "subsection Linear solver\n  set Type = automatic\n  set Automatic crossover = 1000\n" +
      solver + "end\n"));
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ostream                            &out = buckle_test::output();

  buckle::LinearSolver::Parameters automatic;
  automatic.automatic_crossover = 30000;
  for (const auto &[dofs, layers] : std::vector<std::pair<unsigned int, unsigned int>>{
         {99162, 2}, {99162, 1}, {15323, 2}, {40000, 0}})
    for (const bool possible : {false, true})
      {
        const auto choice = automatic.choose(dofs, layers, possible);
        out << dofs << " DoFs, " << layers << " layers, matrix-free "
            << (possible ? "possible" : "not possible") << ": " << choice.parameters.type
            << (choice.parameters.fall_back_to_direct ? " (falls back)" : "") << ": "
            << choice.reason << std::endl;
      }
  automatic.automatic_matrix_free = false;
  out << "'Automatic matrix-free' false, 99162 DoFs, 2 layers, possible: "
      << automatic.choose(99162, 2, true).parameters.type << std::endl;
  automatic.automatic_matrix_free         = true;
  buckle::LinearSolver::Parameters direct = automatic;
  direct.type                             = "direct";
  out << "Type = direct, 99162 DoFs, 2 layers: " << direct.choose(99162, 2).parameters.type
      << std::endl;
  automatic.automatic_iteration_limit        = 2;
  buckle::LinearSolver::Parameters iterative = automatic;
  iterative.type                             = "iterative";
  out << "iteration limit with 'Automatic iteration limit' = 2: automatic "
      << automatic.choose(99162, 2).parameters.iteration_limit() << ", iterative "
      << iterative.choose(99162, 2).parameters.iteration_limit() << std::endl;

  const buckle::RunSummary plain   = run_small_disc("");
  const buckle::RunSummary failed  = run_small_disc("  set Maximum iterations = 2\n");
  const buckle::RunSummary limited = run_small_disc("  set Automatic iteration limit = 2\n");
  const buckle::RunSummary amg =
    run_small_disc("  set Automatic iteration limit = 2\n  set Automatic matrix-free = false\n");
  for (const auto *s : {&plain, &failed, &limited, &amg})
    {
      out << (s == &plain   ? "automatic:" :
              s == &failed  ? "automatic, FGMRES at most 2 iterations:" :
              s == &limited ? "automatic, 'Automatic iteration limit' 2:" :
                              "automatic, 'Automatic matrix-free' false, 'Automatic iteration "
                              "limit' 2:")
          << std::endl;
      for (const auto &mesh : s->meshes)
        out << "  mesh level " << mesh.level << " (" << mesh.n_dofs
            << " DoFs): " << kind(mesh.linear_solver)
            << (mesh.fallback.empty() ? "" : ", fell back: " + mesh.fallback) << "; "
            << mesh.newton_steps.size() << " Newton steps" << std::endl;
    }
  const double a = plain.solution.energy.total(), b = failed.solution.energy.total();
  const double c = limited.solution.energy.total(), d = amg.solution.energy.total();
  const auto   same = [a](const double x) { return std::abs(a - x) <= 1e-9 * std::abs(a); };
  out << "Pi = " << buckle_test::round(a, 6) << "; the same after the switch to within 1e-9: "
      << (same(b) && same(c) && same(d) ? "yes" : "NO") << std::endl;
}
