// SPDX-License-Identifier: LGPL-2.1-or-later
// The AMG on a small disc with four Q2 element layers through the thickness
// (two on the coarse mesh, refined once), the hardest of the test meshes
// for it. Prints the FGMRES iterations of the refined mesh's Newton steps
// with the defaults (column aggregation, Chebyshev smoother), without the
// column aggregation, and with the symmetric Gauss-Seidel smoother.
// The defaults must stay bounded and, in all, below the run without the
// columns (ML's Chebyshev bound falls short on this mesh, see 'AMG
// smoother'; the counts are in the output file). Run on two ranks, where the
// partition cuts columns.
#include "test_tools.h"

namespace
{
  /**
   * The FGMRES counts of the refined mesh's Newton steps, printed: the worst
   * one and their sum.
   */
  std::pair<unsigned int, unsigned int>
  iterations(const std::string &label, const std::string &linear_solver, double &energy)
  {
    const auto s = buckle_test::run(
      buckle_test::small_disc("subsection Disc\n  set Layers through thickness = 2\nend\n"
                              "subsection Discretisation\n  set Global refinements = 1\nend\n"
                              // the preconditioner's counts at the one tolerance
                              "subsection Newton\n  set Adaptive linear tolerance = false\nend\n"
                              "subsection Linear solver\n  set Type = iterative\n" +
                              linear_solver + "end\n"));
    std::ostream &out = buckle_test::output();
    out << label << ", DoFs " << s.n_dofs << ":";
    unsigned int worst = 0, sum = 0;
    for (const auto &[step, count] : buckle_test::refined_mesh_linear_iterations(s))
      {
        out << " " << count;
        worst = std::max(worst, count);
        sum += count;
      }
    out << std::endl;
    energy = s.solution.energy.total();
    return {worst, sum};
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ostream                            &out    = buckle_test::output();
  double                                   energy = 0, energy_ml = 0, energy_gs = 0;
  const auto defaults = iterations("defaults (columns, Chebyshev)", "", energy);
  const auto without =
    iterations("without the columns", "  set AMG column aggregation = false\n", energy_ml);
  const auto gauss_seidel =
    iterations("Gauss-Seidel smoother", "  set AMG smoother = symmetric Gauss-Seidel\n", energy_gs);
  out << "defaults at most 160 iterations per step: " << (defaults.first <= 160 ? "yes" : "NO")
      << std::endl;
  out << "fewer in all than without the columns: "
      << (defaults.second < without.second ? "yes" : "NO") << std::endl;
  out << "Gauss-Seidel at most 25: " << (gauss_seidel.first <= 25 ? "yes" : "NO") << std::endl;
  const auto same = [&](const double e) { return std::abs(e - energy) <= 1e-6 * std::abs(energy); };
  out << "same Pi to 1e-6: " << (same(energy_ml) && same(energy_gs) ? "yes" : "NO")
      << ", Pi = " << buckle_test::round(energy, 6) << std::endl;
}
