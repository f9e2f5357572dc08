// SPDX-License-Identifier: LGPL-2.1-or-later
// `buckle --print-parameters` lists every entry with its documentation and
// default; here only the structure (subsections and entry names) is compared.
#include "test_tools.h"

#include <cstdlib>
#include <fstream>

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const std::string command = std::string(BUCKLE_EXECUTABLE) + " --print-parameters > all.prm";
  const int         status  = std::system(command.c_str());
  std::ostream     &out     = buckle_test::output();
  out << "status " << status << std::endl;
  std::ifstream in("all.prm");
  unsigned int  documented = 0, entries = 0;
  bool          comment_before = false;
  for (std::string line; std::getline(in, line);)
    {
      const auto first = line.find_first_not_of(' ');
      if (first == std::string::npos)
        continue;
      const std::string l = line.substr(first);
      if (l.rfind("subsection", 0) == 0 || l == "end")
        out << line << std::endl;
      else if (l.rfind("set ", 0) == 0)
        {
          ++entries;
          documented += comment_before;
          out << line.substr(0, line.find('=')) << std::endl;
        }
      comment_before = (l[0] == '#');
    }
  out << entries << " entries, " << documented << " with documentation" << std::endl;
}
