// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

#include <buckle/fe/problem.h>

#include <deal.II/base/parameter_handler.h>

#include <string>
#include <vector>

namespace buckle
{
  /**
   * What a deflation sweep needs to continue after it was stopped (SIGTERM,
   * SIGKILL, a time limit, a crash): a journal of its deflated solves in
   * order (shift index, perturbation seed, outcome, iterations, residual)
   * and every state a solve converged to, saved on the search mesh with
   * deal.II's serialization (Triangulation::save with a SolutionTransfer)
   * before its journal line is written. The sweep is deterministic given its
   * parameters, so a resumed sweep replays the journal without solving
   * (deflating the saved states, restarting from the same bases) and then
   * goes on exactly where the journal ends. Every file is written under a
   * temporary name and renamed, so a stopped run never leaves one half
   * written. The parameters the journal was written with are kept beside it;
   * a checkpoint is only resumed with the same ones.
   */
  class SweepCheckpoint
  {
  public:
    /** How a deflated solve ended. */
    enum class Outcome
    {
      converged,
      failed,
      capped // the residual cap: the sweep restarts from the first solution
    };

    /** One journal line: a finished deflated solve. */
    struct Entry
    {
      unsigned int shift_index = 0; // alpha = initial shift * ratio^shift_index
      unsigned int seed        = 0; // of the restart perturbation
      Outcome      outcome     = Outcome::failed;
      unsigned int iterations  = 0;
      double       residual    = 0;
    };

    /**
     * The checkpoint in @p directory for a run with the parameters @p prm.
     * With @p resume, reads a journal written with the same parameters (the
     * 'Time limit', 'Resume' and 'Output directory' entries may differ) and says in @p log what
     * it found; without, or if there is none or it does not match, clears the
     * directory for a new sweep.
     */
    SweepCheckpoint(const std::string              &directory,
                    const dealii::ParameterHandler &prm,
                    bool                            resume,
                    MPI_Comm                        comm,
                    std::ostream                   &log);

    /** The journal to replay (empty for a new sweep). */
    const std::vector<Entry> &
    journal() const
    {
      return entries;
    }

    /**
     * The state the converged solve @p entry (an index into journal())
     * reached, on @p problem's mesh (which must be the mesh it was saved
     * from: the same scene, degree and refinement).
     */
    BlockVector
    state(unsigned int entry, const Problem &problem) const;

    /** Append @p e; @p x is the converged state (ignored unless converged). */
    void
    record(const Entry &e, const BlockVector &x, const Problem &problem);

  private:
    std::string
    state_name(unsigned int entry) const;

    void
    write_journal() const;

    std::string        dir;
    MPI_Comm           comm;
    std::vector<Entry> entries;
  };
} // namespace buckle
