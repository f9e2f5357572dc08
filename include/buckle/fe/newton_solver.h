// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

#include <buckle/core/parameter_tools.h>
#include <buckle/fe/nonlinear_system.h>

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/parameter_handler.h>

#include <functional>
#include <string>
#include <vector>

namespace buckle
{
  /** One accepted Newton step, as the log shows it. */
  struct NewtonStep
  {
    double       residual            = 0; // |R| after the step
    double       step_length         = 1;
    unsigned int linear_iterations   = 0;
    double       min_J               = 1;
    double       seconds             = 0;     // the whole step
    double       solve_seconds       = 0;     // the linear solve (with its set-up)
    double       setup_seconds       = 0;     // of which AMG set-up or factorisation
    double       assembly_seconds    = 0;     // the Jacobian (and residual) at the new state
    double       line_search_seconds = 0;     // the other evaluations of the line search
    unsigned int evaluations         = 0;     // of the line search, all
    unsigned int jacobians           = 0;     // of which with the Jacobian
    double       linear_tolerance    = 0;     // the relative one of its solve (0: exact)
    bool         kept_jacobian       = false; // solved with an earlier Jacobian (modified Newton)
  };

  /** How one Newton solve ended. */
  struct NewtonResult
  {
    std::vector<NewtonStep> steps;
    bool                    converged         = false;
    unsigned int            iterations        = 0;
    unsigned int            linear_iterations = 0;
    double                  residual          = 0;
    std::string             reason;          // why it stopped, if not converged
    bool                    stopped = false; // by the caller's Hooks::stop
  };

  /**
   * Damped Newton's method with a backtracking line search on the residual
   * norm. Converged when |R| <= max(absolute tolerance, relative tolerance x
   * |external force|), or when an accepted displacement update is below the
   * step tolerance times |u| (stagnation at round-off). A trial state with
   * det F <= 0 somewhere, or with a non-finite residual, is rejected like one
   * that does not decrease |R|.
   */
  class NewtonSolver
  {
  public:
    struct Parameters
    {
      Parameters();

      double       absolute_tolerance;
      double       relative_tolerance;
      unsigned int max_iterations;
      double       min_step_length;
      double       sufficient_decrease;
      double       step_tolerance;
      bool         adaptive_linear_tolerance;
      /**
       * Modified Newton: after a full step that reduced the merit to at most
       * this fraction of what it was, the next step reuses the Jacobian's
       * factorisation (if the system keeps one); 0: a new Jacobian at every
       * step. Set by the deflation sweep for its deflated iterations.
       */
      double jacobian_reuse = 0;
      /** Declare this component's entries, each bound to its member (ParameterTools::Section). */
      void
      add_parameters(dealii::ParameterHandler &prm);
      /** After parsing: check the entries (InputError) and derive what follows from them. */
      void
      check() const;
    };

    NewtonSolver(const Parameters &parameters, const dealii::ConditionalOStream &log);

    /**
     * What a caller may change in the iteration (the deflated Newton method
     * of the deflation sweep); every hook is optional.
     */
    struct Hooks
    {
      /** Change the update @p dx at @p x before the line search (scale, clip, log). */
      std::function<void(const BlockVector                 &x,
                         BlockVector                       &dx,
                         const NonlinearSystem::Evaluation &current,
                         unsigned int                       iteration)>
        transform_update;
      /** The merit the line search must decrease (default: |R|). */
      std::function<double(const BlockVector &x, double residual_norm)> merit;
      /**
       * Checked before each step of an unconverged iteration: true stops the
       * solve (NewtonResult::stopped, with @p why as the reason).
       */
      std::function<bool(const NonlinearSystem::Evaluation &current, std::string &why)> stop;
      /**
       * If no step down to the minimum length decreases the merit, take the
       * shortest admissible one instead of failing; the decrease must then be
       * strict (no Armijo term).
       */
      bool take_shortest_admissible = false;
    };

    /**
     * Solve R(x) = 0 at load factor @p load, starting from and updating @p x.
     * @p x only ever takes admissible states (finite, det F > 0). A failed
     * solve says why in NewtonResult::reason, with the iteration: iteration
     * limit, a linear solve that failed or gave a non-finite update, or
     * divergence (no step down to the minimum length decreases |R|; the
     * growth, the non-finite residual or the non-positive det F is named).
     */
    NewtonResult
    solve(NonlinearSystem &system, BlockVector &x, double load) const;

    /** The same, with the caller's @p hooks. */
    NewtonResult
    solve(NonlinearSystem &system, BlockVector &x, double load, const Hooks &hooks) const;

    /** Why an evaluation is not admissible: non-finite residual, or det F <= 0. */
    static std::string
    inadmissible(const NonlinearSystem::Evaluation &e);

  private:
    /** How the line search of one step ended. */
    struct LineSearch
    {
      bool                        accepted = false;
      double                      step     = 0; // the accepted length
      NonlinearSystem::Evaluation evaluation;   // at the accepted state
      bool         last_evaluated   = false;    // the system holds the accepted state's Jacobian
      bool         accepted_last    = false;    // the accepted state was the last evaluated
      double       merit_before     = 0;        // at the step's start
      double       merit_after      = 0;        // at the accepted state
      unsigned int evaluations      = 0;
      unsigned int jacobians        = 0; // evaluations with the Jacobian
      double       accepted_seconds = 0; // the evaluation at the accepted state
      double       other_seconds    = 0; // all the others
      std::string  failure;              // why, if none was accepted
    };

    /**
     * One line of the log for step @p s: residual, step length, linear
     * iterations, min J and the time split (set-up of the linear solver, the
     * rest of the solve, the assembly at the new state, the other
     * evaluations of the line search).
     */
    void
    log_step(const NewtonStep &s, unsigned int iteration) const;

    /**
     * True if the iteration ends at @p current, before another step:
     * converged (|R| <= @p tolerance), at the iteration limit or stopped by
     * @p hooks; @p result says which (and why).
     */
    bool
    ends_before_step(const NonlinearSystem::Evaluation &current,
                     double                             tolerance,
                     const Hooks                       &hooks,
                     NewtonResult                      &result) const;

    /**
     * The step along @p dx from @p x (@p trial: scratch), as solve() takes
     * it; the full step with the Jacobian if @p expect_full_step (the last
     * step was full), every other trial with the residual only.
     */
    LineSearch
    line_search(NonlinearSystem                   &system,
                const BlockVector                 &x,
                const BlockVector                 &dx,
                double                             load,
                const NonlinearSystem::Evaluation &current,
                unsigned int                       iteration,
                const Hooks                       &hooks,
                bool                               expect_full_step,
                BlockVector                       &trial) const;

    const Parameters                 &parameters;
    const dealii::ConditionalOStream &log;
  };
} // namespace buckle
