// SPDX-License-Identifier: LGPL-2.1-or-later
// Bad-input fuzzing: parameter files generated from small valid disc,
// annulus, strip and box files, each broken by one mutation (a wrong type, a
// negative or zero size, NaN or inf, a mesh too large for memory, entries that
// contradict each other, a box expression that does not parse, an unknown
// entry or subsection, broken structure), plus an empty file, a folder in
// place of the file and an output directory that is a file. The executable
// must answer every one within 10 s with exit status 2, one line on stderr
// that names the entry or subsection at fault, and nothing written. The bases
// themselves are checked to be valid input, so each failure is the mutation's.
// Messages are printed up to the part that depends on the machine's memory.
// Cases run four at a time, each in its own folder, under a 30 s timeout.
#include "test_tools.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <set>
#include <thread>
#include <vector>

extern char **environ;

namespace
{
  namespace fs = std::filesystem;

  const std::string annulus_base = R"(
set Scene = annulus
set Output directory = out
subsection Loads
  set Gravity           = 0.01
  set Normal traction   = 0.1
  set Fringing strength = 0.6
  set Fringe width      = 3
end
subsection Annulus
  set Diameter                      = 80
  set Electrode outer radius        = 25
  set Electrode width               = 10
  set Element size in active region = 4
  set Element size inside           = 6
  set Element size at clamp         = 8
end
subsection Discretisation
  set Global refinements = 0
end
subsection Output
  set Write VTU = false
end
)";

  const std::string strip_base = R"(
set Scene = strip
set Output directory = out
subsection Loads
  set Gravity           = 0.01
  set Normal traction   = 0.1
  set Fringing strength = 0.6
  set Fringe width      = 3
end
subsection Strip
  set Half width                        = 30
  set Height                            = 40
  set Electrode half width              = 15
  set Element size along electrode      = 5
  set Element size across active region = 4
  set Element size at clamp             = 8
  set Elements across fringe band       = 2
end
subsection Discretisation
  set Global refinements = 0
end
subsection Output
  set Write VTU = false
end
)";

  const std::string box_base = R"(
set Scene = box
set Output directory = out
subsection Box
  set Size         = 1, 1, 1
  set Subdivisions = 2, 2, 2
  set Face zmin    = clamped
  subsection Body force
    set Function expression = 0; 0; -0.1
  end
end
subsection Discretisation
  set Global refinements = 0
end
subsection Load stepping
  set First load = 1
end
subsection Output
  set Write VTU = false
