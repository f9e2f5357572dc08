// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

#include <buckle/app/sub_run.h>
#include <buckle/output/run_summary.h>
#include <buckle/run/configuration.h>

#include <deal.II/base/conditional_ostream.h>

#include <string>
#include <utility>
#include <vector>

namespace buckle
{
  /**
   * The runs of a wavenumber selection ('Wavenumber selection/Enabled'):
   * the onset in the axisymmetric model, then one sector run per k, each a
   * complete run of the program (a Driver on the run's own parameters with
   * a few entries changed) in a folder of the output directory with its own
   * log and summary; the rows (studies/wavenumber_selection.h) go to
   * wavenumbers.csv and the summary, and the selection to the log.
   */
  class WavenumberStudy
  {
  public:
    WavenumberStudy(const Configuration &config, const dealii::ConditionalOStream &log);

    /** All runs; the study's summary (its rows and selection, no solutions). */
    RunSummary
    run();

  private:
    /** One complete run in @p folder of the output directory, the file's entries with @p settings.
     */
    RunSummary
    sub_run(const std::string &folder, const std::vector<Setting> &settings) const;

    /** The entries that switch the deflation sweep and its starts off. */
    static std::vector<Setting>
    no_search();

    /** The branch of tau_n followed up from @p start_load to @p maximum. */
    static std::vector<Setting>
    branches_up(double start_load, double maximum);

    /** The onset run: its summary, from which the critical wavenumber and load are read. */
    RunSummary
    onset_run(double start_load) const;

    /**
     * 'Voltage': the tau_n of the law at that voltage (a voltage series of
     * one voltage in the axisymmetric model), which becomes the load of every
     * later run (with kappa and s0 kept).
     */
    void
    load_from_voltage(double voltage);

    /** The row of wavenumber @p k (its sector run, or why there is none). */
    WavenumberRow
    sector_row(unsigned int k, double start_load) const;

    /** The table of the rows and the selection, to the log. */
    void
    report(const RunSummary::WavenumberSelection &selection) const;

    const Configuration              &config;
    const dealii::ConditionalOStream &log;
    std::string                       parameters; // the run's entries, as parsed
    double                            load;       // tau_n the branches are followed to
    std::vector<Setting>              loads; // the Loads entries of every run (empty: the file's)
  };
} // namespace buckle
