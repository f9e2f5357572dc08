// SPDX-License-Identifier: LGPL-2.1-or-later
// The quarter and the half disc are the same physical problem: the half
// disc's energy must be twice the quarter's and the central deflections
// equal (the half-disc mesh is the quarter mesh and its mirror image).
#include "test_tools.h"

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const auto                               q = buckle_test::run(buckle_test::small_disc());
  const auto                               h =
    buckle_test::run(buckle_test::small_disc("subsection Disc\n  set Domain = half\nend\n"));
  std::ostream &out = buckle_test::output();
  out << "quarter: Pi = " << buckle_test::round(q.solution.energy.total(), 6)
      << ", central deflection = " << buckle_test::round(q.solution.central_deflection, 6)
      << std::endl;
  out << "half:    Pi = " << buckle_test::round(h.solution.energy.total(), 6)
      << ", central deflection = " << buckle_test::round(h.solution.central_deflection, 6)
      << std::endl;
  out << "energy ratio half/quarter = "
      << buckle_test::round(h.solution.energy.total() / q.solution.energy.total(), 6) << " (DoFs "
      << q.n_dofs << " and " << h.n_dofs << ")" << std::endl;
}
