// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

#include <buckle/core/parameter_tools.h>
#include <buckle/output/run_summary.h>
#include <buckle/records/wavenumber_row.h>

#include <deal.II/base/parameter_handler.h>

#include <string>
#include <vector>

namespace buckle
{
  /**
   * Which wavenumber a circular sheet selects at its load (issue 32): for
   * each k of a band around the onset's critical wavenumber, the branch
   * born at k's bifurcation of the axisymmetric branch, followed on the
   * sector pi/k to the load. This component holds the entries and reads one
   * sector run's summary into its row; the runs themselves are made by the
   * application (app/wavenumber_study.h), each a complete run of its own.
   */
  class WavenumberSelection
  {
  public:
    struct Parameters
    {
      Parameters();

      bool                           enabled;
      std::string                    wavenumber_list; // 'Wavenumbers' as given
      std::vector<unsigned int>      wavenumbers;     // empty: the band
      unsigned int                   band;
      ParameterTools::OptionalNumber start_load;
      ParameterTools::OptionalNumber voltage;

      /** Declare this component's entries, each bound to its member (ParameterTools::Section). */
      void
      add_parameters(dealii::ParameterHandler &prm);
      /** After parsing: check the entries (InputError) and read the list. */
      void
      check();
    };

    /** The k to run: the given list, or @p critical plus and minus the band (k >= 2). */
    static std::vector<unsigned int>
    wavenumbers(const Parameters &parameters, unsigned int critical);

    /**
     * The row of @p k from the summary @p sector of its run on the sector
     * pi/k (branches from the axisymmetric state, the first bifurcation
     * switched onto, the states where the new branch passes the load kept):
     * the onset, the lowest such state's energy gain (full disc), amplitude
     * and index, and what the branch did (subcritical, folds, bifurcations
     * again, where it ends).
     */
    static WavenumberRow
    read_sector_run(unsigned int k, const RunSummary &sector);

    /** Mark the crossed row of lowest gain (if below 0) as selected; returns its position (or -1).
     */
    static int
    select(std::vector<WavenumberRow> &rows);

    /** The rows as CSV text (wavenumbers.csv). */
    static std::string
    csv(const std::vector<WavenumberRow> &rows);
  };
} // namespace buckle
