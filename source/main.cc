// SPDX-License-Identifier: LGPL-2.1-or-later
#include <buckle/app/driver.h>
#include <buckle/core/parameter_file.h>

#include <deal.II/base/mpi.h>

#include <iostream>

namespace
{
  void
  usage()
  {
    std::cout
      << "usage: buckle [FILE.prm]        run (default prm/disc.prm)\n"
         "       buckle --resume FILE.prm   continue a stopped deflation sweep (Deflation/Resume)\n"
         "       buckle --print-parameters  every entry with documentation and default\n"
         "       buckle --print-parameters markdown   the same as Markdown (doc/parameters.md)\n"
         "       mpirun -np N buckle FILE.prm\n";
  }
} // namespace

int
main(int argc, char **argv)
{
  using namespace buckle;
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                           comm = MPI_COMM_WORLD;
  const bool root = dealii::Utilities::MPI::this_mpi_process(comm) == 0;

  std::string file  = "prm/disc.prm";
  bool        print = false, markdown = false, resume = false;
  for (int i = 1; i < argc; ++i)
    {
      const std::string a = argv[i];
      if (a == "--print-parameters")
        {
          print = true;
          if (i + 1 < argc && std::string(argv[i + 1]) == "markdown")
            {
              markdown = true;
              ++i;
            }
        }
      else if (a == "--resume")
        resume = true;
      else if (a == "-h" || a == "--help")
        {
          if (root)
            usage();
          return 0;
        }
      else if (!a.empty() && a[0] == '-')
        {
          if (root)
            std::cerr << "buckle: error: unknown option '" << a << "'" << std::endl;
          return 2;
        }
      else
        file = a;
    }

  dealii::ParameterHandler prm;
  Driver                   driver(comm, prm, std::cout);
  if (print)
    {
      if (root && markdown)
        ParameterTools::print_markdown(prm, std::cout);
      else if (root)
        prm.print_parameters(std::cout, dealii::ParameterHandler::PRM);
      return 0;
    }

  try
    {
      ParameterTools::parse_input_file(prm, file);
      if (resume)
        {
          prm.enter_subsection("Deflation");
          prm.set("Resume", true);
          prm.leave_subsection();
        }
      driver.run();
    }
  catch (const InputError &e)
    {
      if (root)
        std::cerr << "buckle: error: " << e.what() << std::endl;
      return 2;
    }
  catch (const ConvergenceFailure &e)
    {
      if (root)
        std::cerr << "buckle: failed: " << e.what() << std::endl;
      return 1;
    }
  catch (const std::exception &e)
    {
      // Possibly thrown on some ranks only: stop them all rather than hang.
      std::cerr << "buckle: internal error: " << e.what() << std::endl;
      if (dealii::Utilities::MPI::n_mpi_processes(comm) > 1)
        MPI_Abort(comm, 3);
      return 3;
    }
  return 0;
}
