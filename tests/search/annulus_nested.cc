// SPDX-License-Identifier: LGPL-2.1-or-later
// The nested search: with one global refinement the deflation sweep runs on
// the coarse mesh of the load path, and each new solution found there is
// refined and solved on the final mesh before it is compared and recorded.
// The small annulus without gravity: the flat first solution and the bulged
// one found by deflation, both on the final mesh (its DoFs reported), with
// "nested iteration" in how they were found, the bulged one the minimum; the
// energies agree with the coarse-mesh run (annulus_deflation) to the
// discretisation error (a few 1e-4 relative).
#include "test_tools.h"

#include <algorithm>
#include <cmath>

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ostream                            &out = buckle_test::output();
  const auto run = buckle_test::run(buckle_test::buckling_annulus(R"(
subsection Annulus
  set Element size in active region = 6
  set Element size inside           = 12
  set Element size at clamp         = 15
end
subsection Discretisation
  set Global refinements = 1
end
subsection Deflation
  set Search on coarse mesh = true
end
)"));

  auto ranked = run.solutions;
  std::sort(ranked.begin(), ranked.end(), [](const auto &a, const auto &b) {
    return a.energy.total() < b.energy.total();
  });
  out << run.solutions.size() << " distinct solutions on the final mesh (" << run.n_dofs
      << " DoFs), by energy:" << std::endl;
  for (const auto &r : ranked)
    out << "  " << (r.minimum_energy ? '*' : ' ') << " id " << r.id << ": Pi "
        << buckle_test::round(r.energy.total(), 5) << ", |central deflection| "
        << buckle_test::round(std::abs(r.central_deflection), 3) << ", found by " << r.found_by
        << std::endl;
}
