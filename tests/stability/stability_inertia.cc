// SPDX-License-Identifier: LGPL-2.1-or-later
// The index of a solution from the inertia of the LDL^T factorisation
// (negative pivots minus pressure unknowns) against the eigenvalues SLEPc
// computes on the incompressible space: the flat state of a small annulus
// without gravity under a normal traction beyond its buckling load is
// unstable, the buckled small disc under gravity is stable. The count of
// negative computed eigenvalues must equal the index, with small residuals.
#include "test_tools.h"

namespace
{
  void
  report(const std::string &name, const buckle::SolutionRecord &r)
  {
    std::ostream &out      = buckle_test::output();
    unsigned int  negative = 0;
    double        worst    = 0;
    for (unsigned int k = 0; k < r.eigenvalues.size(); ++k)
      {
        negative += r.eigenvalues[k] < 0;
        worst = std::max(worst, r.eigenvalue_residuals[k]);
      }
    out << name << ": index " << r.index << ", " << r.eigenvalues.size()
        << " eigenvalues computed, " << negative
        << " negative; index = negative count: " << (int(negative) == r.index ? "yes" : "NO")
        << "; residuals below 1e-6: " << (worst < 1e-6 ? "yes" : "NO") << std::endl;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  // All unstable pairs computed (the default caps them at 16).
  const std::string stability =
    "subsection Stability\n  set Eigenvalues = 3\n  set Unstable eigenpairs = 64\nend\n";
  // The flat first solution of the small annulus (no gravity, so the load
  // path stays flat), without the sweep.
  const auto annulus = buckle_test::run(buckle_test::buckling_annulus(
    "subsection Deflation\n  set Enabled = false\nend\n" + stability));
  report("flat annulus under tau_n 0.4", annulus.solution);
  buckle_test::output() << "  unstable: " << (annulus.solution.index > 0 ? "yes" : "NO")
                        << std::endl;
  const auto disc = buckle_test::run(buckle_test::small_disc(stability));
  report("sagging small disc", disc.solution);
  buckle_test::output() << "  stable, smallest eigenvalue > 0: "
                        << (disc.solution.index == 0 && disc.solution.eigenvalues.front() > 0 ?
                              "yes" :
                              "NO")
                        << std::endl;
}
