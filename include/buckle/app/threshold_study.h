// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

#include <buckle/app/sub_run.h>
#include <buckle/output/run_summary.h>
#include <buckle/run/configuration.h>
#include <buckle/studies/prestretch_thresholds.h>

#include <deal.II/base/conditional_ostream.h>

#include <string>
#include <vector>

namespace buckle
{
  /**
   * The runs of the prestretch thresholds study ('Prestretch
   * thresholds/Enabled'): the calibration of the voltage law (an
   * unstretched run at the reference traction, unless D_ref is given), then
   * for each prestretch one run of branches in the axisymmetric model, each
   * a complete run of the program in its own folder; the rows
   * (studies/prestretch_thresholds.h) go to thresholds.csv, the summary and
   * the log.
   */
  class ThresholdStudy
  {
  public:
    ThresholdStudy(const Configuration &config, const dealii::ConditionalOStream &log);

    /** All runs; the study's summary (its rows, no solutions). */
    RunSummary
    run();

  private:
    /** D_ref: given, or the thickness of the unstretched disc at the reference traction. */
    double
    reference_thickness() const;

    /** The row of prestretch @p lambda (its run, or why there is none). */
    ThresholdRow
    row(double lambda, const PrestretchThresholds::VoltageLaw &law) const;

    /** The table of the rows, to the log. */
    void
    report(const std::vector<ThresholdRow> &rows) const;

    const Configuration              &config;
    const dealii::ConditionalOStream &log;
    const std::string                 parameters; // the run's entries, as parsed
  };
} // namespace buckle
