// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

#include <buckle/fe/newton_solver.h>
#include <buckle/fe/problem.h>
#include <buckle/level/elasticity_system.h>
#include <buckle/solvers/linear_solver.h>

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/timer.h>

#include <string>

namespace buckle
{
  class MooneyRivlin;
  class Scene;

  /**
   * The discrete problem on one mesh, ready to solve: the Problem (mesh,
   * DoFs, constraints, matrices) with its ElasticitySystem and linear solver,
   * always built in the one order that works (solver choice, mesh, DoFs and
   * matrices, system). Several levels can live side by side (the coarse
   * search mesh and the final mesh). It does not choose loads or meshes.
   */
  class Level
  {
  public:
    /** @p log: where the system says that its linear solver switched. */
    Level(MPI_Comm                          comm,
          const Scene                      &scene,
          const MooneyRivlin               &material,
          unsigned int                      degree,
          dealii::TimerOutput              &timer,
          const dealii::ConditionalOStream &log);

    /** (Re)build the scene's mesh refined @p refinements times, solving with @p solver. */
    void
    build(unsigned int refinements, const LinearSolver::Parameters &solver);

    /** Refine once, interpolate @p state onto the new mesh, rebuild with @p solver. */
    void
    refine(BlockVector &state, const LinearSolver::Parameters &solver);

    /** How one refine_and_solve() went. */
    struct Finish
    {
      bool         converged             = true;
      unsigned int iterations            = 0; // all refined meshes
      unsigned int last_level_iterations = 0; // the finest mesh
      unsigned int failed_level          = 0;
      double       residual              = 0;
      std::string  reason;
      /** One refined mesh and how Newton did there. */
      struct Mesh
      {
        unsigned int                    level;
        dealii::types::global_dof_index n_dofs;
        unsigned int                    n_cells;
        NewtonResult                    newton;
        std::string                     linear_solver; // its description
        std::string                     solver_reason; // why it was chosen
        std::string                     fallback;      // why it switched, if it did
      };
      std::vector<Mesh> meshes;
    };

    /**
     * Nested iteration: refine from the current mesh up to @p final_refinements,
     * interpolating @p x and solving at full load by @p newton on each mesh
     * (logged). Stops at the first mesh where Newton fails.
     */
    Finish
    refine_and_solve(BlockVector                      &x,
                     unsigned int                      final_refinements,
                     const LinearSolver::Parameters   &solver,
                     const NewtonSolver               &newton,
                     const dealii::ConditionalOStream &log);

    /** The refinements of the current mesh. */
    unsigned int
    refinements() const
    {
      return n_refinements;
    }

    /** One line: "mesh level 1: N cells, M DoFs (a u + b p)". */
    std::string
    description() const;

    /** One line: "linear solver: <description>: <reason of the choice>". */
    std::string
    solver_description() const;

    /** The linear solver of the current mesh and why it was chosen. */
    const LinearSolver::Parameters::Choice &
    linear_solver() const
    {
      return solver_choice;
    }

    Problem          problem;
    ElasticitySystem system;

  private:
    /** Choose the solver for the current mesh (after Problem::setup_dofs()). */
    void
    choose_solver(const LinearSolver::Parameters &solver);

    dealii::TimerOutput             &timer;
    unsigned int                     n_refinements = 0;
    LinearSolver::Parameters::Choice solver_choice;
  };
} // namespace buckle
