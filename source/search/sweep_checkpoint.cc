// SPDX-License-Identifier: LGPL-2.1-or-later
#include <buckle/core/atomic_file.h>
#include <buckle/core/parameter_tools.h>
#include <buckle/core/scene.h>
#include <buckle/search/sweep_checkpoint.h>

#include <deal.II/base/mpi.h>
#include <deal.II/distributed/solution_transfer.h>

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace buckle
{
  using namespace dealii;
  namespace fs = std::filesystem;

  namespace
  {
    /**
     * The parameters that decide a sweep's path: all of them except those
     * that only say when to stop, whether to resume, and where the output
     * (with the checkpoint) is.
     */
    std::string
    fingerprint(const ParameterHandler &prm)
    {
      std::ostringstream all;
      prm.print_parameters(all, ParameterHandler::ShortPRM);
      std::istringstream lines(all.str());
      std::ostringstream kept;
      for (std::string line; std::getline(lines, line);)
        if (line.find("set Time limit") == std::string::npos &&
            line.find("set Resume") == std::string::npos &&
            line.find("set Output directory") == std::string::npos)
          kept << line << '\n';
      return kept.str();
    }

    /** The first line in which @p a and @p b differ, for the log. */
    std::string
    first_difference(const std::string &a, const std::string &b)
    {
      std::istringstream sa(a), sb(b);
      std::string        la, lb;
      while (true)
        {
          const bool ga = bool(std::getline(sa, la)), gb = bool(std::getline(sb, lb));
          if (!ga && !gb)
            return "";
          if (!ga || !gb || la != lb)
            return "'" + (ga ? la : lb) + "'";
        }
    }

    const char *
    outcome_name(const SweepCheckpoint::Outcome o)
    {
      switch (o)
        {
          case SweepCheckpoint::Outcome::converged:
            return "converged";
          case SweepCheckpoint::Outcome::capped:
            return "capped";
          default:
            return "failed";
        }
    }

    // The files Triangulation::save(name) writes.
    const std::vector<std::string> saved_file_suffixes = {"",
                                                          ".info",
                                                          "_fixed.data",
                                                          "_variable.data"};
  } // namespace

  SweepCheckpoint::SweepCheckpoint(const std::string      &directory,
                                   const ParameterHandler &prm,
                                   const bool              resume,
                                   MPI_Comm                comm,
                                   std::ostream           &log)
    : dir(directory)
    , comm(comm)
  {
    const bool        root       = Utilities::MPI::this_mpi_process(comm) == 0;
    const std::string parameters = fingerprint(prm);
    const std::string journal    = dir + "/journal.txt";

    // Rank 0 reads and decides; the others receive the journal's text.
    std::string text;
    std::string note;
    if (root && resume)
      {
        std::ifstream in_prm(dir + "/parameters.prm"), in_journal(journal);
        if (!in_prm || !in_journal)
          note = "no checkpoint in " + dir + ": starting a new sweep";
        else
          {
            std::stringstream saved;
            saved << in_prm.rdbuf();
            if (saved.str() != parameters)
              note = "the checkpoint in " + dir +
                     " was written with other parameters (first difference " +
                     first_difference(saved.str(), parameters) + "): starting a new sweep";
            else
              {
                std::stringstream s;
                s << in_journal.rdbuf();
                text = s.str();
              }
          }
      }
    text = Utilities::MPI::broadcast(comm, text, 0);

    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);)
      {
        if (line.empty() || line[0] == '#')
          continue;
        std::istringstream fields(line);
        std::string        key[6], outcome;
        unsigned int       number = 0;
        Entry              e;
        fields >> key[0] >> number >> key[1] >> e.shift_index >> key[2] >> e.seed >> key[3] >>
          outcome >> key[4] >> e.iterations >> key[5] >> e.residual;
        if (!fields || key[0] != "solve" || number != entries.size() || key[1] != "shift_index" ||
            key[2] != "seed" || key[3] != "outcome" || key[4] != "iterations" ||
            key[5] != "residual")
          throw InputError("the checkpoint journal " + journal + " is damaged at line '" + line +
                           "'; remove " + dir + " to start a new sweep");
        e.outcome = outcome == "converged" ? Outcome::converged :
                    outcome == "capped"    ? Outcome::capped :
                                             Outcome::failed;
        entries.push_back(e);
      }

    if (root)
      {
        if (resume && note.empty())
          log << "Resuming the deflation sweep from " << dir << ": " << entries.size()
              << " deflated solve(s) in its journal are replayed without solving." << std::endl;
        else if (resume)
          log << "Resume: " << note << "." << std::endl;
        if (entries.empty())
          {
            fs::remove_all(dir);
            fs::create_directories(dir);
            write_atomically(dir + "/parameters.prm", parameters);
            write_journal();
          }
      }
    MPI_Barrier(comm);
  }

  std::string
  SweepCheckpoint::state_name(const unsigned int entry) const
  {
    std::ostringstream name;
    name << dir << "/state-" << std::setw(4) << std::setfill('0') << entry;
    return name.str();
  }

  void
  SweepCheckpoint::write_journal() const
  {
    if (Utilities::MPI::this_mpi_process(comm) != 0)
      return;
    std::ostringstream s;
    s << "# The deflated solves of a sweep, in order; state-NNNN holds the state solve NNNN\n"
      << "# converged to. Written as each solve ends; read when the run is resumed.\n"
      << std::setprecision(17);
    for (unsigned int n = 0; n < entries.size(); ++n)
      {
        const Entry &e = entries[n];
        s << "solve " << n << " shift_index " << e.shift_index << " seed " << e.seed << " outcome "
          << outcome_name(e.outcome) << " iterations " << e.iterations << " residual " << e.residual
          << '\n';
      }
    write_atomically(dir + "/journal.txt", s.str());
  }

  void
  SweepCheckpoint::record(const Entry &e, const BlockVector &x, const Problem &problem)
  {
    if (e.outcome == Outcome::converged)
      {
        const std::string                                       name = state_name(entries.size());
        const std::string                                       tmp  = name + ".tmp";
        const BlockVector                                       ghosted = problem.make_ghosted(x);
        parallel::distributed::SolutionTransfer<3, BlockVector> transfer(problem.dof_handler);
        transfer.prepare_for_serialization(ghosted);
        problem.triangulation.save(tmp);
        MPI_Barrier(comm);
        if (Utilities::MPI::this_mpi_process(comm) == 0)
          for (const auto &suffix : saved_file_suffixes)
            if (fs::exists(tmp + suffix))
              fs::rename(tmp + suffix, name + suffix);
      }
    entries.push_back(e);
    write_journal();
    MPI_Barrier(comm);
  }

  BlockVector
  SweepCheckpoint::state(const unsigned int entry, const Problem &problem) const
  {
    AssertThrow(entry < entries.size() && entries[entry].outcome == Outcome::converged,
                ExcMessage("solve " + std::to_string(entry) + " of the journal has no state"));
    const std::string name = state_name(entry);
    AssertThrow(fs::exists(name + ".info"),
                ExcMessage("the checkpoint state " + name + " is missing; remove " + dir +
                           " to start a new sweep"));

    // Rebuild the saved mesh and its DoFs beside the problem's, read the
    // state, and copy it cell by cell (matched by CellId) to the problem.
    Problem saved(problem.comm, problem.scene, problem.fe.degree);
    saved.use_monolithic_matrix = false;
    saved.use_block_matrix      = false;
    saved.make_mesh(0);
    saved.triangulation.load(name);
    saved.setup_system();
    BlockVector                                             owned = saved.make_vector();
    parallel::distributed::SolutionTransfer<3, BlockVector> transfer(saved.dof_handler);
    transfer.deserialize(owned);
    const BlockVector from = saved.make_ghosted(owned);

    AssertThrow(saved.triangulation.n_global_active_cells() ==
                  problem.triangulation.n_global_active_cells(),
                ExcMessage("the checkpoint state " + name + " is on another mesh"));
    BlockVector                          x = problem.make_vector();
    const unsigned int                   n = problem.fe.n_dofs_per_cell();
    std::vector<types::global_dof_index> to_dofs(n), from_dofs(n);
    bool                                 matched = true;
    for (const auto &cell : problem.dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          const auto tria_cell = saved.triangulation.create_cell_iterator(cell->id());
          const DoFHandler<3>::active_cell_iterator other(&saved.triangulation,
                                                          tria_cell->level(),
                                                          tria_cell->index(),
                                                          &saved.dof_handler);
          if (!other->is_active() || !other->is_locally_owned())
            {
              matched = false;
              break;
            }
          cell->get_dof_indices(to_dofs);
          other->get_dof_indices(from_dofs);
          for (unsigned int i = 0; i < n; ++i)
            if (problem.owned_dofs.is_element(to_dofs[i]))
              x(to_dofs[i]) = from(from_dofs[i]);
        }
    x.compress(VectorOperation::insert);
    AssertThrow(Utilities::MPI::min(matched ? 1 : 0, comm) == 1,
                ExcMessage("the checkpoint state " + name +
                           " is partitioned differently from this run's mesh; resume on the "
                           "number of ranks the sweep was started with"));
    return x;
  }
} // namespace buckle
