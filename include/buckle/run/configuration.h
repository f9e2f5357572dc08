// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

#include <buckle/branches/branch_follower.h>
#include <buckle/core/electrode_loads.h>
#include <buckle/core/material.h>
#include <buckle/core/model.h>
#include <buckle/core/parameter_tools.h>
#include <buckle/core/prestretch.h>
#include <buckle/core/scene.h>
#include <buckle/fe/load_path.h>
#include <buckle/fe/newton_solver.h>
#include <buckle/fe/problem.h>
#include <buckle/output/output_writer.h>
#include <buckle/search/solution_search.h>
#include <buckle/solvers/linear_solver.h>
#include <buckle/stability/stability.h>
#include <buckle/studies/prestretch_thresholds.h>
#include <buckle/studies/profile_fit.h>
#include <buckle/studies/voltage_series.h>
#include <buckle/studies/wavenumber_selection.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <map>
#include <memory>
#include <string>

namespace buckle
{
  /**
   * The top-level entries of a run: which scene, which model, where the
   * output goes. Everything else belongs to a component's subsection.
   */
  struct RunParameters
  {
    RunParameters();

    std::string scene;
    std::string model;
    std::string output_directory;

    void
    add_parameters(dealii::ParameterHandler &prm);
    /** The output directory must be a folder, or not exist yet. */
    void
    check() const;
  };

  /**
   * Every entry of a parameter file, bound to the members of the components
   * that use them: the constructor declares them all in @p prm (with their
   * documentation and defaults), parsing the file fills them, check() checks
   * them: each component's own entries first, then the chosen scene is set
   * up, then the rules that join two subsections (input_checks.cc), among
   * them the chosen model's check() and the stages it offers. Every
   * registered scene and model is made, so that all their subsections are
   * declared; the ones the file names are the run's. Not copyable: @p prm
   * holds references to its members.
   */
  class Configuration
  {
  public:
    /** @p comm: the run's communicator (for the model's memory check). */
    explicit Configuration(dealii::ParameterHandler &prm, MPI_Comm comm = MPI_COMM_WORLD);

    Configuration(const Configuration &) = delete;
    Configuration &
    operator=(const Configuration &) = delete;

    /** After parsing: check every entry (InputError) and set the chosen scene up. */
    void
    check();

    /** The scene the 'Scene' entry names (set up by check()). */
    Scene &
    scene() const;

    /** The model the 'Model' entry names. */
    const Model &
    model() const;

    /** The load path's mesh level: 0 with nested iteration, else the final one. */
    unsigned int
    path_level() const;

    /** The linear solver of the load path's mesh (direct there if asked). */
    LinearSolver::Parameters
    path_solver() const;

    dealii::ParameterHandler &prm;
    MPI_Comm                  comm;

    RunParameters                    run;
    MooneyRivlin::Parameters         material;
    Prestretch::Parameters           prestretch;
    ElectrodeLoads                   loads;
    Problem::Parameters              discretisation;
    NewtonSolver::Parameters         newton;
    LoadPath::Parameters             load_path;
    LinearSolver::Parameters         linear_solver;
    OutputWriter::Parameters         output;
    SolutionSearch::Parameters       search;
    Stability::Parameters            stability;
    BranchFollower::Parameters       branches;
    VoltageSeries::Parameters        voltage;
    ProfileFit::Parameters           fit;
    WavenumberSelection::Parameters  wavenumber_selection;
    PrestretchThresholds::Parameters prestretch_thresholds;

  private:
    /** The rules that join two subsections, one message each (input_checks.cc). */
    void
    check_across_subsections() const;

    std::map<std::string, std::unique_ptr<Scene>> scenes;
    std::map<std::string, std::unique_ptr<Model>> models;
  };
} // namespace buckle
