// SPDX-License-Identifier: LGPL-2.1-or-later
// Branch switching onto a rippled branch: the flat small annulus without
// gravity (three unstable directions at tau_n = 0.03) followed up in tau_n
// to its next bifurcation, where a mode with full-circle wavenumber 4 (one
// ripple on the quarter disc's ripple path) turns unstable; the state the
// switch lands on must ripple with the critical mode's wavenumber, with an
// amplitude far above the flat branch's round-off. Then 'Start from
// branches' from tau_n = 0.036, above that bifurcation: the branch followed
// down meets it, the switched branch passes 0.036 again, and its state there
// must become a new solution, found by branch switching, with the same
// wavenumber.
#include "test_tools.h"

namespace
{
  /**
   * The small flat annulus at tau_n @p tau_n (Deflation entries @p deflation),
   * its branches followed @p direction within [@p low, 0.04].
   */
  std::string
  branches_from(const std::string &tau_n,
                const std::string &direction,
                const std::string &low,
                const std::string &deflation)
  {
    return buckle_test::buckling_annulus("subsection Loads\n  set Normal traction = " + tau_n +
                                         "\nend\nsubsection Deflation\n" + deflation + "end\n" + R"(
subsection Stability
  set Eigenvalues = 1
end
subsection Branches
  set Enabled          = true
  set Parameter        = tau_n
  set Direction        = )" + direction + R"(
  set Minimum          = )" + low + R"(
  set Maximum          = 0.04
  set Step             = 0.2
  set Maximum step     = 0.5
  set Maximum branches = 2
  set Maximum points   = 4
  set Switch amplitude = 0.2
end
)");
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ostream                            &out = buckle_test::output();
  const auto run = buckle_test::run(branches_from("0.03", "up", "0", "  set Enabled = false\n"));
  out << "start: index " << run.solution.index << std::endl;
  double wavenumber = 0;
  for (const auto &p : run.branches->special_points)
    if (p.type == "bifurcation" && p.wavenumber > 0 && wavenumber == 0)
      {
        wavenumber = p.wavenumber;
        out << "bifurcation at tau_n " << buckle_test::round(p.parameter, 3) << " (index "
            << p.index_before << " -> " << p.index_after << "), critical wavenumber "
            << p.wavenumber << std::endl;
      }
  // The quarter disc's ripple path spans a quarter of the circle.
  bool   switched  = false;
  double amplitude = 0;
  for (const auto &p : run.branches->points)
    if (p.branch == 1 && p.number > 0)
      {
        switched  = true;
        amplitude = p.measures.ripple_amplitude;
        out << "switched branch point " << p.number << ": " << 4 * p.measures.ripples
            << " ripples on the full circle, the critical wavenumber: "
            << (wavenumber > 0 && std::abs(4 * p.measures.ripples - wavenumber) < 0.5 ? "yes" :
                                                                                        "NO")
            << std::endl;
      }
  out << "switched onto a new branch: " << (switched ? "yes" : "NO")
      << "; its last point's ripple amplitude above 0.1: " << (amplitude > 0.1 ? "yes" : "NO")
      << std::endl;

  const auto   seeded        = buckle_test::run(branches_from(
    "0.036", "down", "0.031", "  set Enabled = false\n  set Start from branches = true\n"));
  unsigned int from_branches = 0;
  for (const auto &r : seeded.solutions)
    if (r.found_by.rfind("branch switching", 0) == 0)
      {
        ++from_branches;
        out << "solution " << r.id << " (" << r.found_by << "): " << 4 * r.ripples
            << " ripples on the full circle, the critical wavenumber: "
            << (std::abs(4 * r.ripples - wavenumber) < 0.5 ? "yes" : "NO") << std::endl;
      }
  out << "solutions from the branches: at least one: " << (from_branches > 0 ? "yes" : "NO")
      << std::endl;
}
