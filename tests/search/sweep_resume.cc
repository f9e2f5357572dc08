// SPDX-License-Identifier: LGPL-2.1-or-later
// A deflation sweep stopped part way and resumed ends with the solutions of
// an uninterrupted run. The program (a small buckling annulus whose sweep
// finds one new solution and then fails twice) runs three times in the same
// output directory: stopped by SIGTERM once its journal holds a converged
// solve, resumed with --resume and stopped by SIGKILL once it has journaled
// a further solve, resumed again to the end. Its solution table and
// profiles must equal, byte for byte, those of a run never stopped.
#include "test_tools.h"

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

extern char **environ;

namespace
{
  namespace fs = std::filesystem;

  std::string
  read(const fs::path &file)
  {
    std::ifstream     in(file);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }

  /** Start the program in @p folder; its pid is the program's own. */
  pid_t
  start(const std::string &folder, const std::string &arguments)
  {
    const std::string command = "cd " + folder + " && exec " + std::string(BUCKLE_EXECUTABLE) +
                                " " + arguments + " >> log.txt 2>&1";
    const char *argv[] = {"sh", "-c", command.c_str(), nullptr};
    pid_t       pid    = -1;
    AssertThrow(
      posix_spawn(&pid, "/bin/sh", nullptr, nullptr, const_cast<char **>(argv), environ) == 0,
      dealii::ExcMessage("cannot start " + command));
    return pid;
  }

  /** Wait for @p pid; its exit status, or 128 + the signal that ended it. */
  int
  finish(const pid_t pid)
  {
    int status = 0;
    waitpid(pid, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }

  /** Converged and all solves in the journal of @p folder's sweep. */
  std::pair<unsigned int, unsigned int>
  journaled(const std::string &folder)
  {
    std::istringstream lines(read(fs::path(folder) / "out" / "checkpoint" / "journal.txt"));
    unsigned int       converged = 0, all = 0;
    for (std::string line; std::getline(lines, line);)
      if (line.rfind("solve ", 0) == 0)
        {
          ++all;
          converged += line.find("outcome converged") != std::string::npos;
        }
    return {converged, all};
  }

  /**
   * Send @p signal to @p pid as soon as @p ready holds (polled), unless the
   * run ends first; true if it was stopped.
   */
  template <typename Ready>
  bool
  stop_when(const pid_t pid, const int signal, const Ready &ready)
  {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(5);
    while (std::chrono::steady_clock::now() < deadline)
      {
        if (waitpid(pid, nullptr, WNOHANG) == pid)
          return false;
        if (ready())
          {
            kill(pid, signal);
            return true;
          }
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
      }
    kill(pid, SIGKILL);
    return false;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ostream                            &out = buckle_test::output();

  // Three solves: converged (alpha 1), failed (alpha 1), failed (alpha 2/3).
  // Perturbation 1: see tests/annulus_deflation (the default 0.1 leaves the
  // first solve's convergence to the factorisation's round-off).
  const std::string prm = buckle_test::buckling_annulus(R"(
subsection Deflation
  set Minimum shift = 0.6
  set Perturbation  = 1
end
)");
  for (const std::string folder : {"uninterrupted", "stopped"})
    {
      fs::remove_all(folder);
      fs::create_directories(folder);
      std::ofstream(fs::path(folder) / "run.prm") << prm;
    }

  out << "uninterrupted run: status " << finish(start("uninterrupted", "run.prm")) << std::endl;
  const auto whole = journaled("uninterrupted");
  out << "  journal: " << whole.second << " solves, " << whole.first << " converged" << std::endl;

  const pid_t first   = start("stopped", "run.prm");
  const bool  by_term = stop_when(first, SIGTERM, [] { return journaled("stopped").first >= 1; });
  const int   term_status = finish(first);
  const auto  at_term     = journaled("stopped");
  out << "stopped by SIGTERM after a converged solve: "
      << (by_term && term_status == 128 + SIGTERM && at_term.first >= 1 ? "yes" : "no")
      << std::endl;
  out << "  before the end of the sweep: " << (at_term.second < whole.second ? "yes" : "no")
      << std::endl;

  const pid_t second = start("stopped", "--resume run.prm");
  const bool  by_kill =
    stop_when(second, SIGKILL, [&] { return journaled("stopped").second > at_term.second; });
  const int kill_status = finish(second);
  out << "resumed, then stopped by SIGKILL after a further solve: "
      << (by_kill && kill_status == 128 + SIGKILL ? "yes" : "no") << std::endl;

  out << "resumed to the end: status " << finish(start("stopped", "--resume run.prm")) << std::endl;
  const auto end = journaled("stopped");
  out << "  journal: " << end.second << " solves, " << end.first << " converged" << std::endl;

  const std::string log     = read("stopped/log.txt");
  std::size_t       replays = 0;
  for (std::size_t at = log.find("[replayed from the checkpoint]"); at != std::string::npos;
       at             = log.find("[replayed from the checkpoint]", at + 1))
    ++replays;
  out << "solves replayed from the checkpoint instead of solved again: "
      << (replays >= at_term.second + 1 ? "yes" : "no") << std::endl;

  const std::string table = read("uninterrupted/out/solutions.csv");
  out << "solution table as the uninterrupted run's: "
      << (!table.empty() && table == read("stopped/out/solutions.csv") ? "yes" : "no") << std::endl;
  unsigned int rows = 0;
  for (const char c : table)
    rows += c == '\n';
  out << "  " << rows - 1 << " solutions" << std::endl;
  bool profiles = true;
  for (unsigned int id = 0; id + 1 < rows; ++id)
    {
      std::ostringstream name;
      name << "out/profile-" << std::setw(4) << std::setfill('0') << id << ".csv";
      const std::string a = read(fs::path("uninterrupted") / name.str());
      profiles            = profiles && !a.empty() && a == read(fs::path("stopped") / name.str());
    }
  out << "profiles as the uninterrupted run's: " << (profiles ? "yes" : "no") << std::endl;
}
