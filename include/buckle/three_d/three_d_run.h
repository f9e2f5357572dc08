// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

#include <buckle/level/level.h>
#include <buckle/run/configuration.h>
#include <buckle/run/run_context.h>
#include <buckle/search/solution_recorder.h>
#include <buckle/stability/stability.h>

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/timer.h>

#include <vector>

namespace buckle
{
  /**
   * One run of the 3D model ('Model = 3d'), as its stages: the load path
   * (on the coarse mesh when nested iteration is on) or the axisymmetric
   * start, the finish on the final mesh, the fit, the first solution, the
   * voltage series, the search, the branches. Each stage is one function;
   * the components do the work. Made and run by the registered model '3d'.
   */
  class ThreeDRun
  {
  public:
    ThreeDRun(Configuration &config, const RunContext &context);

    /** The stages of the 3D model, from the load path to the search. */
    void
    run(const MooneyRivlin  &material,
        OutputWriter        &writer,
        dealii::TimerOutput &timer,
        RunSummary          &summary);

    /**
     * 'Start from axisymmetric': the load path in the axisymmetric model,
     * its state revolved onto @p level built at the final resolution, Newton
     * at full load there; returns the 3D state and its |R| in @p residual.
     */
    BlockVector
    start_from_axisymmetric(Level               &level,
                            const MooneyRivlin  &material,
                            OutputWriter        &writer,
                            dealii::TimerOutput &timer,
                            RunSummary          &summary,
                            double              &residual) const;

    /** The load path on @p level's first mesh; returns the state at full load. */
    BlockVector
    follow_load_path(Level              &level,
                     const MooneyRivlin &material,
                     OutputWriter       &writer,
                     RunSummary         &summary,
                     double             &residual) const;

    /** Nested iteration from the load path's mesh to the final one (throws if Newton fails). */
    void
    finish_on_final_mesh(Level        &level,
                         BlockVector  &state,
                         OutputWriter &writer,
                         RunSummary   &summary,
                         double       &residual) const;

    /**
     * Fit the loads to the measured profiles, on the load path's mesh (a
     * second level, from @p on_path_mesh) and then on @p level (from
     * @p state); both states are the fitted loads' equilibria on return, and
     * the fitted loads are the run's from then on. Writes fit.csv and
     * fit_profiles.csv.
     */
    void
    fit_profiles(Level               &level,
                 const MooneyRivlin  &material,
                 BlockVector         &state,
                 BlockVector         &on_path_mesh,
                 OutputWriter        &writer,
                 dealii::TimerOutput &timer,
                 RunSummary          &summary);

    /** The first solution into the table, with its error norms if the scene has an exact one. */
    void
    record_first_solution(Level             &level,
                          const BlockVector &state,
                          double             residual,
                          SolutionRecorder  &recorder,
                          RunSummary        &summary) const;

    /** Deflation and continuation from the first solution. */
    void
    search(Level               &level,
           const MooneyRivlin  &material,
           const BlockVector   &first,
           const BlockVector   &first_on_path_mesh,
           SolutionRecorder    &recorder,
           OutputWriter        &writer,
           dealii::TimerOutput &timer,
           RunSummary          &summary);

    /**
     * Follow the first solution's branch in a load parameter, switching onto
     * the branches that leave it; branches.csv and the critical modes.
     * Returns the states where switched branches pass the given loads.
     */
    std::vector<BlockVector>
    follow_branches(Level             &level,
                    const BlockVector &first,
                    OutputWriter      &writer,
                    RunSummary        &summary);

    /**
     * The voltage series from the first solution @p first: each voltage's
     * state measured (with its stability if the analysis is on), its VTU and
     * profile written and its row added to voltage_series.csv as it is done.
     */
    void
    run_voltage_series(Level             &level,
                       const BlockVector &first,
                       OutputWriter      &writer,
                       SolutionRecorder  &recorder,
                       RunSummary        &summary);

  private:
    MPI_Comm                          comm;
    dealii::ParameterHandler         &prm;
    const dealii::ConditionalOStream &pcout;
    Configuration                    &config;
    Scene                            &scene;
    const NewtonSolver               &newton;
    const Stability                   stability;
  };
} // namespace buckle