end
)";

  using Entries = std::vector<std::pair<std::string, std::string>>;

  struct Case
  {
    std::string              kind;        // the class of bad input
    std::string              description; // what was done to the base
    std::string              text;        // the parameter file
    std::string              argument;    // what the program is given
    std::vector<std::string> names;       // the message must contain each
    std::string              prepare;     // "folder" or "file": made before the run
  };

  // "A/B/C = v" as nested subsections with one set, appended to the base:
  // a later set overrides the base's.
  std::string
  override_block(const std::string &path, const std::string &value)
  {
    std::vector<std::string> parts;
    for (std::size_t from = 0;;)
      {
        const std::size_t slash = path.find('/', from);
        parts.push_back(path.substr(from, slash - from));
        if (slash == std::string::npos)
          break;
        from = slash + 1;
      }
    std::string text;
    for (std::size_t i = 0; i + 1 < parts.size(); ++i)
      text += std::string(2 * i, ' ') + "subsection " + parts[i] + "\n";
    text += std::string(2 * (parts.size() - 1), ' ') + "set " + parts.back() + " = " + value + "\n";
    for (std::size_t i = parts.size() - 1; i-- > 0;)
      text += std::string(2 * i, ' ') + "end\n";
    return text;
  }

  // The base with @p entries set; by default the message must name the
  // first entry and its top-level subsection.
  Case
  mutate(const std::string              &kind,
         const std::string              &base_name,
         const std::string              &base,
         const Entries                  &entries,
         const std::vector<std::string> &names = {})
  {
    Case c{kind, base_name + ":", base, "case.prm", names, ""};
    for (const auto &[path, value] : entries)
      {
        c.description += (c.text == base ? " " : "; ") + path + " = " + value;
        c.text += override_block(path, value);
      }
    if (c.names.empty())
      {
        const std::string &first = entries.front().first;
        c.names.push_back(first.substr(first.rfind('/') + 1));
        if (first.find('/') != std::string::npos)
          c.names.push_back(first.substr(0, first.find('/')));
      }
    return c;
  }

  // @p c with @p what ("folder" or "file") made before the run.
  Case
  prepared(Case c, const std::string &what)
  {
    c.prepare = what;
    if (what == "folder")
      c.argument = "folder.prm";
    return c;
  }

  Case
  raw(const std::string              &kind,
      const std::string              &description,
      const std::string              &text,
      const std::vector<std::string> &names)
  {
    return {kind, description, text, "case.prm", names, ""};
  }

  struct Outcome
  {
    int         status = -1;
    bool        fast   = false;
    std::string written; // new entries in the case folder, if any
    std::string first_line;
  };

  // The names in @p folder other than the program's log files.
  std::set<std::string>
  listing(const fs::path &folder)
  {
    std::set<std::string> names;
    for (const auto &e : fs::directory_iterator(folder))
      if (e.path().filename() != "log.txt" && e.path().filename() != "err.txt")
        names.insert(e.path().filename().string());
    return names;
  }

  pid_t
  spawn(const std::string &folder, const std::string &argument)
  {
    const std::string command = "cd " + folder + " && exec timeout -k 5 30 " +
                                std::string(BUCKLE_EXECUTABLE) + " " + argument +
                                " > log.txt 2> err.txt";
    const char *argv[] = {"sh", "-c", command.c_str(), nullptr};
    pid_t       pid    = -1;
    AssertThrow(
      posix_spawn(&pid, "/bin/sh", nullptr, nullptr, const_cast<char **>(argv), environ) == 0,
      dealii::ExcMessage("cannot start " + command));
    return pid;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ostream                            &out = buckle_test::output();

  const std::string                                      disc_base = buckle_test::small_disc();
  const std::vector<std::pair<std::string, std::string>> bases     = {{"disc", disc_base},
                                                                      {"annulus", annulus_base},
                                                                      {"strip", strip_base},
                                                                      {"box", box_base}};

  // Each base is valid input: reading it, planning the mesh and checking its
  // size raises nothing.
  for (const auto &[name, text] : bases)
    {
      try
        {
          const buckle_test::Input input(text);
          out << "base " << name << ": valid" << std::endl;
        }
      catch (const std::exception &e)
        {
          out << "base " << name << ": INVALID: " << e.what() << std::endl;
        }
    }

  // Each case: its class, the base, the entries set and, where the message
  // names another entry than the first one set, what it must contain.
  const std::string &D = disc_base, &A = annulus_base, &S = strip_base, &B = box_base;

  std::vector<Case> cases = {
    mutate("wrong type", "disc", D, {{"Disc/Diameter", "sixty"}}),
    mutate("wrong type", "disc", D, {{"Output/Write VTU", "2"}}),
    mutate("wrong type", "annulus", A, {{"Annulus/Domain", "eighth"}}),
    mutate("wrong type", "disc", D, {{"Loads/Fringing strength", "0.6x"}}),
    // Negative and zero sizes.
    mutate("negative or zero", "disc", D, {{"Disc/Diameter", "-60"}}),
    mutate("negative or zero", "disc", D, {{"Disc/Element size in active region", "0"}}),
    mutate("negative or zero", "disc", D, {{"Loads/Fringe width", "-4"}}),
    mutate("negative or zero", "disc", D, {{"Disc/Layers through thickness", "0"}}),
    mutate("negative or zero", "annulus", A, {{"Annulus/Electrode width", "0"}}),
    mutate("negative or zero", "annulus", A, {{"Annulus/Element size inside", "0"}}),
    mutate("negative or zero", "annulus", A, {{"Annulus/Diameter", "0"}}),
    mutate("negative or zero", "strip", S, {{"Strip/Height", "0"}}),
    // NaN and inf.
    mutate("NaN or inf", "disc", D, {{"Loads/Gravity", "nan"}}),
    mutate("NaN or inf", "disc", D, {{"Loads/Normal traction", "inf"}}),
    mutate("NaN or inf", "annulus", A, {{"Annulus/Electrode outer radius", "-inf"}}),
    mutate("NaN or inf", "disc", D, {{"Loads/Fringe width", "nan"}}),
    mutate("NaN or inf", "strip", S, {{"Loads/Tangential traction", "inf"}}),
    mutate("NaN or inf", "strip", S, {{"Loads/Fringing strength", "1e999"}}),
    mutate("NaN or inf", "box", B, {{"Box/Body force/Function expression", "sqrt(-1); 0; 0"}}),
    // Meshes that would not fit: refinement levels, element sizes far below
    // the geometry.
    mutate("too large", "disc", D, {{"Discretisation/Global refinements", "12"}}),
    mutate("too large",
           "disc",
           D,
           {{"Discretisation/Global refinements", "6"}, {"Discretisation/Polynomial degree", "3"}}),
    mutate("too large",
           "strip",
           S,
           {{"Discretisation/Global refinements", "6"}, {"Strip/Layers through thickness", "16"}}),
    mutate("too large", "disc", D, {{"Disc/Element size in active region", "0.001"}}, {"Disc:"}),
    mutate("too large", "disc", D, {{"Disc/Elements across fringe band", "2000000000"}}),
    mutate(
      "too large", "disc", D, {{"Disc/Radial growth ratio", "1"}, {"Loads/Fringe width", "1e-7"}}),
    mutate("too large", "strip", S, {{"Strip/Element size along electrode", "1e-9"}}),
    mutate("too large", "box", B, {{"Box/Subdivisions", "1024, 1024, 1024"}}, {"Box:"}),
    // Entries that contradict each other.
    mutate("contradictory", "disc", D, {{"Disc/Electrode diameter", "60"}}),
    mutate("contradictory", "annulus", A, {{"Annulus/Electrode width", "25"}}),
    mutate("contradictory", "annulus", A, {{"Loads/Fringe width", "12"}}),
    mutate("contradictory", "strip", S, {{"Strip/Electrode half width", "35"}}),
    mutate("contradictory",
           "disc",
           D,
           {{"Loads/Tangential traction", "0.02"}},
           {"Loads/Fringing strength"}),
    mutate("contradictory",
           "disc",
           D,
           {{"Loads/Tangential traction", "0.01"}, {"Loads/Normal traction", "0"}}),
    mutate("contradictory", "disc", D, {{"Deflation/Shift ratio", "1"}}),
    mutate("contradictory", "disc", D, {{"Deflation/Minimum shift", "2"}}),
    mutate("contradictory",
           "disc",
           D,
           {{"Deflation/Minimum shift", "0"}, {"Deflation/Enabled", "true"}}),
    mutate("contradictory",
           "disc",
           D,
           {{"Deflation/Minimum step length", "0"}, {"Deflation/Enabled", "true"}}),
    mutate("contradictory", "disc", D, {{"Newton/Minimum step length", "0"}}),
    mutate("contradictory", "disc", D, {{"Continuation/Minimum", "1.5"}}),
    mutate("contradictory",
           "disc",
           D,
           {{"Continuation/Minimum", "1"}, {"Continuation/Enabled", "true"}}),
    mutate("contradictory",
           "disc",
           D,
           {{"Continuation/Enabled", "true"},
            {"Loads/Normal traction", "0"},
            {"Loads/Tangential traction", "0"},
            {"Loads/Fringe width", ""}},
           {"Continuation/Parameter"}),
    mutate("contradictory", "disc", D, {{"Load stepping/Maximum growth factor", "2"}}),
    mutate("bad expression",
           "box",
           B,
           {{"Box/Body force/Function expression", "foo; 0; 0"}},
           {"Box/Body force"}),
    // Structure.
    raw("structure",
        "disc: unknown entry Disc/Diametre",
        D + "subsection Disc\n  set Diametre = 60\nend\n",
        {"Diametre", "Disc"}),
    raw("structure",
        "disc: unknown subsection Disk",
        D + "subsection Disk\n  set Diameter = 60\nend\n",
        {"Disk"}),
    raw("structure",
        "disc: subsection Newton without end",
        D + "subsection Newton\n  set Maximum iterations = 10\n",
        {"'Newton'"}),
    raw("structure",
        "disc: a line without set",
        D + "subsection Disc\n  Diameter = 60\nend\n",
        {"Diameter = 60", "Disc"}),
    // Files and folders.
    prepared(mutate("files", "disc", D, {{"Output directory", "a_file"}}), "file"),
    raw("files", "disc: include of a missing file", D + "include nothere.prm\n", {"nothere.prm"}),
    raw("files", "empty file", "", {"case.prm", "sets no entry"}),
    prepared(raw("files", "a folder instead of a file", "", {"folder.prm"}), "folder"),
  };

  // Run the cases four at a time, each in its own folder.
  std::vector<Outcome>               outcomes(cases.size());
  std::vector<std::set<std::string>> before(cases.size());
  struct Running
  {
    std::size_t                           index;
    pid_t                                 pid;
    std::chrono::steady_clock::time_point start;
  };
  std::vector<Running> running;
  std::size_t          next = 0;
  while (next < cases.size() || !running.empty())
    {
      while (running.size() < 4 && next < cases.size())
        {
          const Case    &c      = cases[next];
          const fs::path folder = "case" + std::to_string(next);
          fs::remove_all(folder);
          fs::create_directories(folder);
          if (c.argument == "case.prm")
            std::ofstream(folder / "case.prm") << c.text;
          if (c.prepare == "folder")
            fs::create_directories(folder / c.argument);
          if (c.prepare == "file")
            std::ofstream(folder / "a_file");
          before[next] = listing(folder);
          running.push_back(
            {next, spawn(folder.string(), c.argument), std::chrono::steady_clock::now()});
          ++next;
        }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
      for (auto r = running.begin(); r != running.end();)
        {
          int raw_status = 0;
          if (waitpid(r->pid, &raw_status, WNOHANG) != r->pid)
            {
              ++r;
              continue;
            }
          const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - r->start).count();
          Outcome       &o      = outcomes[r->index];
          const fs::path folder = "case" + std::to_string(r->index);
          o.status              = WIFEXITED(raw_status) ? WEXITSTATUS(raw_status) : -1;
          o.fast                = seconds < 10;
          for (const auto &name : listing(folder))
            if (before[r->index].count(name) == 0)
              o.written += (o.written.empty() ? "" : " ") + name;
          std::ifstream err(folder / "err.txt");
          std::getline(err, o.first_line);
          r = running.erase(r);
        }
    }

  unsigned int good = 0;
  for (std::size_t i = 0; i < cases.size(); ++i)
    {
      const Case    &c     = cases[i];
      const Outcome &o     = outcomes[i];
      bool           named = !o.first_line.empty();
      for (const auto &name : c.names)
        named = named && o.first_line.find(name) != std::string::npos;
      // The available memory differs between machines: stop before it.
      std::string message = o.first_line;
      if (const auto cut = message.find("; the job has"); cut != std::string::npos)
        message = message.substr(0, cut) + "; ...";
      good += (o.status == 2 && o.written.empty() && o.fast && named);
      out << i + 1 << ". " << c.kind << ": " << c.description << "\n   status " << o.status << ", "
          << (o.written.empty() ? "nothing written" : "WROTE " + o.written)
          << ", under 10 s: " << (o.fast ? "yes" : "no")
          << ", names the entry: " << (named ? "yes" : "no") << "\n   " << message << std::endl;
    }
  out << good << " of " << cases.size() << " cases rejected as they should be" << std::endl;
}
