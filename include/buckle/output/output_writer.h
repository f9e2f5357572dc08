// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

#include <buckle/core/parameter_tools.h>
#include <buckle/fe/load_path.h>
#include <buckle/fe/problem.h>
#include <buckle/fe/solution_measures.h>

#include <deal.II/base/parameter_handler.h>

#include <string>
#include <utility>
#include <vector>

namespace buckle
{
  /**
   * Everything a run leaves in its output directory: the parameters used,
   * the load path, the solution table (CSV), one PVTU/VTU set per solution
   * with a PVD listing them, and midline profiles. Every file rank 0 writes
   * goes to a temporary name first and is then renamed, so that an
   * interrupted run never leaves a half-written file.
   */
  class OutputWriter
  {
  public:
    struct Parameters
    {
      Parameters();

      bool write_vtu;
      /** Declare this component's entries, each bound to its member (ParameterTools::Section). */
      void
      add_parameters(dealii::ParameterHandler &prm);
    };

    OutputWriter(const Parameters &parameters, MPI_Comm comm, const std::string &directory);

    /** Create the directory (rank 0) and write the full parameter set used. */
    void
    start(const dealii::ParameterHandler &prm) const;

    void
    write_load_path(const std::vector<LoadStep> &steps) const;

    /**
     * Write a solution (displacement from the prestretched state, pressure,
     * region marker, J, rank; with a prestretch also total_displacement, from
     * the stress-free mesh to the current shape, except for a NAME "mode...")
     * as NAME_NNNN.pvtu + NAME_NNNN.R.vtu for each rank R, and list it in
     * solutions.pvd (unless @p list_in_pvd is false, as for eigenmodes).
     */
    void
    write_solution(const Problem     &problem,
                   const BlockVector &ghosted,
                   const std::string &name,
                   unsigned int       number,
                   bool               list_in_pvd = true);

    void
    write_profile(const std::string &name, const std::vector<ProfilePoint> &profile) const;

    void
    write_solution_table(const std::vector<SolutionRecord> &records) const;

    /** Write @p content to @p filename in the directory, atomically (rank 0). */
    void
    write_file(const std::string &filename, const std::string &content) const;

    /** Whether solutions are written as VTU ('Write VTU'). */
    bool
    writes_vtu() const
    {
      return parameters.write_vtu;
    }

    const std::string &
    directory() const
    {
      return dir;
    }

  private:
    const Parameters                           &parameters;
    MPI_Comm                                    comm;
    std::string                                 dir;
    std::vector<std::pair<double, std::string>> pvd_records;
  };
} // namespace buckle
