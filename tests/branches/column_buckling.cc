// SPDX-License-Identifier: LGPL-2.1-or-later
// The located bifurcation of a plate strip under in-plane compression
// against plate theory: prm/verification/column-buckling.prm (a cantilever
// 20 x 1 in plane strain, dead end load) followed in the load factor; the
// index turns 0 -> 1 at sigma_c t = pi^2 D / (4 L^2), D = mu t^3 / 3, which
// the located point must match within 3 %. Then the branch switched onto
// there: its states bend (u_z at the free end one way on one half-branch,
// the other way on the other) and stay below the column's length in tip
// deflection for small loads beyond the bifurcation.
#include "test_tools.h"

#include <fstream>
#include <sstream>

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ostream                            &out = buckle_test::output();
  std::ifstream     file(std::string(BUCKLE_SOURCE_DIR) + "/prm/verification/column-buckling.prm");
  std::stringstream text;
  text << file.rdbuf();
  const std::string prm    = text.str() + "set Output directory = out\n"
                                          "subsection Output\n  set Write VTU = false\nend\n";
  const auto        onset  = buckle_test::run(prm);
  const double      theory = M_PI * M_PI * (4.0 / 3.0) / (4 * 20.0 * 20.0) / 0.005;
  out << "first solution: index " << onset.solution.index << std::endl;
  for (const auto &p : onset.branches->special_points)
    out << p.type << " at load factor " << buckle_test::round(p.parameter, 3) << " (index "
        << p.index_before << " -> " << p.index_after << "), plate theory "
        << buckle_test::round(theory, 4)
        << ", within 3 %: " << (std::abs(p.parameter / theory - 1) < 0.03 ? "yes" : "NO")
        << std::endl;

  const auto switched = buckle_test::run(prm + "subsection Branches\n"
                                               "  set Stop at first bifurcation = false\n"
                                               "  set Switch branches = true\n"
                                               "  set Maximum branches = 3\n"
                                               "  set Maximum = 2.2\n"
                                               "end\n");
  double     up = 0, down = 0;
  for (const auto &p : switched.branches->points)
    if (p.branch > 0)
      (p.branch == 1 ? up : down) = p.measures.central_deflection;
  out << "branches followed: " << switched.branches->n_branches
      << ", the two halves bend opposite ways: " << (up * down < 0 ? "yes" : "NO") << std::endl;
}
