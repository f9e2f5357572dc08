// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

#include <buckle/core/material.h>
#include <buckle/fe/newton_solver.h>
#include <buckle/output/output_writer.h>
#include <buckle/output/run_summary.h>

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/timer.h>

namespace buckle
{
  /**
   * What a model's run works with besides its configuration: the
   * communicator, the log, the timers, the writer of the output folder, the
   * summary it fills, and the material and Newton solver every stage shares.
   */
  struct RunContext
  {
    MPI_Comm                          comm;
    const dealii::ConditionalOStream &log;
    dealii::TimerOutput              &timer;
    OutputWriter                     &writer;
    RunSummary                       &summary;
    const MooneyRivlin               &material;
    const NewtonSolver               &newton;
  };
} // namespace buckle
