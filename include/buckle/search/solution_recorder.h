// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

#include <buckle/fe/solution_measures.h>
#include <buckle/level/level.h>
#include <buckle/output/output_writer.h>
#include <buckle/stability/stability.h>

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/timer.h>

#include <vector>

namespace buckle
{
  class Scene;

  /**
   * The record of a run's solutions: measures each one on its level (energy
   * and its parts, central and maximum deflection, ripples, stability), writes its VTU
   * and midline profile, and rewrites the solution table with the
   * minimum-energy row marked, so that a run stopped half way keeps every
   * solution it had. Decides nothing about which states are solutions.
   */
  class SolutionRecorder
  {
  public:
    SolutionRecorder(const Scene                      &scene,
                     OutputWriter                     &writer,
                     const Stability                  &stability,
                     dealii::TimerOutput              &timer,
                     const dealii::ConditionalOStream &log);

    /**
     * @p r with the measures of @p x (on @p level) filled in: energy,
     * deflections, ripples and, if the analysis is on, stability (its result,
     * with the modes, in @p stable). Writes nothing.
     */
    SolutionRecord
    measure(Level &level, const BlockVector &x, SolutionRecord r, Stability::Result &stable) const;

    /** Measure, write and list @p x (on @p level) as the next solution; returns its record. */
    SolutionRecord
    record(Level &level, const BlockVector &x, SolutionRecord r);

    const std::vector<SolutionRecord> &
    records() const
    {
      return solutions;
    }

  private:
    const Scene                      &scene;
    OutputWriter                     &writer;
    const Stability                  &stability;
    dealii::TimerOutput              &timer;
    const dealii::ConditionalOStream &log;
    std::vector<SolutionRecord>       solutions;
  };
} // namespace buckle
