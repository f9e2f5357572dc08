// The AMG's column aggregation (Trilinos back end) on a small disc with four
// Q2 element layers through the thickness (two on the coarse mesh, refined
// once): with it, the first AMG level makes each through-thickness column of
// nine nodes one aggregate; without it, ML's own aggregation makes two per
// column. Prints the FGMRES iterations of the refined mesh's Newton steps
// both ways: with the columns they must stay bounded and be fewer (measured
// 2026-12-17 on two ranks: 65-114 with, 105-190 without; one rank gives the
// same to a few iterations). On this small disc the four layers still cost
// about five times the iterations of two (disc_iterative: 11-21); on the
// paper's disc the columns bring the 8x larger problem's 63-257 down to 18-38
// (README). Run on two ranks, where the partition cuts columns.
#include "test_tools.h"

namespace
{
  /** The worst FGMRES count of the refined mesh's Newton steps, printed. */
  unsigned int
  worst_iterations(const bool column_aggregation, double &energy)
  {
    std::ostringstream log;
    const auto         s = buckle_test::run(
      buckle_test::small_disc(std::string("subsection Disc\n  set Layers through thickness = 2\nend\n"
                                          "subsection Discretisation\n  set Global refinements = 1\nend\n"
                                          "subsection Linear solver\n  set Type = iterative\n"
                                          "  set AMG column aggregation = ") +
                              (column_aggregation ? "true" : "false") + "\nend\n"),
      MPI_COMM_WORLD,
      &log);
    std::ostream &out = buckle_test::output();
    out << "column aggregation " << (column_aggregation ? "on" : "off") << ", DoFs " << s.n_dofs
        << ":";
    unsigned int worst = 0;
    for (const auto &[step, iterations] : buckle_test::refined_mesh_linear_iterations(log.str()))
      {
        out << " " << iterations;
        worst = std::max(worst, iterations);
      }
    out << std::endl;
    energy = s.solution.energy.total();
    return worst;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ostream                            &out = buckle_test::output();
  double                                   energy_columns = 0, energy_ml = 0;
  const unsigned int                       with    = worst_iterations(true, energy_columns);
  const unsigned int                       without = worst_iterations(false, energy_ml);
  const unsigned int                       bound   = 160;
  out << "with columns at most " << bound << " iterations per step: " << (with <= bound ? "yes" : "NO")
      << std::endl;
  out << "fewer than without: " << (with < without ? "yes" : "NO") << std::endl;
  out << "same Pi to 1e-6: " << (std::abs(energy_columns - energy_ml) <= 1e-6 * std::abs(energy_ml) ? "yes" : "NO")
      << ", Pi = " << buckle_test::round(energy_columns, 6) << std::endl;
}
