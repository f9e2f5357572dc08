// SPDX-License-Identifier: LGPL-2.1-or-later
// Every parameter file shipped in prm/ parses against the program's
// declarations (entry names, types and ranges), so that a renamed or removed
// entry cannot leave a broken example behind.
#include "test_tools.h"

#include <algorithm>
#include <filesystem>
#include <vector>

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  namespace fs = std::filesystem;
  std::vector<fs::path> files;
  for (const auto &entry : fs::recursive_directory_iterator(fs::path(BUCKLE_SOURCE_DIR) / "prm"))
    if (entry.path().extension() == ".prm")
      files.push_back(fs::relative(entry.path(), BUCKLE_SOURCE_DIR));
  std::sort(files.begin(), files.end());

  unsigned int failed = 0;
  for (const auto &file : files)
    {
      dealii::ParameterHandler prm;
      buckle::Configuration    config(prm);
      std::string              verdict = "ok";
      try
        {
          prm.parse_input((fs::path(BUCKLE_SOURCE_DIR) / file).string());
        }
      catch (const std::exception &e)
        {
          verdict = "FAILED";
          ++failed;
          std::cerr << file.string() << ": " << e.what() << std::endl;
        }
      buckle_test::output() << file.string() << ": " << verdict << std::endl;
    }
  buckle_test::output() << files.size() << " files, " << failed << " failed" << std::endl;
}
