// SPDX-License-Identifier: LGPL-2.1-or-later
// A small disc on one and on two MPI ranks: the same energy, deflections and
// profile length (compared through identical .mpirun=1/.mpirun=2 outputs).
#include "test_tools.h"

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const auto                               s = buckle_test::run(
    buckle_test::small_disc("subsection Output\n  set Write VTU = true\nend\n"
                                                          "subsection Discretisation\n  set Global refinements = 1\nend\n"));
  std::ostream &out = buckle_test::output();
  out << "DoFs " << s.n_dofs << ", cells " << s.n_cells << std::endl;
  out << "Pi = " << buckle_test::round(s.solution.energy.total(), 7) << " (strain "
      << buckle_test::round(s.solution.energy.strain, 7) << ", gravity "
      << buckle_test::round(s.solution.energy.gravity, 7) << ", traction "
      << buckle_test::round(s.solution.energy.traction, 7) << ")" << std::endl;
  out << "central deflection " << buckle_test::round(s.solution.central_deflection, 7)
      << ", max deflection " << buckle_test::round(s.solution.max_deflection, 7) << std::endl;
  std::ifstream profile("out/profile-0000.csv");
  unsigned int  lines = 0;
  for (std::string line; std::getline(profile, line);)
    ++lines;
  out << "profile rows " << lines - 1 << std::endl;
}
