// SPDX-License-Identifier: LGPL-2.1-or-later
// Every class of bad input gets one clear line on stderr naming the entry,
// exit status 2, and no output directory. A load too large for Newton exits
// with status 1 and keeps the parameters and the load path it finished.
#include "test_tools.h"

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace
{
  struct Outcome
  {
    int         status;
    std::string first_line;
  };

  Outcome
  run_program(const std::string &arguments)
  {
    const std::string command =
      std::string(BUCKLE_EXECUTABLE) + " " + arguments + " > log.txt 2> err.txt";
    const int     raw = std::system(command.c_str());
    std::ifstream err("err.txt");
    std::string   line;
    std::getline(err, line);
    return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, line};
  }

  void
  write(const std::string &name, const std::string &text)
  {
    std::ofstream(name) << text;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ostream                            &out = buckle_test::output();

  const std::string base = buckle_test::small_disc();
  // Measured profiles for the fit: one good, and one bad in each way.
  write("good.csv", "position,deflection\n0,1\n10,0.5\n20,0.1\n");
  write("garbled.csv", "# a comment\nposition,deflection\n0,1\n10,0.5 0.4\n");
  write("infinite.csv", "0,1\n\n10,inf\n");
  write("one_row.csv", "position,deflection\n0,1\n");
  const auto fit = [&](const std::string &gravity, const std::string &reference) {
    return base + "subsection Fit\n set Gravity profile = " + gravity +
           "\n set Reference profile = " + reference + "\nend\n";
  };
  const std::vector<std::pair<std::string, std::string>> cases = {
    {"unknown entry", base + "set Colour = blue\n"},
    {"unknown entry in a subsection", base + "subsection Disc\n set Radius = 3\nend\n"},
    {"wrong type", base + "subsection Material\n set c1 = soft\nend\n"},
    {"value out of range", base + "subsection Material\n set c1 = -1\nend\n"},
    {"not a number", base + "subsection Loads\n set Fringe width = wide\nend\n"},
    {"unknown scene", base + "set Scene = triangle\n"},
    {"electrode larger than disc", base + "subsection Disc\n set Electrode diameter = 70\nend\n"},
    {"fringe band wider than electrode", base + "subsection Loads\n set Fringe width = 30\nend\n"},
    {"fringe band under two elements",
     base + "subsection Disc\n set Elements across fringe band = 1\nend\n"
            "subsection Loads\n set Fringe placement = inside\nend\n"},
    {"inconsistent kappa", base + "subsection Loads\n set Tangential traction = 0.5\nend\n"},
    {"tau_t without kappa or width",
     base + "subsection Loads\n set Fringing strength =\n set Fringe width =\n"
            " set Tangential traction = 0.01\nend\n"},
    {"voltages not increasing", base + "subsection Voltage\n set Voltages = 0, 2, 1\nend\n"},
    {"voltage not a number", base + "subsection Voltage\n set Voltages = 1, 2kV\nend\n"},
    {"voltage series without a traction",
     base + "subsection Loads\n set Normal traction = 0\n set Tangential traction = 0\n"
            " set Fringe width =\nend\nsubsection Voltage\n set Voltages = 1, 2\nend\n"},
    {"profile row that does not parse", fit("garbled.csv", "good.csv")},
    {"profile value not finite", fit("good.csv", "infinite.csv")},
    {"profile with fewer points than values fitted", fit("good.csv", "one_row.csv")},
    {"profile file missing", fit("absent.csv", "good.csv")},
    {"fit without a reference profile", fit("good.csv", "")},
    {"axisymmetric model of a strip", base + "set Scene = strip\nset Model = axisymmetric\n"},
    {"axisymmetric model with a deflation sweep",
     base + "set Model = axisymmetric\nsubsection Deflation\n set Enabled = true\nend\n"},
    {"pre-compressed sheet", base + "subsection Prestretch\n set Stretch = 0.9\nend\n"},
    {"one stretch below 1",
     base + "set Scene = strip\nsubsection Prestretch\n set Stretch y = 0.999\nend\n"},
    {"disc with two stretches", base + "subsection Prestretch\n set Stretch x = 1.2\nend\n"},
    {"prestretched voltage law without the unstretched D_ref",
     base + "subsection Prestretch\n set Stretch = 1.2\nend\n"
            "subsection Voltage\n set Voltages = 3, 4\nend\n"},
    {"fit of a prestretched sheet",
     fit("good.csv", "good.csv") + "subsection Prestretch\n set Stretch = 1.2\nend\n"},
    {"reference thickness above D0",
     base + "subsection Voltage\n set Voltages = 3\n set Reference thickness = 1.5\nend\n"},
  };

  unsigned int k = 0;
  for (const auto &[name, text] : cases)
    {
      const std::string file = "case" + std::to_string(k++) + ".prm";
      write(file, text);
      std::filesystem::remove_all("out");
      const Outcome o = run_program(file);
      out << name << ": status " << o.status << ", output folder "
          << (std::filesystem::exists("out") ? "WRITTEN" : "absent") << "\n  " << o.first_line
          << std::endl;
    }

  {
    const Outcome o = run_program("missing.prm");
    out << "missing file: status " << o.status << "\n  " << o.first_line << std::endl;
    std::filesystem::create_directories("a_folder.prm");
    const Outcome d = run_program("a_folder.prm");
    out << "unreadable file: status " << d.status << "\n  " << d.first_line << std::endl;
    const Outcome u = run_program("--bogus");
    out << "unknown option: status " << u.status << "\n  " << u.first_line << std::endl;
  }

  // The 0 kV case of the paper: tau_n = tau_t = 0 with kappa given is valid.
  write("zero_kv.prm",
        base + "subsection Loads\n set Normal traction = 0\n set Tangential traction = 0\n"
               " set Fringing strength = 0.6\n set Fringe width =\nend\n");
  std::filesystem::remove_all("out");
  const Outcome z = run_program("zero_kv.prm");
  out << "0 kV (tau_n = tau_t = 0, kappa 0.6): status " << z.status << ", table written "
      << std::filesystem::exists("out/solutions.csv") << std::endl;

  // A load far beyond what Newton can reach from the flat state.
  write("too_large.prm",
        base + "subsection Loads\n set Normal traction = 40\nend\n"
               "subsection Load stepping\n set Minimum growth factor = 1.5\nend\n");
  std::filesystem::remove_all("out");
  const Outcome f = run_program("too_large.prm");
  out << "load too large: status " << f.status << ", kept parameters "
      << std::filesystem::exists("out/parameters.prm") << ", kept load path "
      << std::filesystem::exists("out/load_path.csv") << "\n  "
      << f.first_line.substr(0, f.first_line.find(" at load factor")) << std::endl;
}
