// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

#include <buckle/fe/assembler.h>
#include <buckle/fe/nonlinear_system.h>
#include <buckle/solvers/linear_solver.h>

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/timer.h>

#include <memory>

namespace buckle
{
  /**
   * The finite element equations of one Problem as a NonlinearSystem: glues
   * the Assembler (residual, Jacobian into whichever matrix the linear solver
   * needs) to the LinearSolver, and keeps the statistics the log reports.
   */
  class ElasticitySystem : public NonlinearSystem
  {
  public:
    ElasticitySystem(Problem &problem, const MooneyRivlin &material, dealii::TimerOutput &timer);

    /**
     * Solve with @p parameters from now on. Call before Problem::setup_system()
     * (it chooses which matrices the problem builds).
     */
    void
    use_linear_solver(const LinearSolver::Parameters &parameters);

    /** Where to say that the solver switched (default: nowhere); kept by reference. */
    void
    log_to(const dealii::ConditionalOStream &stream)
    {
      log = &stream;
    }

    /** Call after Problem::setup_system() (and after every refinement). */
    void
    setup();

    /** Reassemble the dead loads after the scene's loads changed. */
    void
    update_external_force() override;

    /**
     * Drop everything built on the current matrices (factorisation, AMG
     * hierarchy). Call before the problem's matrices are rebuilt.
     */
    void
    release();

    Evaluation
    evaluate(const BlockVector &x, double load, bool with_jacobian) override;
    unsigned int
    solve_for_update(BlockVector &dx) override;
    unsigned int
    solve_linear(const BlockVector &rhs, BlockVector &x) override;
    double
    load_scale(double load) const override;
    bool
    can_solve_with_earlier_jacobian() const override;
    unsigned int
    solve_with_earlier_jacobian(BlockVector &dx) override;
    double
    linear_setup_seconds() const override;
    double
    linear_tolerance() const override;
    void
    set_linear_tolerance(double relative) override;

    /**
     * True if the last evaluation assembled the Jacobian at exactly @p x
     * (the Jacobian does not depend on the load factor: the loads are dead).
     * Collective: the same answer on every rank.
     */
    bool
    has_jacobian_at(const BlockVector &x) const;

    /**
     * The Jacobian at @p x assembled into the problem's matrices, for the
     * consumers of the matrix itself (the stability analysis). With the
     * matrix-free solver, which assembles none for its solves, this builds
     * the block Jacobian (kept for the rest of the mesh) and assembles it;
     * otherwise it evaluates at @p x unless the last evaluation's Jacobian
     * is at @p x already.
     */
    void
    assemble_jacobian_matrix(const BlockVector &x);

    /** The external force at full load (dead loads of the scene's current loads). */
    const BlockVector &
    external_force() const
    {
      return external_force_vector;
    }

    const Assembler &
    assembler() const
    {
      return assembly;
    }

    /**
     * Why the iterative solver gave way to the direct one on this mesh (see
     * LinearSolver::Parameters::choose()); empty if it did not.
     */
    const std::string &
    fallback() const
    {
      return fallback_reason;
    }

  private:
    /**
     * Switch to the direct solver for the rest of this mesh, saying @p why
     * in the log, and evaluate the Jacobian of the last evaluation again for
     * it (the Trilinos direct solver needs the monolithic matrix).
     */
    void
    fall_back_to_direct(const std::string &why);

    Problem                          &problem;
    const MooneyRivlin               &material;
    Assembler                         assembly;
    std::unique_ptr<LinearSolver>     linear_solver;
    LinearSolver::Parameters          solver_parameters;
    const dealii::ConditionalOStream *log = nullptr;
    BlockVector                       last_state; // of the last evaluation with the Jacobian
    mutable BlockVector               difference; // has_jacobian_at()'s work vector
    double                            last_load = 0;
    std::string                       fallback_reason;
    double                            earlier_setup_seconds = 0; // of solvers given up
    bool                              direct                = true;
    bool                              monolithic = true; // assemble the monolithic Jacobian
    dealii::TimerOutput              &timer;
    BlockVector                       residual;
    BlockVector                       external_force_vector; // F_ext at full load, once per mesh
    double                            external_force_norm = 0;
    bool                              jacobian_ready      = false;
    // The linear solver is prepared for the matrix (the Jacobian at
    // last_state); evaluations of the residual only keep it.
    bool solver_prepared = false;
  };
} // namespace buckle
