// SPDX-License-Identifier: LGPL-2.1-or-later
// doc/parameters.md is generated from the program's declarations
// (`buckle --print-parameters markdown`, scripts/make-parameter-doc.sh):
// fails when an entry, default, pattern or documentation string changed and
// the file was not regenerated.
#include "test_tools.h"

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace
{
  std::string
  contents(const std::string &path)
  {
    std::ifstream     in(path);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const std::string                        command =
    std::string(BUCKLE_EXECUTABLE) + " --print-parameters markdown > generated.md";
  const int         status    = std::system(command.c_str());
  const std::string generated = contents("generated.md");
  const std::string committed = contents(std::string(BUCKLE_SOURCE_DIR) + "/doc/parameters.md");
  std::ostream     &out       = buckle_test::output();
  out << "status " << status << std::endl;
  out << "every subsection has a heading: "
      << (generated.find("## Linear solver") != std::string::npos &&
              generated.find("## Deflation") != std::string::npos ?
            "yes" :
            "NO")
      << std::endl;
  out << "doc/parameters.md is the generated file: "
      << (!generated.empty() && generated == committed ? "yes" :
                                                         "NO (run scripts/make-parameter-doc.sh)")
      << std::endl;
}
