// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

#include <buckle/axisymmetric_model.h>
#include <buckle/branch_follower.h>
#include <buckle/electrode_loads.h>
#include <buckle/level.h>
#include <buckle/linear_solver.h>
#include <buckle/load_path.h>
#include <buckle/material.h>
#include <buckle/newton_solver.h>
#include <buckle/output_writer.h>
#include <buckle/parameters.h>
#include <buckle/problem.h>
#include <buckle/profile_fit.h>
#include <buckle/run_summary.h>
#include <buckle/scene.h>
#include <buckle/solution_recorder.h>
#include <buckle/solution_search.h>
#include <buckle/stability.h>
#include <buckle/voltage_series.h>

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/timer.h>

#include <memory>
#include <ostream>

namespace buckle
{
  /**
   * One run of the program, as its stages: set up (every component's
   * parameters read, throwing InputError before anything is written; the
   * scene built), follow the load path (on the coarse mesh when nested
   * iteration is on), finish on the final mesh, record the first solution,
   * search for more, report. Each stage is one function; the components do
   * the work.
   */
  class Driver
  {
  public:
    static void
    declare_parameters(dealii::ParameterHandler &prm);

    /** @p prm must hold the parsed input; @p log receives the progress (rank 0). */
    Driver(MPI_Comm comm, dealii::ParameterHandler &prm, std::ostream &log);

    /** Run all stages; the summary is also written to 'summary.json'. */
    RunSummary
    run();

  private:
    /** The stages of the 3D model, from the load path to the search. */
    void
    run_3d(const MooneyRivlin  &material,
           OutputWriter        &writer,
           dealii::TimerOutput &timer,
           RunSummary          &summary);

    /** What the axisymmetric model takes of the run's parameters. */
    AxisymmetricModel::Setup
    axisymmetric_setup() const;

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

    /** The axisymmetric model's run (AxisymmetricModel). */
    void
    run_axisymmetric(const MooneyRivlin  &material,
                     OutputWriter        &writer,
                     dealii::TimerOutput &timer,
                     RunSummary          &summary);

    /** Throw InputError unless the scene and the stages asked for have an axisymmetric model. */
    void
    check_axisymmetric() const;

    /** The log's header: scene, material, loads, solver, output. */
    void
    report_setup(const MooneyRivlin &material) const;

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

    /**
     * For a voltage series: if @p x (an equilibrium on @p level) is unstable,
     * deflated Newton from it plus and minus its most unstable mode; @p x
     * becomes the lowest-energy state found below its own energy (true), or
     * stays (false).
     */
    bool
    leave_unstable_state(Level &level, BlockVector &x) const;

    /** Timings, memory and wall time into @p summary, written as summary.json. */
    void
    complete_summary(RunSummary &summary, const dealii::TimerOutput &timer, double wall_time) const;

    /** The log's results block. */
    void
    report_results(const RunSummary &summary) const;

    /** The final mesh's linear solver and back end, for the log and the summary. */
    std::string
    solver_description() const;

    /** The linear solver of the load path's mesh (direct there if asked). */
    LinearSolver::Parameters
    path_solver() const;

    unsigned int
    path_level() const;

    MPI_Comm                   comm;
    dealii::ParameterHandler  &prm;
    dealii::ConditionalOStream pcout;

    RunParameters                run_parameters;
    MooneyRivlin::Parameters     material_parameters;
    ElectrodeLoads               loads;
    Problem::Parameters          discretisation;
    NewtonSolver::Parameters     newton_parameters;
    LoadPath::Parameters         load_path_parameters;
    LinearSolver::Parameters     solver_parameters;
    OutputWriter::Parameters     output_parameters;
    SolutionSearch::Parameters   search_parameters;
    Stability::Parameters        stability_parameters;
    FourierStability::Parameters fourier_parameters;
    BranchFollower::Parameters   branch_parameters;
    VoltageSeries::Parameters    voltage_parameters;
    ProfileFit::Parameters       fit_parameters;
    std::unique_ptr<Scene>       scene;
    const NewtonSolver           newton;
    const Stability              stability;
  };
} // namespace buckle
