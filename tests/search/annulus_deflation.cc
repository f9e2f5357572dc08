// SPDX-License-Identifier: LGPL-2.1-or-later
// Deflation on a small annulus without gravity: the load path ends on the
// flat state, which the in-plane compression of the active region makes
// unstable (negative Rayleigh quotients at the restart); the sweep at
// alpha = 1 finds a bulged shape of lower energy. Its mid-plane image (the
// same shape bulging the other way, equal energy) is deflated with it and
// never reported as new: no two solutions of the table share an energy. The
// table, sorted by energy, marks the bulged shape as the minimum.
#include "test_tools.h"

#include <algorithm>
#include <cmath>

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ostream                            &out = buckle_test::output();
  // A restart perturbation of 1 (default 0.1): from 0.1 the deflated solve
  // reaches the bulged shape only after some 37 chaotic iterations of 40,
  // and whether it does depends on the last bits of the factorisation (LU or
  // LDL^T); from 1 it converges in 18 with either.
  const auto run = buckle_test::run(buckle_test::buckling_annulus(R"(
subsection Deflation
  set Perturbation = 1
end
)"));

  auto ranked = run.solutions;
  std::sort(ranked.begin(), ranked.end(), [](const auto &a, const auto &b) {
    return a.energy.total() < b.energy.total();
  });
  out << run.solutions.size() << " distinct solutions (" << run.n_dofs
      << " DoFs), by energy:" << std::endl;
  for (const auto &r : ranked)
    out << "  " << (r.minimum_energy ? '*' : ' ') << " id " << r.id << ": Pi "
        << buckle_test::round(r.energy.total(), 5) << ", central deflection "
        << buckle_test::round(r.central_deflection, 4) << ", ripples " << r.ripples << ", found by "
        << r.found_by << std::endl;

  bool shared = false;
  for (unsigned int i = 0; i < ranked.size(); ++i)
    for (unsigned int j = i + 1; j < ranked.size(); ++j)
      shared = shared || std::abs(ranked[i].energy.total() - ranked[j].energy.total()) <
                           1e-6 * std::abs(ranked[i].energy.total());
  out << "two solutions with the same energy (an image reported as new): "
      << (shared ? "yes" : "no") << std::endl;
  out << "first solution flat (mid-surface at the centre): "
      << (std::abs(run.solutions.front().central_deflection) < 1e-8 ? "yes" : "no") << std::endl;
  out << "minimum-energy solution is not the first: "
      << (!run.solutions.front().minimum_energy ? "yes" : "no") << std::endl;
}
