// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

#include <buckle/core/electrode_loads.h>

#include <string>
#include <vector>

namespace buckle
{
  /**
   * A measured profile: deflection against position along a diameter of
   * the sheet (the distance from the centre; negative positions are the
   * other half of the diameter), both in D0.
   */
  struct MeasuredProfile
  {
    std::string         file;
    std::vector<double> position;
    std::vector<double> deflection;

    /**
     * Read @p file: comma-separated rows "position,deflection", an optional
     * header line first, '#' comments and blank lines skipped; both columns
     * multiplied by @p scale (1/D0 for a file in mm). Throws InputError
     * naming the file and the row for a row that does not parse, a value
     * that is not finite, or fewer than @p least_points rows. (Defined with
     * the fit, studies/profile_fit.cc.)
     */
    static MeasuredProfile
    read(const std::string &file, double scale, unsigned int least_points);
  };

  /** A fitted quantity and its standard error. */
  struct FitEstimate
  {
    std::string name;
    double      value          = 0;
    double      standard_error = 0;
  };

  /** One stage of a profile fit, as it ended on the final mesh. */
  struct FitStage
  {
    std::string              name; // "gravity" or "reference"
    std::vector<FitEstimate> estimates;
    double                   rms_residual = 0;
    double                   correlation  = 0; // of the two estimates, if two
    unsigned int             iterations   = 0; // Gauss-Newton, all meshes
    unsigned int             evaluations  = 0; // model solves, all meshes
    MeasuredProfile          data;
    std::vector<double>      model; // the deflection at each stretched data position
  };

  /** What a profile fit found: its stages, the fitted loads and stretch. */
  struct FitResult
  {
    std::vector<FitStage> stages;
    ElectrodeLoads        loads; // the fitted loads at the reference voltage
    double                stretch           = 1;
    unsigned int          newton_iterations = 0;
  };
} // namespace buckle
