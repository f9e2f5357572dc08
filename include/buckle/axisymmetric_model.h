// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

#include <buckle/branch_follower.h>
#include <buckle/fourier_stability.h>
#include <buckle/load_path.h>
#include <buckle/material.h>
#include <buckle/newton_solver.h>
#include <buckle/output_writer.h>
#include <buckle/run_summary.h>
#include <buckle/voltage_series.h>

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/timer.h>

namespace buckle
{
  class AxisymmetricSystem;
  class CircularScene;

  /**
   * A run of the axisymmetric model ('Model = axisymmetric'): the load path
   * on the meridian mesh at its final resolution (the 2D problem is small, so
   * there is no nested iteration), the first solution measured and written
   * (solutions.csv, the midline profile, the meridian VTU, the run summary's
   * entries) with its stability by Fourier modes (fourier_spectrum.csv),
   * then the axisymmetric branch followed in a load parameter to the onset
   * of the first non-axisymmetric mode, and the voltage series, if asked
   * for. Pi is that of the full disc; the 3D model's is that of its
   * simulated domain (a quarter, half or full disc).
   */
  class AxisymmetricModel
  {
  public:
    /** What the model needs of the run's parameters. */
    struct Setup
    {
      unsigned int                        degree      = 2;
      unsigned int                        refinements = 0;
      const LoadPath::Parameters         *load_path   = nullptr;
      const VoltageSeries::Parameters    *voltages    = nullptr;
      const ElectrodeLoads               *loads       = nullptr; // those of subsection 'Loads'
      const Stability::Parameters        *stability   = nullptr;
      const FourierStability::Parameters *fourier     = nullptr;
      const BranchFollower::Parameters   *branches    = nullptr;
      const NewtonSolver::Parameters     *newton      = nullptr;
    };

    AxisymmetricModel(CircularScene                    &scene,
                      const MooneyRivlin               &material,
                      const Setup                      &setup,
                      const NewtonSolver               &newton,
                      const dealii::ConditionalOStream &log);

    /** Solve, write the outputs with @p writer and fill @p summary; throws ConvergenceFailure. */
    void
    run(OutputWriter &writer, dealii::TimerOutput &timer, RunSummary &summary) const;

    /**
     * Set up @p system on the meridian mesh and follow the load path there
     * (load_path.csv, the summary's load path, mesh and iterations); returns
     * the state at full load and its |R| in @p residual. Throws
     * ConvergenceFailure.
     */
    BlockVector
    follow_load_path(AxisymmetricSystem &system,
                     OutputWriter       &writer,
                     RunSummary         &summary,
                     double             &residual) const;

  private:
    /** Energy, deflections and (for the annulus: none) ripples of @p x. */
    SolutionRecord
    measure(const AxisymmetricSystem &system, const BlockVector &x) const;

    /**
     * The Fourier-mode stability of @p x into @p record (its index on the
     * simulated domain and its softest eigenvalues) and, for the first
     * solution (@p table), fourier_spectrum.csv and the summary.
     */
    void
    analyse(const FourierStability &analysis,
            const BlockVector      &x,
            SolutionRecord         &record,
            bool                    table,
            OutputWriter           &writer,
            RunSummary             &summary) const;

    /**
     * The axisymmetric branch through @p first followed, its Fourier-mode
     * stability at every point (branches.csv, the summary).
     */
    void
    follow_branch(AxisymmetricSystem &system,
                  const BlockVector  &first,
                  OutputWriter       &writer,
                  RunSummary         &summary) const;

    /** The voltage series from the first solution @p first; voltage_series.csv and profiles. */
    void
    run_voltage_series(AxisymmetricSystem     &system,
                       const FourierStability *analysis,
                       const BlockVector      &first,
                       OutputWriter           &writer,
                       RunSummary             &summary) const;

    CircularScene                    &scene;
    const MooneyRivlin               &material;
    const Setup                       setup;
    const NewtonSolver               &newton;
    const dealii::ConditionalOStream &log;
  };
} // namespace buckle
