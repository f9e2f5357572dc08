// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

#include <buckle/output/run_summary.h>
#include <buckle/records/threshold_row.h>

#include <deal.II/base/parameter_handler.h>

#include <string>
#include <vector>

namespace buckle
{
  /**
   * The disc's two thresholds against the prestretch (issue 33, SPEC 10):
   * for each lambda_p of a list, in the axisymmetric model, the branch of
   * tau_n from a low voltage up, each branch stopped at its first
   * bifurcation and an axisymmetric (m = 0) one switched onto, so that the
   * flat state's bulge and the bulged branch's first wrinkle mode are both
   * found. This component holds the entries, the voltage law that turns a
   * state's (tau_n, D) into a voltage, and reads one run's summary into its
   * row; the runs are made by the application (app/threshold_study.h).
   */
  class PrestretchThresholds
  {
  public:
    struct Parameters
    {
      Parameters();

      bool                enabled;
      std::string         prestretch_list; // 'Prestretches' as given
      std::vector<double> prestretches;
      double              start_voltage;
      double              maximum_voltage;

      /** Declare this component's entries, each bound to its member (ParameterTools::Section). */
      void
      add_parameters(dealii::ParameterHandler &prm);
      /** After parsing: check the entries (InputError) and read the list. */
      void
      check();
    };

    /** The voltage law tau_n = tau_ref (V / V_ref)^2 (D_ref / D)^3 (SPEC 7). */
    struct VoltageLaw
    {
      double tau_ref = 0, V_ref = 0, D_ref = 0;

      /** V of the state with traction @p tau and thickness @p D. */
      double
      voltage(double tau, double D) const;

      /** tau_n at voltage @p V and thickness @p D. */
      double
      traction(double V, double D) const;
    };

    /**
     * The row of prestretch @p lambda from the summary @p run of its branches
     * (gravity @p rho_g: with it the primary threshold is the steepest rise
     * of |w(0)| along the first branch; without, the flat state's m = 0
     * bifurcation); voltages above @p maximum_voltage are not reported.
     */
    static ThresholdRow
    read_run(double            lambda,
             const RunSummary &run,
             const VoltageLaw &law,
             double            rho_g,
             double            maximum_voltage);

    /** The rows as CSV text (thresholds.csv). */
    static std::string
    csv(const std::vector<ThresholdRow> &rows);
  };
} // namespace buckle
