#pragma once

#include <buckle/nonlinear_system.h>

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/parameter_handler.h>

#include <string>
#include <vector>

namespace buckle
{
  /** One accepted Newton step, as the log shows it. */
  struct NewtonStep
  {
    double       residual          = 0; // |R| after the step
    double       step_length       = 1;
    unsigned int linear_iterations = 0;
    double       min_J             = 1;
    double       seconds           = 0; // the whole step
    double       solve_seconds     = 0; // the linear solve (with its preconditioner)
    double       assembly_seconds  = 0; // per evaluation of the line search
    unsigned int evaluations       = 0; // of the line search
  };

  /** How one Newton solve ended. */
  struct NewtonResult
  {
    std::vector<NewtonStep> steps;
    bool         converged         = false;
    unsigned int iterations        = 0;
    unsigned int linear_iterations = 0;
    double       residual          = 0;
    std::string  reason; // why it stopped, if not converged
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
      double       absolute_tolerance  = 1e-10;
      double       relative_tolerance  = 1e-8;
      unsigned int max_iterations      = 30;
      double       min_step_length     = 1.0 / 64;
      double       sufficient_decrease = 1e-4;
      double       step_tolerance      = 1e-10;

      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm);
    };

    NewtonSolver(const Parameters &parameters, const dealii::ConditionalOStream &log);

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

    /** Why an evaluation is not admissible: non-finite residual, or det F <= 0. */
    static std::string
    inadmissible(const NonlinearSystem::Evaluation &e);

  private:
    const Parameters &               parameters;
    const dealii::ConditionalOStream &log;
  };
} // namespace buckle
