// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

#include <buckle/fe/load_path.h>
#include <buckle/fe/newton_solver.h>
#include <buckle/fe/solution_measures.h>
#include <buckle/records/branch_result.h>
#include <buckle/records/fit_result.h>
#include <buckle/records/search_statistics.h>
#include <buckle/records/threshold_row.h>
#include <buckle/records/voltage_point.h>
#include <buckle/records/wavenumber_row.h>
#include <buckle/stability/stability.h>

#include <deal.II/base/types.h>

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace buckle
{
  /**
   * What one run did and found, for the caller (main, tests) and, as
   * 'summary.json' in the output directory, for scripts: what the log's
   * results block prints and the path that led there. Tests and benchmarks
   * read this, never the log.
   */
  struct RunSummary
  {
    /** One mesh the first solution was solved on, with its Newton steps. */
    struct Mesh
    {
      unsigned int                    level   = 0;
      dealii::types::global_dof_index n_dofs  = 0;
      unsigned int                    n_cells = 0;
      std::vector<NewtonStep>         newton_steps;  // on a refined mesh (the load path's: none)
      std::string                     linear_solver; // the one chosen for this mesh
      std::string                     solver_reason; // why
      std::string                     fallback;      // why it gave way to the direct one, if it did
    };

    std::string scene;
    std::string model;                // 3d or axisymmetric (whose Pi is that of the full disc)
    std::string domain;               // circular scenes: quarter, half, full or 'sector pi/k'
    double      full_disc_factor = 0; // Pi of the full disc / the reported Pi (0: not a disc)
    std::vector<double> prestretch{1, 1, 1}; // lambda_x, lambda_y, lambda_z of the mounted sheet
    std::string         back_end;            // Trilinos or PETSc
    std::string         linear_solver;       // its description, as in the log
    unsigned int        n_ranks = 1;

    dealii::types::global_dof_index n_dofs                 = 0; // final mesh
    unsigned int                    n_cells                = 0;
    unsigned int                    load_steps             = 0; // converged
    unsigned int                    newton_iterations      = 0; // all meshes, all steps
    unsigned int                    fine_newton_iterations = 0; // on the final mesh
    std::vector<LoadStep>           load_path;                  // every attempted step
    std::vector<Mesh>               meshes;    // the load path's mesh, then each refined one
    SolutionRecord                  solution;  // the first one found
    std::vector<SolutionRecord>     solutions; // all, in the order found
    std::optional<ErrorNorms>       errors;
    std::optional<SearchStatistics> search;
    std::optional<BranchResult>     branches; // if followed
    std::vector<FourierMode> fourier_modes; // the axisymmetric model's first solution, m = 0 ... M
    /** One voltage of a voltage series: the law's solution and the state's measures. */
    struct Voltage
    {
      VoltagePoint   point;
      SolutionRecord measures;
    };
    std::vector<Voltage>     voltage_series; // in the order run
    std::optional<FitResult> fit;            // if profiles were fitted
    /** A wavenumber selection: the onset's critical wavenumber and load, and one row a k. */
    struct WavenumberSelection
    {
      double                     critical_wavenumber = 0; // 0: no onset below the load
      double                     onset               = 0;
      double                     load                = 0;
      std::vector<WavenumberRow> rows;
      int                        selected = -1; // the row, or -1: the axisymmetric state
      // The band's first and last k (0, 0: the given 'Wavenumbers').
      std::pair<unsigned int, unsigned int> band_edges = {0, 0};
    };
    std::optional<WavenumberSelection> wavenumber_selection;
    std::vector<ThresholdRow>          thresholds; // a prestretch thresholds study, one a stretch

    std::map<std::string, double> timings; // wall seconds per section of the timer
    double                        wall_time       = 0;
    double                        peak_memory_mib = 0; // the largest over the ranks
    /** "completed", or "failed: ..." with why (the run then throws). */
    std::string exit_reason = "completed";

    /** Write as JSON to @p path (atomically); call on the rank that writes. */
    void
    write_json(const std::string &path) const;
  };
} // namespace buckle
