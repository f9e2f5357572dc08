// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

#include <buckle/axisymmetric/fourier_stability.h>
#include <buckle/branches/branch_follower.h>
#include <buckle/core/material.h>
#include <buckle/fe/load_path.h>
#include <buckle/fe/newton_solver.h>
#include <buckle/output/output_writer.h>
#include <buckle/output/run_summary.h>
#include <buckle/run/configuration.h>
#include <buckle/studies/voltage_series.h>

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/timer.h>

namespace buckle
{
  class AxisymmetricSystem;
  class CircularScene;

  /**
   * One run of the axisymmetric model ('Model = axisymmetric'): the load path
   * on the meridian mesh at its final resolution (the 2D problem is small, so
   * there is no nested iteration), the first solution measured and written
   * (solutions.csv, the midline profile, the meridian VTU, the run summary's
   * entries) with its stability by Fourier modes (fourier_spectrum.csv),
   * then the axisymmetric branch followed in a load parameter to the onset
   * of the first non-axisymmetric mode, and the voltage series, if asked
   * for. Pi is that of the full disc; the 3D model's is that of its
   * simulated domain (a quarter, half or full disc).
   */
  class AxisymmetricRun
  {
  public:
    AxisymmetricRun(CircularScene                      &scene,
                    const MooneyRivlin                 &material,
                    const Configuration                &config,
                    const FourierStability::Parameters &fourier,
                    const NewtonSolver                 &newton,
                    const dealii::ConditionalOStream   &log);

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

    CircularScene                      &scene;
    const MooneyRivlin                 &material;
    const Configuration                &config;
    const FourierStability::Parameters &fourier;
    const NewtonSolver                 &newton;
    const dealii::ConditionalOStream   &log;
  };
} // namespace buckle
