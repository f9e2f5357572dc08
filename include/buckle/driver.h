#pragma once

#include <buckle/deflation_sweep.h>
#include <buckle/electrode_loads.h>
#include <buckle/parameter_continuation.h>
#include <buckle/linear_solver.h>
#include <buckle/load_path.h>
#include <buckle/material.h>
#include <buckle/newton_solver.h>
#include <buckle/output_writer.h>
#include <buckle/parameters.h>
#include <buckle/problem.h>
#include <buckle/scene.h>
#include <buckle/solution_measures.h>

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/parameter_handler.h>

#include <memory>
#include <optional>
#include <ostream>

namespace buckle
{
  /** What one run found, for the caller (main, tests, benchmarks). */
  struct RunSummary
  {
    dealii::types::global_dof_index n_dofs            = 0;
    unsigned int                    n_cells           = 0;
    unsigned int                    load_steps        = 0;
    unsigned int                    newton_iterations = 0; // all meshes, all steps
    unsigned int                    fine_newton_iterations = 0; // on the final mesh
    SolutionRecord                  solution;  // the first one found
    std::vector<SolutionRecord>     solutions; // all, in the order found
    std::optional<ErrorNorms>       errors;
  };

  /**
   * One run of the program: reads every component's parameters (throwing
   * InputError before anything is written), builds the scene and the
   * problem, follows the load path (on the coarse mesh when nested iteration
   * is on), finishes on the final mesh, and writes the results.
   */
  class Driver
  {
  public:
    static void
    declare_parameters(dealii::ParameterHandler &prm);

    /** @p prm must hold the parsed input; @p log receives the progress (rank 0). */
    Driver(MPI_Comm comm, dealii::ParameterHandler &prm, std::ostream &log);

    RunSummary
    run();

  private:
    MPI_Comm                  comm;
    dealii::ParameterHandler &prm;
    dealii::ConditionalOStream pcout;

    RunParameters                run_parameters;
    MooneyRivlin::Parameters     material_parameters;
    ElectrodeLoads               loads;
    Problem::Parameters          discretisation;
    NewtonSolver::Parameters     newton_parameters;
    LoadPath::Parameters         load_path_parameters;
    LinearSolver::Parameters     solver_parameters;
    OutputWriter::Parameters     output_parameters;
    DeflationSweep::Parameters   deflation_parameters;
    ParameterContinuation::Parameters continuation_parameters;
    double                       distinct_tolerance = 1e-3;
    bool                         deflate_images     = true;
    bool                         search_on_coarse_mesh = true;
    bool                         resume                = false;
    double                       search_kappa          = -1; // negative: the given kappa
    std::unique_ptr<Scene>       scene;
  };
} // namespace buckle
