// SPDX-License-Identifier: LGPL-2.1-or-later
#include <buckle/core/material.h>
#include <buckle/core/scene.h>
#include <buckle/level/level.h>
#include <buckle/solvers/displacement_multigrid.h>

#include <sstream>

namespace buckle
{
  using namespace dealii;

  Level::Level(MPI_Comm                  comm,
               const Scene              &scene,
               const MooneyRivlin       &material,
               const unsigned int        degree,
               TimerOutput              &timer,
               const ConditionalOStream &log)
    : problem(comm, scene, degree)
    , system(problem, material, timer)
    , timer(timer)
  {
    system.log_to(log);
  }

  void
  Level::build(const unsigned int refinements, const LinearSolver::Parameters &solver)
  {
    {
      TimerOutput::Scope scope(timer, "mesh");
      system.release();
      problem.make_mesh(refinements);
      problem.setup_dofs();
      n_refinements = refinements;
      choose_solver(solver);
      problem.setup_matrices();
    }
    system.setup();
  }

  void
  Level::choose_solver(const LinearSolver::Parameters &solver)
  {
    const unsigned int layers = problem.scene.coarse_layers() << n_refinements;
    solver_choice =
      solver.choose(problem.n_dofs(), layers, DisplacementMultigrid::supports(problem));
    system.use_linear_solver(solver_choice.parameters);
  }

  void
  Level::refine(BlockVector &state, const LinearSolver::Parameters &solver)
  {
    {
      TimerOutput::Scope scope(timer, "mesh");
      system.release();
      problem.refine_and_transfer(state);
      ++n_refinements;
      choose_solver(solver);
      problem.setup_matrices();
    }
    system.setup();
  }

  Level::Finish
  Level::refine_and_solve(BlockVector                    &x,
                          const unsigned int              final_refinements,
                          const LinearSolver::Parameters &solver,
                          const NewtonSolver             &newton,
                          const ConditionalOStream       &log)
  {
    Finish finish;
    while (n_refinements < final_refinements)
      {
        refine(x, solver);
        log << "  " << description() << "\n  " << solver_description() << std::endl;
        log << "  Newton at full load on mesh level " << n_refinements << ":" << std::endl;
        const NewtonResult step = newton.solve(system, x, 1.0);
        finish.meshes.push_back({n_refinements,
                                 problem.n_dofs(),
                                 problem.triangulation.n_global_active_cells(),
                                 step,
                                 solver_choice.parameters.description(),
                                 solver_choice.reason,
                                 system.fallback()});
        finish.iterations += step.iterations;
        finish.residual              = step.residual;
        finish.converged             = step.converged;
        finish.reason                = step.reason;
        finish.last_level_iterations = step.iterations;
        if (!step.converged)
          {
            finish.failed_level = n_refinements;
            return finish;
          }
      }
    return finish;
  }

  std::string
  Level::solver_description() const
  {
    return "linear solver: " + solver_choice.parameters.description() + ": " + solver_choice.reason;
  }

  std::string
  Level::description() const
  {
    std::ostringstream s;
    s << "mesh level " << n_refinements << ": " << problem.triangulation.n_global_active_cells()
      << " cells, " << problem.n_dofs() << " DoFs (" << problem.dofs_per_block[0] << " u + "
      << problem.dofs_per_block[1] << " p)";
    return s.str();
  }
} // namespace buckle
