// The block-preconditioned iterative solver (FGMRES, AMG with rigid-body and
// plate-bending modes, pressure mass Schur complement) on a small disc: the load path on
// the coarse mesh with the direct solver, then Newton at full load on the
// refined mesh with the iterative one. Prints the FGMRES iterations of each
// Newton step there, which must stay bounded, and the solution, which must
// agree with the direct solver's (disc_parallel). On two ranks the counts
// must stay those of one: ML aggregates nodes of three columns, which needs
// the ghost columns of the displacement block in whole nodes.
#include "test_tools.h"

#include <regex>

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ostringstream                       log;
  const auto                               s = buckle_test::run(
    buckle_test::small_disc("subsection Discretisation\n  set Global refinements = 1\nend\n"
                            "subsection Linear solver\n  set Type = iterative\nend\n"),
    MPI_COMM_WORLD,
    &log);
  std::ostream &out = buckle_test::output();
  out << "DoFs " << s.n_dofs << std::endl;

  // The Newton lines of the log after the refinement: "Newton  k ... linear its  n".
  // ML with coordinate aggregation needs 11-19 here, on one rank or two, in
  // either back end (GAMG: 33-136).
  const unsigned int bound = 40;
  unsigned int       worst = 0;
  bool               fine  = false;
  std::istringstream lines(log.str());
  const std::regex   newton(R"(^\s*Newton\s+(\d+)\s.*linear its\s+(\d+))");
  for (std::string line; std::getline(lines, line);)
    {
      fine = fine || line.find("Newton at full load on mesh level 1") != std::string::npos;
      std::smatch m;
      if (fine && std::regex_search(line, m, newton))
        {
          out << "Newton step " << m[1] << ": " << m[2] << " FGMRES iterations" << std::endl;
          worst = std::max(worst, static_cast<unsigned int>(std::stoi(m[2])));
        }
    }
  out << "at most " << bound << " iterations per step: " << (worst <= bound ? "yes" : "NO")
      << std::endl;
  out << "Pi = " << buckle_test::round(s.solution.energy.total(), 6)
      << ", central deflection " << buckle_test::round(s.solution.central_deflection, 6)
      << std::endl;
}
