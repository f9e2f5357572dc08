// SPDX-License-Identifier: LGPL-2.1-or-later
#include <buckle/app/driver.h>
#include <buckle/app/sub_run.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/utilities.h>

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace buckle
{
  using namespace dealii;

  namespace
  {
    /** Set "Sub/section/Entry" of @p prm to @p value. */
    void
    set_entry(ParameterHandler &prm, const std::string &path, const std::string &value)
    {
      const std::vector<std::string> parts = Utilities::split_string_list(path, '/');
      for (unsigned int i = 0; i + 1 < parts.size(); ++i)
        prm.enter_subsection(parts[i]);
      prm.set(parts.back(), value);
      for (unsigned int i = 0; i + 1 < parts.size(); ++i)
        prm.leave_subsection();
    }
  } // namespace

  std::string
  parameter_text(const Configuration &config)
  {
    std::ostringstream text;
    config.prm.print_parameters(text, ParameterHandler::ShortPRM);
    return text.str();
  }

  RunSummary
  sub_run(const Configuration        &config,
          const std::string          &parameters,
          const std::string          &folder,
          const std::vector<Setting> &settings)
  {
    const MPI_Comm     comm = config.comm;
    const bool         root = Utilities::MPI::this_mpi_process(comm) == 0;
    const std::string  dir  = config.run.output_directory + "/" + folder;
    std::ofstream      file;
    std::ostringstream elsewhere; // the other ranks' log stays empty
    if (root)
      {
        std::filesystem::create_directories(dir);
        file.open(dir + "/log.txt");
      }
    ParameterHandler prm;
    Driver           driver(comm, prm, root ? static_cast<std::ostream &>(file) : elsewhere);
    prm.parse_input_from_string(parameters);
    set_entry(prm, "Output directory", dir);
    for (const auto &[path, value] : settings)
      set_entry(prm, path, value);
    return driver.run();
  }

  std::string
  entry_value(const double x)
  {
    std::ostringstream s;
    s << std::setprecision(10) << x;
    return s.str();
  }
} // namespace buckle
