// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

#include <buckle/output/run_summary.h>
#include <buckle/run/configuration.h>

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/timer.h>

#include <ostream>

namespace buckle
{
  /**
   * One run of the program: binds every entry to its component
   * (Configuration) when made; run() checks the parsed input (InputError,
   * before anything is written), writes the log's header and the parameters
   * used, lets the chosen model run its stages, and completes the summary
   * (summary.json) and the log's results. Knows no model, scene or stage by
   * name.
   */
  class Driver
  {
  public:
    /** Declare every entry in @p prm; @p log receives the progress (rank 0). */
    Driver(MPI_Comm comm, dealii::ParameterHandler &prm, std::ostream &log);

    /** The entries, bound; parse @p prm before run(). */
    Configuration configuration;

    /** Check the input and run; the summary is also written to 'summary.json'. */
    RunSummary
    run();

  private:
    /** The log's header: scene, material, loads, model, solver, output. */
    void
    report_setup(const MooneyRivlin &material) const;

    /** Timings, memory and wall time into @p summary, written as summary.json. */
    void
    complete_summary(RunSummary &summary, const dealii::TimerOutput &timer, double wall_time) const;

    MPI_Comm                   comm;
    dealii::ParameterHandler  &prm;
    dealii::ConditionalOStream pcout;
  };
} // namespace buckle
